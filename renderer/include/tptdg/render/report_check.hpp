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
  int window_width = 1000;       ///< viewport width in CSS pixels
  int window_height = 1400;      ///< viewport height in CSS pixels
  std::string screenshot_path;   ///< where to write a PNG of the viewport; empty: none
  int media_timeout_ms = 10000;  ///< how long (real time, after load) an element may take
};

/// One image, SVG image, video or video poster of the page, and whether it loaded.
struct CheckedElement {
  std::string kind;   ///< "img", "svg image", "video" or "poster"
  std::string label;  ///< its alt text, aria-label or id, or the start of its URL
  bool loaded = false;
  std::string detail;  ///< natural size or ready state, or why it failed
};

/// What the browser saw.
struct BrowserCheck {
  std::vector<CheckedElement> elements;
  /// Uncaught exceptions, console.error/assert calls, browser log entries of level error (a
  /// blocked or failed load), failed resources, CSP violations, and requests for anything but
  /// the page itself and data: URIs.
  std::vector<std::string> errors;
  std::vector<std::string> console;  ///< every console message and log entry, "level: text"
  bool completed = false;            ///< the probe of the page's elements finished
  std::string screenshot_path;       ///< empty if none was asked for
  double seconds = 0.0;              ///< wall time of the Chromium run

  /// True if the check completed, found no error, and every element loaded.
  bool ok() const;
  /// One line: counts of what loaded, or the first problems found.
  std::string summary() const;
};

/// Opens the HTML file `html_path` in headless Chromium driven over the DevTools pipe: a probe
/// script is injected before the page's own, the check waits for the load event, then for the
/// probe's promise (each element loads, fails or times out), records console and log events with
/// their levels and every network request, and takes the screenshot if asked. No virtual time,
/// so nothing races the browser's decoder threads; every wait is bounded by the Chromium
/// time-out. Throws tptdg::Error if the file is missing or Chromium is not installed,
/// ChromiumFailure if Chromium fails or times out.
BrowserCheck check_page_in_browser(const std::string& html_path,
                                   const BrowserCheckOptions& options = {});

/// The fraction of pixels whose colour differs from the image's most common colour: 0 for a
/// blank image.
double ink_fraction(const Image& image);

}  // namespace tptdg::render
