#include "tptdg/render/report.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <mstch/mstch.hpp>
#include <mutex>
#include <set>

#include "report_template.hpp"
#include "report_util.hpp"
#include "tptdg/error.hpp"
#include "tptdg/input_file.hpp"
#include "tptdg/render/atomic_output.hpp"
#include "tptdg/render/report_html.hpp"

namespace tptdg::render {

namespace detail {
std::map<std::string, std::string> builtin_report_template_files();  // generated at build time
}  // namespace detail

namespace {

namespace fs = std::filesystem;
using detail::NameKind;
using detail::Schema;

constexpr const char* k_page_template = "report.html.mustache";
constexpr const char* k_stylesheet = "report.css";
constexpr const char* k_partial_suffix = ".mustache";

// Builds the mstch data of one context and, from the same calls, the schema the template checker
// walks, so the names a template may use are by construction the names the data holds.
class Fields {
 public:
  Fields& text(const std::string& key, std::string value) {
    data_[key] = std::move(value);
    return kind(key, NameKind::text);
  }
  Fields& markup(const std::string& key, std::string value) {
    data_[key] = std::move(value);
    return kind(key, NameKind::markup);
  }
  Fields& flag(const std::string& key, bool value) {
    data_[key] = value;
    return kind(key, NameKind::flag);
  }
  Fields& number(const std::string& key, int value) {
    data_[key] = value;
    return kind(key, NameKind::number);
  }
  Fields& object(const std::string& key, Fields value) {
    data_[key] = std::move(value.data_);
    schema_.fields[key] = std::move(value.schema_);
    schema_.fields[key].kind = NameKind::map;
    return *this;
  }
  // Absent: the data holds false, so {{#key}} skips and {{^key}} shows; the schema is taken from
  // the sample model, where every optional part is present.
  Fields& optional_object(const std::string& key, std::optional<Fields> value) {
    if (value) return object(key, std::move(*value));
    data_[key] = false;
    schema_.fields[key].kind = NameKind::map;
    return *this;
  }
  Fields& list(const std::string& key, std::vector<Fields> items) {
    mstch::array array;
    Schema item_schema;
    item_schema.kind = NameKind::list;
    for (auto& item : items) {
      array.emplace_back(std::move(item.data_));
      for (auto& [name, s] : item.schema_.fields) item_schema.fields[name] = std::move(s);
    }
    data_[key] = std::move(array);
    schema_.fields[key] = std::move(item_schema);
    return *this;
  }

  mstch::map& data() { return data_; }
  Schema& schema() { return schema_; }

 private:
  Fields& kind(const std::string& key, NameKind k) {
    schema_.fields[key] = Schema{k, {}};
    return *this;
  }
  mstch::map data_;
  Schema schema_;
};

std::string quoted_heading(const ReportSection& section, std::size_t index) {
  return "section " + std::to_string(index + 1) +
         (section.heading.empty() ? std::string() : " ('" + section.heading + "')");
}

Fields table_fields(const ReportTable& table, const std::string& what) {
  std::vector<Fields> rows;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const ReportRow& row = table.rows[r];
    if (row.label.empty()) {
      throw Error("row " + std::to_string(r + 1) + " of the " + what +
                  " has no label; give every row a label");
    }
    Fields f;
    f.text("label", row.label).text("value", row.value).text("unit", row.unit);
    f.flag("has_unit", !row.unit.empty());
    rows.push_back(std::move(f));
  }
  Fields f;
  f.text("caption", table.caption).flag("has_rows", !table.rows.empty());
  f.list("rows", std::move(rows));
  return f;
}

// Data and schema of the whole page.
Fields page_fields(const ReportModel& model, const std::string& stylesheet) {
  if (model.title.empty()) throw Error("the report has no title; set ReportModel::title");
  int figure_number = 0, video_number = 0;
  std::vector<Fields> sections;
  for (std::size_t s = 0; s < model.sections.size(); ++s) {
    const ReportSection& section = model.sections[s];
    const std::string where = quoted_heading(section, s);
    if (section.heading.empty()) {
      throw Error(where + " has no heading; set ReportSection::heading");
    }
    std::vector<Fields> figures;
    for (std::size_t k = 0; k < section.figures.size(); ++k) {
      const ReportFigure& figure = section.figures[k];
      const std::string what = "figure " + std::to_string(k + 1) + " of " + where;
      if (figure.svg.empty() == figure.png.empty()) {
        throw Error(what +
                    (figure.svg.empty() ? " has neither SVG nor PNG content"
                                        : " has both SVG and PNG content") +
                    "; make it with svg_figure() or png_figure()");
      }
      if (figure.alt.empty()) {
        throw Error(what + " has no alt text; describe the figure in a few words");
      }
      ++figure_number;
      const std::string number = std::to_string(figure_number);
      Fields f;
      f.number("number", figure_number).text("anchor", "figure-" + number);
      f.text("caption", figure.caption).text("alt", figure.alt);
      f.flag("is_svg", !figure.svg.empty()).flag("is_png", !figure.png.empty());
      if (!figure.svg.empty()) {
        f.markup("svg", inline_svg(figure.svg, "f" + number + "-", what)).markup("src", "");
        f.number("width", 0).number("height", 0);
      } else {
        const PixelSize size = png_size(as_chars(figure.png), what);
        if (!(std::isfinite(figure.pixel_ratio) && figure.pixel_ratio > 0.0)) {
          throw Error(what + " has pixel_ratio " + std::to_string(figure.pixel_ratio) +
                      "; use a number > 0 (image pixels per CSS pixel, 1 by default)");
        }
        const auto shown = [&](int px) {
          return std::max(1, static_cast<int>(std::lround(px / figure.pixel_ratio)));
        };
        f.markup("svg", "").markup("src", data_uri("image/png", as_chars(figure.png)));
        f.number("width", shown(size.width)).number("height", shown(size.height));
      }
      figures.push_back(std::move(f));
    }
    std::optional<Fields> video;
    if (section.video) {
      const ReportVideo& v = *section.video;
      const std::string what = "the video of " + where;
      check_mp4(as_chars(v.mp4), what);
      const PixelSize size = png_size(as_chars(v.poster_png), "the poster of " + what);
      if (v.alt.empty()) throw Error(what + " has no alt text; describe the video in a few words");
      ++video_number;
      video.emplace();
      video->number("number", video_number).text("anchor", "video-" + std::to_string(video_number));
      video->text("caption", v.caption).text("alt", v.alt);
      video->markup("src", data_uri("video/mp4", as_chars(v.mp4)));
      video->markup("poster", data_uri("image/png", as_chars(v.poster_png)));
      video->number("width", size.width).number("height", size.height);
    }
    Fields f;
    f.number("number", static_cast<int>(s + 1)).text("anchor", "section-" + std::to_string(s + 1));
    f.text("heading", section.heading);
    f.object("parameters", table_fields(section.parameters, "parameters table of " + where));
    f.object("solution", table_fields(section.solution, "solution table of " + where));
    f.flag("has_figures", !figures.empty()).list("figures", std::move(figures));
    f.flag("has_video", video.has_value()).optional_object("video", std::move(video));
    sections.push_back(std::move(f));
  }
  Fields page;
  page.text("title", model.title).text("generator", model.generator);
  page.markup("stylesheet", stylesheet);
  page.number("section_count", static_cast<int>(model.sections.size()));
  page.number("figure_count", figure_number).number("video_count", video_number);
  page.flag("has_sections", !model.sections.empty()).list("sections", std::move(sections));
  return page;
}

// A model with one of everything, so its schema lists every name any model can provide.
const Schema& report_schema() {
  static const Schema schema = [] {
    std::vector<std::uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 0, 0, 0, 13,
                                     'I',  'H', 'D', 'R', 0,    0,    0,    1,    0, 0, 0, 1};
    std::vector<std::uint8_t> mp4 = {0, 0, 0, 12, 'f', 't', 'y', 'p', 'i', 's', 'o', 'm'};
    ReportSection section;
    section.heading = "h";
    section.parameters.rows.push_back({"l", "v", "u"});
    section.solution.rows.push_back({"l", "v", "u"});
    section.figures.push_back(svg_figure("<svg></svg>", "c", "a"));
    section.figures.push_back(png_figure(png, "c", "a"));
    section.video = ReportVideo{mp4, png, "c", "a"};
    ReportModel model{"t", "g", {section}};
    return std::move(page_fields(model, "").schema());
  }();
  return schema;
}

bool valid_partial_name(const std::string& name) {
  if (name.empty() || name[0] == '.') return false;
  for (const char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-' || c == '.';
    if (!ok) return false;
  }
  return true;
}

void check_output_directory(const std::string& out_dir) {
  std::error_code ec;
  if (out_dir.empty()) throw Error("no output directory given; pass one with -o DIR");
  if (!fs::is_directory(out_dir, ec)) {
    throw Error("output directory '" + out_dir +
                "' does not exist; create it or choose another -o");
  }
  if (::access(out_dir.c_str(), W_OK | X_OK) != 0) {
    throw Error("output directory '" + out_dir + "' is not writable; choose another -o");
  }
}

}  // namespace

ReportFigure svg_figure(std::string svg, std::string caption, std::string alt) {
  return ReportFigure{std::move(svg), {}, std::move(caption), std::move(alt)};
}

ReportFigure png_figure(std::vector<std::uint8_t> png, std::string caption, std::string alt,
                        double pixel_ratio) {
  return ReportFigure{{}, std::move(png), std::move(caption), std::move(alt), pixel_ratio};
}

ReportTemplates builtin_report_templates() {
  return ReportTemplates{"the built-in templates", detail::builtin_report_template_files()};
}

ReportTemplates load_report_templates(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw Error("report template directory '" + dir +
                "' does not exist; pass a directory holding report.html.mustache, report.css and "
                "its partials");
  }
  ReportTemplates templates;
  templates.source = "template directory '" + dir + "'";
  for (const char* required : {k_page_template, k_stylesheet}) {
    const fs::path path = fs::path(dir) / required;
    if (!fs::is_regular_file(path, ec)) {
      throw Error("report template directory '" + dir + "' has no '" + required +
                  "'; copy it from templates/report/ and edit it");
    }
    templates.files[required] = read_input_file(path.string());
  }
  // Partials are found by following {{>name}} includes from the page, transitively.
  std::vector<std::string> pending{k_page_template};
  while (!pending.empty()) {
    const std::string file = pending.back();
    pending.pop_back();
    for (const detail::Tag& tag : detail::scan_tags(templates.files.at(file), file)) {
      if (tag.type != '>') continue;
      const std::string where = "template '" + file + "' line " + std::to_string(tag.line);
      if (!valid_partial_name(tag.name)) {
        throw Error(where + " includes {{>" + tag.name +
                    "}}; a partial name may use only letters, digits, '_', '-' and '.'");
      }
      const std::string partial = tag.name + k_partial_suffix;
      if (templates.files.count(partial) > 0) continue;
      const fs::path path = fs::path(dir) / partial;
      if (!fs::is_regular_file(path, ec)) {
        throw Error(where + " includes {{>" + tag.name + "}}, but '" + path.string() +
                    "' does not exist; add the file or remove the include");
      }
      templates.files[partial] = read_input_file(path.string());
      pending.push_back(partial);
    }
  }
  return templates;
}

void check_report_templates(const ReportTemplates& templates) {
  for (const char* required : {k_page_template, k_stylesheet}) {
    if (templates.files.count(required) == 0) {
      throw Error(templates.source + " has no '" + required +
                  "'; copy it from templates/report/ and edit it");
    }
  }
  detail::check_template_names(templates.files, k_page_template, report_schema(), templates.source);
}

std::string render_report_html(const ReportModel& model, const ReportTemplates& templates) {
  // mstch's own escaping also turns '/' into "&#x2F;" ("m&#x2F;s"); ours escapes only what HTML
  // needs. The hook is global to mstch, which nothing else in the process uses; set it once.
  static std::once_flag escape_once;
  std::call_once(escape_once, [] {
    mstch::config::escape = [](const std::string& s) { return html_escape(s); };
  });
  check_report_templates(templates);
  Fields page = page_fields(model, templates.files.at(k_stylesheet));
  std::map<std::string, std::string> partials;
  const std::string suffix = k_partial_suffix;
  for (const auto& [name, text] : templates.files) {
    if (name == k_page_template || name.size() <= suffix.size() ||
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) {
      continue;
    }
    partials[name.substr(0, name.size() - suffix.size())] = text;
  }
  return mstch::render(templates.files.at(k_page_template), page.data(), partials);
}

void check_report_output(const std::string& out_dir, const ReportOptions& options) {
  check_output_directory(out_dir);
  if (options.pdf) find_chromium(options.chromium);
}

ReportOutputs write_report(const ReportModel& model, const std::string& template_dir,
                           const std::string& out_dir, const ReportOptions& options) {
  const ReportTemplates templates =
      template_dir.empty() ? builtin_report_templates() : load_report_templates(template_dir);
  const std::string html = render_report_html(model, templates);
  check_report_output(out_dir, options);  // fail before writing anything

  ReportOutputs outputs;
  AtomicOutput html_out((fs::path(out_dir) / "report.html").string());
  detail::write_whole_file(html_out.temp_path(), html, html_out.final_path());
  std::optional<AtomicOutput> pdf_out;
  if (options.pdf) {
    // Chromium reads the page from a scratch copy named *.html (it sniffs the type from the
    // name) and prints next to it; the bytes then go to the atomic output.
    detail::TempDir scratch("tptdg-report-");
    const std::string page = scratch.path() + "/report.html";
    const std::string pdf = scratch.path() + "/report.pdf";
    detail::write_whole_file(page, html);
    outputs.chromium_seconds = print_to_pdf(page, pdf, options.chromium);
    pdf_out.emplace((fs::path(out_dir) / "report.pdf").string());
    detail::write_whole_file(pdf_out->temp_path(), detail::read_whole_file(pdf), pdf_out->final_path());
  }
  html_out.commit();
  outputs.html_path = html_out.final_path();
  if (pdf_out) {
    pdf_out->commit();
    outputs.pdf_path = pdf_out->final_path();
  }
  return outputs;
}

}  // namespace tptdg::render
