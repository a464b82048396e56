#pragma once
/// \file
/// Opens an HTML page in headless Chromium and checks it the way a reader would see it: every
/// image, SVG image and video loaded, no script or console error, no request leaving the page,
/// and a screenshot.

#include <string>
#include <vector>

#include "tptdg/render/image.hpp"
#include "tptdg/render/report_chromium.hpp"

namespace tptdg::render {

/// How to check a page.
struct BrowserCheckOptions {
  ChromiumOptions chromium;
  int window_width = 1000;            ///< viewport width in CSS pixels
  int window_height = 1400;           ///< viewport height in CSS pixels
  std::string screenshot_path;        ///< where to write a PNG of the viewport; empty: none
  int media_timeout_ms = 3000;        ///< virtual time an element may take to load before it fails
};

/// One image, SVG image, video or video poster of the page, and whether it loaded.
struct CheckedElement {
  std::string kind;    ///< "img", "svg image", "video" or "poster"
  std::string label;   ///< its alt text, aria-label or id, or the start of its URL
  bool loaded = false;
  std::string detail;  ///< natural size or ready state, or why it failed
};

/// What the browser saw.
struct BrowserCheck {
  std::vector<CheckedElement> elements;
  /// Script errors, console.error calls, failed resources, CSP violations, requests to anything
  /// but data: URIs, and console messages Chromium logged that no console.log call explains.
  std::vector<std::string> errors;
  std::vector<std::string> console;  ///< every console message Chromium logged, in order
  bool completed = false;            ///< the checking script finished within the time budget
  std::string screenshot_path;       ///< empty if none was asked for
  double seconds = 0.0;              ///< wall time of the Chromium run

  /// True if the check completed, found no error, and every element loaded.
  bool ok() const;
  /// One line: counts of what loaded, or the first problems found.
  std::string summary() const;
};

/// Loads a copy of the HTML file `html_path` with a checking script injected first in <head>,
/// lets it settle (virtual time), reads the script's findings from the dumped DOM and Chromium's
/// console log, and writes the screenshot if asked. Throws tptdg::Error if the page cannot be
/// read or Chromium is missing, ChromiumFailure if Chromium fails or times out.
BrowserCheck check_page_in_browser(const std::string& html_path,
                                   const BrowserCheckOptions& options = {});

/// The fraction of pixels whose colour differs from the image's most common colour: 0 for a
/// blank image.
double ink_fraction(const Image& image);

}  // namespace tptdg::render
