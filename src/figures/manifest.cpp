#include "manifest.hpp"

#include <filesystem>
#include <set>

#include "tptdg/error.hpp"
#include "tptdg/limits.hpp"
#include "tptdg/render/cairo_canvas.hpp"
#include "tptdg/yaml_reader.hpp"

namespace tptdg::figures {
namespace {

namespace fs = std::filesystem;

PanelJob read_panel(YamlMap& m, const fs::path& base) {
  PanelJob p;
  const std::string file = m.string("scenario");
  const std::string path = (base / file).string();
  if (!fs::exists(path)) m.fail("scenario", "scenario file '" + path + "' does not exist; fix the path");
  p.scenario = load_scenario(path);
  if (auto s = m.optional_string("pursuer_strategy")) {
    if (p.scenario.is_team()) m.fail("pursuer_strategy", "team pursuers play parallel navigation in their group; drop it");
    p.scenario.pursuer.strategy = *s;
  }
  if (auto s = m.optional_string("evader_strategy")) {
    p.scenario.evader.strategy = *s;
    for (PlayerSpec& e : p.scenario.evaders) e.strategy = *s;  // a team: every evader
  }
  p.title = limits::check_text(m.optional_string("title").value_or(""), m.where() + ": " + m.path() + ".title");
  return p;
}

FigureJob read_figure(YamlMap m, const std::string& source, const fs::path& base, const std::string& default_style) {
  FigureJob j;
  j.name = m.string("name");
  if (m.has("panels")) {
    const YAML::Node list = m.node("panels");
    if (!list.IsSequence() || list.size() == 0) m.fail("panels", "expected a non-empty list of panels");
    for (std::size_t i = 0; i < list.size(); ++i) {
      YamlMap panel(list[i], source, m.path() + ".panels[" + std::to_string(i) + "]");
      j.panels.push_back(read_panel(panel, base));
      panel.finish();
    }
  } else {
    j.panels.push_back(read_panel(m, base));
  }
  // Figure settings: the first panel's scenario `figure:` section, then the manifest's keys.
  const FigureSettings from_scenario = read_figure_settings(j.panels.front().scenario);
  j.style = m.optional_string("style").value_or(from_scenario.style == "paper" ? default_style : from_scenario.style);
  j.size = m.optional_string("size").value_or(from_scenario.size);
  j.preset = m.optional_string("preset").value_or(from_scenario.preset);
  j.caption = m.has("caption") ? m.optional_string("caption") : from_scenario.caption;
  if (j.caption) j.caption = caption_text(limits::check_text(*j.caption, m.where() + ": " + m.path() + ".caption"));
  j.layers = from_scenario.layers;
  j.raster = from_scenario.output;
  if (m.has("layers")) {
    try {
      j.layers = parse_layers(m.string("layers"));
    } catch (const Error& e) {
      m.fail("layers", e.what());
    }
  }
  if (m.has("dpi")) j.raster.dpi = read_dpi(m);
  if (m.has("width")) j.raster.width_px = read_pixel_size(m, "width");
  if (m.has("height")) j.raster.height_px = read_pixel_size(m, "height");
  const YAML::Node outputs = m.node("outputs");
  if (!outputs || !outputs.IsSequence() || outputs.size() == 0) m.fail("outputs", "expected a non-empty list of files");
  for (const auto& o : outputs) {
    if (!o.IsScalar()) throw Error(m.where(o) + ": " + m.path() + ".outputs: expected a file name");
    const std::string file = o.Scalar();
    try {
      render::format_from_path(file);
    } catch (const Error& e) {
      throw Error(m.where(o) + ": " + m.path() + ".outputs: " + e.what());
    }
    j.outputs.push_back(file);
  }
  m.finish();
  return j;
}

}  // namespace

Manifest load_manifest(const std::string& path) {
  YamlMap root(load_yaml_file(path), path, "");
  const fs::path base = fs::path(path).parent_path().empty() ? fs::path(".") : fs::path(path).parent_path();
  Manifest m;
  m.output_dir = (base / root.optional_string("output_dir").value_or(".")).lexically_normal().string();
  const std::string style = root.optional_string("style").value_or("paper");
  const YAML::Node figures = root.node("figures");
  if (!figures || !figures.IsSequence() || figures.size() == 0) {
    root.fail("figures", "expected a non-empty list of figures");
  }
  std::set<std::string> names;
  for (std::size_t i = 0; i < figures.size(); ++i) {
    FigureJob j = read_figure(YamlMap(figures[i], path, "figures[" + std::to_string(i) + "]"), path, base, style);
    if (!names.insert(j.name).second) {
      throw Error(root.where(figures[i]) + ": figures[" + std::to_string(i) + "]: the name '" + j.name +
                  "' is used twice; give each figure its own name");
    }
    m.figures.push_back(std::move(j));
  }
  root.finish();
  return m;
}

}  // namespace tptdg::figures
