#pragma once
/// \file
/// The report generator: a game-agnostic report model and mustache templates in, a self-contained
/// HTML page and a PDF of the same content (printed by headless Chromium) out.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "tptdg/render/report_chromium.hpp"

namespace tptdg::render {

/// One row of a report table; `value` is preformatted text, `unit` may be empty.
struct ReportRow {
  std::string label;
  std::string value;
  std::string unit;
};

/// A table of label / value / unit rows under a caption ("Parameters", "Solution").
struct ReportTable {
  std::string caption;
  std::vector<ReportRow> rows;
};

/// A figure: an SVG document (inlined as markup) or PNG bytes (embedded as a data: URI); exactly
/// one of `svg` and `png` is non-empty. Make one with svg_figure() or png_figure().
struct ReportFigure {
  std::string svg;
  std::vector<std::uint8_t> png;
  std::string caption;
  std::string alt;
  /// PNG only: image pixels per CSS pixel. A PNG rendered at 3x its physical size (in CSS px,
  /// 96 per inch) and shown at 1/3 of its pixels keeps the physical size of its text: sharp in
  /// print, no larger than the report's body text.
  double pixel_ratio = 1.0;
};

/// A figure holding the SVG document `svg` (as written by Cairo's SVG surface, say).
ReportFigure svg_figure(std::string svg, std::string caption, std::string alt);

/// A figure holding the PNG file contents `png`, shown at its pixel size / `pixel_ratio` (> 0).
ReportFigure png_figure(std::vector<std::uint8_t> png, std::string caption, std::string alt,
                        double pixel_ratio = 1.0);

/// An MP4 video embedded as a data: URI, shown with the PNG `poster` until played (and in print).
struct ReportVideo {
  std::vector<std::uint8_t> mp4;
  std::vector<std::uint8_t> poster_png;
  std::string caption;
  std::string alt;
};

/// One section of the report (one scenario): heading, two tables, figures, an optional video.
struct ReportSection {
  std::string heading;
  ReportTable parameters{"Parameters", {}};
  ReportTable solution{"Solution", {}};
  std::vector<ReportFigure> figures;
  std::optional<ReportVideo> video;
};

/// What a report shows. `generator` is a note such as "tptdg 0.1.0"; no timestamps, so the same
/// model always gives the same bytes.
struct ReportModel {
  std::string title;
  std::string generator;
  std::vector<ReportSection> sections;
};

/// Report template files by name: report.html.mustache (the page), report.css (inlined as the
/// stylesheet) and the partials the page includes ({{>section}} reads section.mustache).
struct ReportTemplates {
  std::string source;  ///< where they came from, for messages: a directory or "built-in"
  std::map<std::string, std::string> files;
};

/// The default templates (templates/report/ in the source tree), compiled into the library.
ReportTemplates builtin_report_templates();

/// Reads report.html.mustache, report.css and every partial they include, transitively, from
/// `dir`; throws tptdg::Error naming the missing file if one is absent or unreadable.
ReportTemplates load_report_templates(const std::string& dir);

/// Checks every tag of every template against the names the report provides, without rendering;
/// throws tptdg::Error ("template 'section.mustache' line 3 uses {{foo}}, which the report does
/// not provide; the available names are ...") on an unknown name, a list or markup used as
/// escaped text, text used unescaped, an unbalanced section or a missing partial.
void check_report_templates(const ReportTemplates& templates);

/// The page as one self-contained HTML document. Validates the model (figures hold exactly one
/// of SVG or PNG, PNG/MP4 bytes look like PNG/MP4, no external references in SVGs) and the
/// templates first; throws tptdg::Error on bad input.
std::string render_report_html(const ReportModel& model, const ReportTemplates& templates);

/// What write_report() writes besides report.html.
struct ReportOptions {
  bool pdf = true;           ///< also print report.pdf with headless Chromium
  ChromiumOptions chromium;  ///< which browser and how long to wait for it
};

/// The files write_report() wrote, and what it measured.
struct ReportOutputs {
  std::string html_path;
  std::string pdf_path;           ///< empty when the PDF was skipped
  double chromium_seconds = 0.0;  ///< wall time spent printing the PDF
};

/// Throws tptdg::Error unless `out_dir` is a writable directory and, when options.pdf, Chromium
/// is installed: what write_report() checks first, for callers with slow work to do before it.
void check_report_output(const std::string& out_dir, const ReportOptions& options = {});

/// Writes `out_dir`/report.html and (unless options.pdf is false) `out_dir`/report.pdf, both
/// atomically: nothing is replaced unless both were written. `template_dir` empty means the
/// built-in templates. Throws tptdg::Error if `out_dir` is missing or unwritable, a template is
/// missing or uses an unknown name, the model is invalid, or Chromium is missing (all checked
/// before anything is written), and ChromiumFailure if Chromium fails or times out; either way
/// no partial output is left behind and earlier outputs stay as they were. Without the PDF, an
/// earlier report.pdf is left alone.
ReportOutputs write_report(const ReportModel& model, const std::string& template_dir,
                           const std::string& out_dir, const ReportOptions& options = {});

}  // namespace tptdg::render
