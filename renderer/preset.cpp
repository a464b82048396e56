#include "tptdg/render/preset.hpp"

#include <filesystem>

#include "tptdg/error.hpp"
#include "tptdg/format.hpp"
#include "tptdg/limits.hpp"
#include "tptdg/yaml_reader.hpp"

namespace tptdg::render {
namespace {

double read_length(YamlMap& m, const std::string& key, const limits::Limit& limit) {
  double v = 0.0;
  try {
    v = parse_length(m.string(key));
  } catch (const Error& e) {
    m.fail(key, e.what());
  }
  if (v < 1.0 || !limits::within(limit, v)) m.fail(key, "expected a length from 1 pt to " + format_number(limit.value, 6) + " pt");
  return v;
}

Preset read_preset(YamlMap& m, const std::string& name, const std::map<std::string, std::vector<double>>& dashes) {
  Preset p;
  p.name = name;
  p.description = m.string("description");
  p.size.width_pt = read_length(m, "width", limits::style_length);
  if (m.has("height") && m.node("height").Scalar() != "auto") p.size.height_pt = read_length(m, "height", limits::style_length);
  p.font_size_pt = read_length(m, "font_size", limits::font_size);
  p.tick_font_size_pt = read_length(m, "tick_font_size", limits::font_size);
  p.legend_font_size_pt = read_length(m, "legend_font_size", limits::font_size);
  p.title_font_size_pt = read_length(m, "title_font_size", limits::font_size);
  p.caption_font_size_pt = read_length(m, "caption_font_size", limits::font_size);
  p.dashes = dashes;
  m.finish();
  return p;
}

}  // namespace

std::vector<Preset> load_presets(const std::string& path) {
  YamlMap root(load_yaml_file(path), path, "");
  std::map<std::string, std::vector<double>> dashes;
  if (auto d = root.optional_map("dashes")) {
    for (const std::string& role : d->keys()) {
      const std::vector<double> pattern = d->numbers(role);
      double total = 0.0;
      for (const double v : pattern) {
        if (v < 0.0 || v > 100.0) d->fail(role, "expected dash lengths from 0 to 100 line widths");
        total += v;
      }
      if (pattern.size() % 2 != 0 || total <= 0.0) d->fail(role, "expected on/off pairs in line widths, e.g. [4, 2.5]");
      dashes[role] = pattern;
    }
    d->finish();
  }
  YamlMap presets = root.map("presets");
  std::vector<Preset> out;
  for (const std::string& name : presets.keys()) {
    YamlMap one = presets.map(name);
    out.push_back(read_preset(one, name, dashes));
  }
  if (out.empty()) root.fail("presets", "defines no preset; add at least one");
  root.finish();
  return out;
}

std::string presets_path() { return (std::filesystem::path(templates_dir()) / "presets.yaml").string(); }

Preset find_preset(const std::string& name) {
  std::string known;
  for (Preset& p : load_presets(presets_path())) {
    if (p.name == name) return p;
    known += (known.empty() ? "" : ", ") + p.name;
  }
  throw Error("unknown preset " + quote_input(name) + "; use one of: " + known);
}

Style with_preset(Style style, const Preset& preset) {
  style.sizes[preset.name] = preset.size;
  style.default_size = preset.name;
  style.page.font_size_pt = preset.font_size_pt;
  style.page.tick_font_size_pt = preset.tick_font_size_pt;
  style.page.legend_font_size_pt = preset.legend_font_size_pt;
  style.page.title_font_size_pt = preset.title_font_size_pt;
  style.page.caption_font_size_pt = preset.caption_font_size_pt;
  for (const auto& [role, pattern] : preset.dashes) {
    const auto it = style.roles.find(role);
    if (it == style.roles.end()) continue;
    it->second.dash_pt.clear();
    for (const double v : pattern) it->second.dash_pt.push_back(v * it->second.width_pt);
  }
  return style;
}

}  // namespace tptdg::render
