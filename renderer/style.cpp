#include "tptdg/render/style.hpp"

#include <fontconfig/fontconfig.h>

#include <dlfcn.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>

#include "tptdg/error.hpp"
#include "tptdg/format.hpp"
#include "tptdg/limits.hpp"
#include "tptdg/render/latex_text.hpp"
#include "tptdg/yaml_reader.hpp"

#if !defined(TPTDG_TEMPLATES_DIR) || !defined(TPTDG_INSTALLED_TEMPLATES_FROM_LIBDIR)
#error "TPTDG_TEMPLATES_DIR and TPTDG_INSTALLED_TEMPLATES_FROM_LIBDIR must be defined by the build (renderer/CMakeLists.txt)"
#endif

namespace tptdg::render {
namespace {

namespace fs = std::filesystem;

constexpr double k_pt_per_in = 72.0;

// Lengths, colours and the like read from one key of a mapping. Each helper marks the key as
// read (so finish() accepts it) and rethrows parse errors with the key's FILE:LINE:COLUMN.
class Reader {
 public:
  explicit Reader(YamlMap& map) : map_(map) {}

  YAML::Node raw(const std::string& key) { return map_.node(key); }

  double length(const std::string& key, double fallback, double min_pt = 0.0,
                const limits::Limit& max = limits::style_length) {
    const YAML::Node n = raw(key);
    if (!n) return fallback;
    if (!n.IsScalar()) map_.fail(key, "expected a length such as 8, \"8pt\", \"2px\" or \"3.5in\"");
    double v = 0.0;
    try {
      v = parse_length(n.Scalar());
    } catch (const Error& e) {
      map_.fail(key, e.what());
    }
    if (v < min_pt) map_.fail(key, "must be at least " + std::to_string(min_pt) + " pt");
    if (!limits::within(max, v)) map_.fail(key, limits::message(max, v, "length", "use a smaller one"));
    return v;
  }

  double number(const std::string& key, double fallback, double lo, double hi) {
    const std::optional<double> v = map_.optional_number(key);
    if (!v) return fallback;
    if (*v < lo || *v > hi) {
      map_.fail(key, "must be between " + trim(lo) + " and " + trim(hi) + ", found " + trim(*v));
    }
    return *v;
  }

  bool boolean(const std::string& key, bool fallback) {
    return map_.optional_boolean(key).value_or(fallback);
  }

  std::optional<Color> optional_color(const std::string& key, std::optional<Color> fallback) {
    const YAML::Node n = raw(key);
    if (!n) return fallback;
    if (!n.IsScalar()) map_.fail(key, "expected a colour such as black, \"#rrggbb\" or none");
    if (n.Scalar() == "none") return std::nullopt;
    try {
      return parse_color(n.Scalar());
    } catch (const Error& e) {
      map_.fail(key, e.what());
    }
  }

  Color color(const std::string& key, Color fallback) {
    const YAML::Node n = raw(key);
    if (!n) return fallback;
    if (!n.IsScalar() || n.Scalar() == "none") {
      map_.fail(key, "expected a colour such as black or \"#rrggbb\" (none is not allowed here)");
    }
    try {
      return parse_color(n.Scalar());
    } catch (const Error& e) {
      map_.fail(key, e.what());
    }
  }

  std::vector<double> dash(const std::string& key, std::vector<double> fallback) {
    const YAML::Node n = raw(key);
    if (!n) return fallback;
    if (n.IsScalar() && (n.Scalar() == "none" || n.Scalar() == "solid")) return {};
    if (!n.IsSequence()) map_.fail(key, "expected a list of on/off lengths such as [3, 2], or none");
    std::vector<double> out;
    for (const auto& item : n) {
      double v = -1.0;
      try {
        if (item.IsScalar()) v = parse_length(item.Scalar());
      } catch (const Error&) {
      }
      if (!(v >= 0.0)) {
        throw Error(map_.where(item) + ": " + path(key) +
                    ": expected a length >= 0 such as 3 or \"3pt\"");
      }
      out.push_back(v);
    }
    double total = 0.0;
    for (double d : out) total += d;
    if (!out.empty() && total <= 0.0) map_.fail(key, "the dash lengths sum to zero; use none");
    return out;
  }

  template <typename Enum>
  Enum choice(const std::string& key, Enum fallback,
              const std::vector<std::pair<std::string, Enum>>& options) {
    const std::optional<std::string> s = map_.optional_string(key);
    if (!s) return fallback;
    std::string list;
    for (const auto& [name, value] : options) {
      if (name == *s) return value;
      list += (list.empty() ? "" : ", ") + name;
    }
    map_.fail(key, "unknown value " + quote_input(*s) + "; use one of: " + list);
  }

  std::string path(const std::string& key) const {
    return map_.path().empty() ? key : map_.path() + "." + key;
  }

  static std::string trim(double v) {
    std::string s = std::to_string(v);
    while (s.size() > 1 && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
    return s;
  }

 private:
  YamlMap& map_;
};

// The family names fontconfig reads from a font file (a file may give several, e.g. "DejaVu
// Sans" and "DejaVu Sans Condensed"); empty if fontconfig cannot read it as a font.
std::vector<std::string> families_in_file(const std::string& file) {
  int count = 0;
  FcPattern* pattern = FcFreeTypeQuery(reinterpret_cast<const FcChar8*>(file.c_str()), 0, nullptr, &count);
  std::vector<std::string> families;
  if (pattern == nullptr) return families;
  FcChar8* family = nullptr;
  for (int i = 0; FcPatternGetString(pattern, FC_FAMILY, i, &family) == FcResultMatch; ++i) {
    families.emplace_back(reinterpret_cast<const char*>(family));
  }
  FcPatternDestroy(pattern);
  return families;
}

// page.fonts: a list of {family, package, dir, files}, the text family first, then the fallbacks
// for the characters it lacks. Every file must be installed and hold its entry's family: these
// are the only fonts the texts are set from, so the output does not depend on what else the
// machine has (see FontSet).
FontSet read_fonts(YamlMap& page, const std::string& source) {
  const YAML::Node n = page.node("fonts");
  if (!n) page.fail("fonts", "missing; list the font files, text family first (see templates/styles/paper.yaml)");
  if (!n.IsSequence() || n.size() == 0) {
    page.fail("fonts", "expected a list of {family, package, dir, files}, text family first");
  }
  FontSet fonts;
  const std::string path = page.path().empty() ? "fonts" : page.path() + ".fonts";
  for (std::size_t i = 0; i < n.size(); ++i) {
    YamlMap entry(n[i], source, path + "[" + std::to_string(i) + "]");
    const std::string family = entry.string("family");
    const std::string package = entry.string("package");
    fs::path dir = entry.string("dir");
    if (dir.is_relative()) dir = fs::path(source).parent_path() / dir;  // next to the style file
    const YAML::Node files = entry.node("files");
    if (!files || !files.IsSequence() || files.size() == 0) {
      entry.fail("files", "expected a list of font file names in dir, one per face");
    }
    for (const auto& item : files) {
      const std::string where = entry.where(item) + ": " + entry.path() + ".files: ";
      if (!item.IsScalar()) throw Error(where + "expected a font file name");
      const std::string file = (dir / item.Scalar()).lexically_normal().string();
      std::error_code ec;
      if (!fs::is_regular_file(file, ec)) {
        throw Error(where + file + " is not installed; install the Debian package " + package +
                    " (scripts/install-deps.sh does) or name another font");
      }
      const std::vector<std::string> in_file = families_in_file(file);
      if (in_file.empty()) throw Error(where + file + " is not a font file fontconfig can read");
      if (std::find(in_file.begin(), in_file.end(), family) == in_file.end()) {
        throw Error(where + file + " is a font of family '" + in_file.front() + "', not '" + family + "'");
      }
      if (std::find(fonts.files.begin(), fonts.files.end(), file) == fonts.files.end()) {
        fonts.files.push_back(file);
      }
    }
    entry.finish();
    if (std::find(fonts.families.begin(), fonts.families.end(), family) == fonts.families.end()) {
      fonts.families.push_back(family);
    }
  }
  return fonts;
}

Look read_look(YamlMap& map) {
  Reader r(map);
  Look look;
  look.stroke = r.optional_color("stroke", Color{});
  look.width_pt = r.length("width", 1.0);
  look.dash_pt = r.dash("dash", {});
  look.fill = r.optional_color("fill", std::nullopt);
  const double fill_alpha = r.number("fill_alpha", 1.0, 0.0, 1.0);
  if (look.fill) look.fill = look.fill->with_alpha(fill_alpha);
  if (const std::optional<std::string> m = map.optional_string("marker")) {
    try {
      look.marker = parse_marker(*m);
    } catch (const Error& e) {
      map.fail("marker", e.what());
    }
  }
  look.marker_size_pt = r.length("size", 4.0);
  look.arrow_size_pt = r.length("arrow_size", 5.0);
  map.finish();
  return look;
}

FigureSize read_size(YamlMap& map) {
  Reader r(map);
  FigureSize size;
  size.width_pt = r.length("width", 0.0, 1.0);
  if (!map.has("width")) map.fail("width", "missing; give the figure width, e.g. 3.5in");
  const YAML::Node h = map.node("height");
  if (h && !(h.IsScalar() && h.Scalar() == "auto")) {
    if (!h.IsScalar()) map.fail("height", "expected a length such as 2.5in, or auto");
    try {
      size.height_pt = parse_length(h.Scalar());
    } catch (const Error& e) {
      map.fail("height", std::string(e.what()) + " (or auto)");
    }
    if (size.height_pt < 1.0) map.fail("height", "must be at least 1 pt, or auto");
  }
  map.finish();
  return size;
}

void read_page(YamlMap& map, const std::string& source, PageStyle& page) {
  Reader r(map);
  page.fonts = read_fonts(map, source);
  page.font_size_pt = r.length("font_size", page.font_size_pt, 1.0, limits::font_size);
  page.tick_font_size_pt = r.length("tick_font_size", page.tick_font_size_pt, 1.0, limits::font_size);
  page.legend_font_size_pt = r.length("legend_font_size", page.legend_font_size_pt, 1.0, limits::font_size);
  page.title_font_size_pt = r.length("title_font_size", page.title_font_size_pt, 1.0, limits::font_size);
  page.caption_font_size_pt = r.length("caption_font_size", page.caption_font_size_pt, 1.0, limits::font_size);
  page.text_color = r.color("text_color", page.text_color);
  page.background = r.optional_color("background", page.background);
  page.dpi = r.number("dpi", page.dpi, 1.0, 10000.0);
  page.margin_pt = r.length("margin", page.margin_pt);
  page.panel_gap_pt = r.length("panel_gap", page.panel_gap_pt);
  page.caption_gap_pt = r.length("caption_gap", page.caption_gap_pt);
  page.title_position = r.choice<TitlePosition>(
      "title_position", page.title_position,
      {{"above", TitlePosition::above}, {"below", TitlePosition::below}});
  page.caption = r.choice<CaptionPosition>("caption", page.caption,
                                           {{"below", CaptionPosition::below}, {"none", CaptionPosition::none}});
  page.max_plot_aspect = r.number("max_plot_aspect", page.max_plot_aspect, 0.1, 10.0);
  map.finish();
}

void read_axes(YamlMap& map, AxesStyle& axes) {
  Reader r(map);
  axes.color = r.color("color", axes.color);
  axes.width_pt = r.length("width", axes.width_pt);
  axes.tick_length_pt = r.length("tick_length", axes.tick_length_pt);
  axes.ticks_inward = r.choice<bool>("tick_direction", axes.ticks_inward,
                                     {{"in", true}, {"out", false}});
  axes.tick_label_gap_pt = r.length("tick_label_gap", axes.tick_label_gap_pt);
  axes.label_gap_pt = r.length("label_gap", axes.label_gap_pt);
  axes.grid = r.boolean("grid", axes.grid);
  axes.grid_color = r.color("grid_color", axes.grid_color);
  axes.grid_width_pt = r.length("grid_width", axes.grid_width_pt);
  axes.grid_dash_pt = r.dash("grid_dash", axes.grid_dash_pt);
  axes.rotate_y_label = r.boolean("rotate_y_label", axes.rotate_y_label);
  axes.data_margin = r.number("data_margin", axes.data_margin, 0.0, 1.0);
  map.finish();
}

void read_legend(YamlMap& map, LegendStyle& legend) {
  Reader r(map);
  legend.background = r.optional_color("background", legend.background);
  legend.border = r.optional_color("border", legend.border);
  legend.border_width_pt = r.length("border_width", legend.border_width_pt);
  legend.padding_pt = r.length("padding", legend.padding_pt);
  legend.sample_length_pt = r.length("sample_length", legend.sample_length_pt, 1.0);
  legend.sample_gap_pt = r.length("sample_gap", legend.sample_gap_pt);
  legend.row_gap_pt = r.length("row_gap", legend.row_gap_pt);
  legend.column_gap_pt = r.length("column_gap", legend.column_gap_pt);
  legend.inset_pt = r.length("inset", legend.inset_pt);
  map.finish();
}

// latex: {labels: {MARKUP: LATEX, ...}, preamble: [LINE, ...]}
void read_latex(YamlMap& map, LatexStyle& latex) {
  if (const YAML::Node labels = map.node("labels")) {
    if (!labels.IsMap()) map.fail("labels", "expected a map from a label's markup to its LaTeX");
    for (const auto& kv : labels) {
      if (!kv.second.IsScalar()) throw Error(map.where(kv.second) + ": latex.labels: expected a LaTeX string");
      const std::string markup = kv.first.as<std::string>();
      const std::string text = kv.second.Scalar();
      check_latex_text(text, map.where(kv.second) + ": latex.labels " + quote_input(markup));
      latex.labels[markup] = text;
    }
  }
  if (const YAML::Node preamble = map.node("preamble")) {
    if (!preamble.IsSequence()) map.fail("preamble", "expected a list of lines such as \\usepackage{amsmath}");
    for (const auto& line : preamble) {
      if (!line.IsScalar()) throw Error(map.where(line) + ": latex.preamble: expected a line of LaTeX");
      check_latex_text(line.Scalar(), map.where(line) + ": latex.preamble");
      latex.preamble.push_back(line.Scalar());
    }
  }
  map.finish();
}

Style read_style(const YAML::Node& root, const std::string& source,
                 const std::vector<std::string>& roles) {
  YamlMap top(root, source, "");
  Style style;
  style.source = source;
  style.name = top.optional_string("name").value_or(fs::path(source).stem().string());
  (void)top.optional_string("description");

  YamlMap page = top.map("page");
  read_page(page, source, style.page);
  if (auto axes = top.optional_map("axes")) read_axes(*axes, style.axes);
  if (auto legend = top.optional_map("legend")) read_legend(*legend, style.legend);
  if (auto latex = top.optional_map("latex")) read_latex(*latex, style.latex);

  YAML::Node sizes_node = top.node("sizes");
  if (!sizes_node) top.fail("sizes", "missing; add e.g. sizes: {column: {width: 3.5in, height: auto}}");
  YamlMap sizes(sizes_node, source, "sizes");
  for (const std::string& key : sizes.keys()) {
    YamlMap one = sizes.map(key);
    style.sizes[key] = read_size(one);
  }
  if (style.sizes.empty()) top.fail("sizes", "defines no size; add at least one");
  const std::optional<std::string> default_size = top.optional_string("default_size");
  style.default_size = default_size.value_or(style.sizes.begin()->first);
  if (style.sizes.count(style.default_size) == 0) {
    top.fail("default_size", "names no size under sizes:; use one of them");
  }

  YAML::Node roles_node = top.node("roles");
  if (!roles_node) top.fail("roles", "missing; add the roles the figures draw with");
  YamlMap role_map(roles_node, source, "roles");
  const std::set<std::string> known(roles.begin(), roles.end());
  std::string known_list;
  for (const auto& r : known) known_list += (known_list.empty() ? "" : ", ") + r;
  for (const auto& kv : roles_node) {
    const std::string key = kv.first.as<std::string>();
    if (known.count(key) == 0) {
      throw Error(role_map.where(kv.first) + ": unknown role " + quote_input(key) + "; the roles are: " +
                  known_list);
    }
    YamlMap one = role_map.map(key);
    style.roles[key] = read_look(one);
  }
  for (const auto& r : known) {
    if (style.roles.count(r) == 0) {
      throw Error(role_map.where() + ": roles: missing role '" + r +
                  "'; add it (see templates/styles/paper.yaml)");
    }
  }
  top.finish();
  return style;
}

}  // namespace

double parse_length(const std::string& text) {
  static const std::vector<std::pair<std::string, double>> k_units{
      {"pt", 1.0}, {"px", k_pt_per_in / 96.0}, {"in", k_pt_per_in},
      {"cm", k_pt_per_in / 2.54}, {"mm", k_pt_per_in / 25.4}};
  std::string number = text;
  double scale = 1.0;
  for (const auto& [unit, factor] : k_units) {
    if (text.size() > unit.size() && text.compare(text.size() - unit.size(), unit.size(), unit) == 0) {
      number = text.substr(0, text.size() - unit.size());
      scale = factor;
      break;
    }
  }
  while (!number.empty() && number.back() == ' ') number.pop_back();
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(number, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (number.empty() || used != number.size() || !std::isfinite(v) || v < 0.0) {
    throw Error("bad length " + quote_input(text) +
                "'; use a number >= 0 in pt or one with a unit: pt, px, in, cm, mm");
  }
  limits::check(limits::style_length, v * scale, "length " + quote_input(text), "use a smaller one");
  return v * scale;
}

const Look& Style::role(const std::string& role_name) const {
  const auto it = roles.find(role_name);
  if (it == roles.end()) {
    throw Error("style '" + source + "' defines no role '" + role_name + "'; add it under roles:");
  }
  return it->second;
}

std::string Style::latex_of(const std::string& markup) const {
  const auto it = latex.labels.find(markup);
  return it != latex.labels.end() ? it->second : markup_to_latex(markup);
}

const FigureSize& Style::size(const std::string& size_name) const {
  const std::string key = size_name.empty() ? default_size : size_name;
  const auto it = sizes.find(key);
  if (it == sizes.end()) {
    std::string list;
    for (const auto& [k, v] : sizes) list += (list.empty() ? "" : ", ") + k;
    throw Error("style '" + source + "' has no figure size '" + key + "'; use one of: " + list);
  }
  return it->second;
}

Style load_style(const std::string& path, const std::vector<std::string>& roles) {
  return read_style(load_yaml_file(path), path, roles);
}

Style load_style_text(const std::string& text, const std::string& source,
                      const std::vector<std::string>& roles) {
  return read_style(load_yaml_text(text, source), source, roles);
}

std::string templates_dir() {
  const char* env = std::getenv("TPTDG_TEMPLATES");
  if (env != nullptr && env[0] != '\0') return env;
  // An installed library reads the data installed beside it (PREFIX/share/tptdg/templates), even
  // when the source tree it was built from still exists; a build tree has none there and reads
  // the source tree's.
  Dl_info info{};
  if (dladdr(reinterpret_cast<const void*>(&templates_dir), &info) != 0 && info.dli_fname != nullptr) {
    const fs::path installed = fs::path(info.dli_fname).parent_path() / TPTDG_INSTALLED_TEMPLATES_FROM_LIBDIR;
    std::error_code ec;
    if (fs::is_directory(installed, ec)) return installed.lexically_normal().string();
  }
  return TPTDG_TEMPLATES_DIR;
}

std::string style_path(const std::string& name_or_path) {
  const fs::path p(name_or_path);
  const std::string ext = p.extension().string();
  if (name_or_path.find('/') != std::string::npos || ext == ".yaml" || ext == ".yml") {
    return name_or_path;
  }
  const fs::path dir = fs::path(templates_dir()) / "styles";
  const fs::path file = dir / (name_or_path + ".yaml");
  std::error_code ec;
  if (!name_or_path.empty() && fs::is_regular_file(file, ec)) return file.string();
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (entry.path().extension() == ".yaml") names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  throw Error("unknown style " + quote_input(name_or_path) + "; use one of: " +
              (list.empty() ? "(none found in " + dir.string() + "; set TPTDG_TEMPLATES)" : list) +
              ", or a path to a style .yaml file");
}

Style find_style(const std::string& name_or_path, const std::vector<std::string>& roles) {
  return load_style(style_path(name_or_path), roles);
}

}  // namespace tptdg::render
