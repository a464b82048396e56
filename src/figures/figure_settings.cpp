#include "figure_settings.hpp"

#include <array>
#include <utility>

#include "game_panel.hpp"
#include "team_panel.hpp"
#include "tptdg/error.hpp"
#include "tptdg/limits.hpp"
#include "tptdg/render/preset.hpp"
#include "tptdg/yaml_reader.hpp"
#include "tptdg/format.hpp"

namespace tptdg::figures {
namespace {

using render::LegendPosition;

constexpr std::array<std::pair<const char*, LegendPosition>, 12> k_legend_positions{{
    {"automatic", LegendPosition::automatic}, {"none", LegendPosition::none},
    {"upper_right", LegendPosition::upper_right}, {"upper_left", LegendPosition::upper_left},
    {"lower_left", LegendPosition::lower_left}, {"lower_right", LegendPosition::lower_right},
    {"center_right", LegendPosition::center_right}, {"center_left", LegendPosition::center_left},
    {"lower_center", LegendPosition::lower_center}, {"upper_center", LegendPosition::upper_center},
    {"outside_right", LegendPosition::outside_right}, {"outside_below", LegendPosition::outside_below},
}};

}  // namespace

int read_pixel_size(YamlMap& m, const char* key) {
  const double v = m.number(key);
  if (v != std::floor(v) || v < 1 || v > render::k_max_image_side) {
    m.fail(key, "expected a whole number of pixels from 1 to " + std::to_string(render::k_max_image_side));
  }
  return static_cast<int>(v);
}

double read_dpi(YamlMap& m) {
  const double dpi = m.number("dpi");
  if (!(dpi > 0 && dpi <= 9600)) m.fail("dpi", "expected a resolution from 1 to 9600");
  return dpi;
}

std::string caption_text(const std::string& given) { return given == "none" ? "" : given; }

LegendPosition parse_legend_position(const std::string& name) {
  std::string names;
  for (const auto& [n, p] : k_legend_positions) {
    if (name == n) return p;
    names += (names.empty() ? "" : ", ") + std::string(n);
  }
  throw Error("unknown legend position " + quote_input(name) + "; use " + names);
}

FigureSettings read_figure_settings(const Scenario& scenario) {
  FigureSettings f;
  if (!scenario.figure || scenario.figure.IsNull()) return f;  // no section: all defaults
  YamlMap m(scenario.figure, scenario.source, "figure");
  f.style = m.optional_string("style").value_or(f.style);
  f.size = m.optional_string("size").value_or("");
  f.preset = m.optional_string("preset").value_or("");
  f.title = limits::check_text(m.optional_string("title").value_or(""), m.where() + ": figure.title");
  if (const auto caption = m.optional_string("caption")) {
    f.caption = caption_text(limits::check_text(*caption, m.where() + ": figure.caption"));
  }
  const auto checked = [&](const char* key, auto parse) {
    try {
      return parse();
    } catch (const Error& e) {
      m.fail(key, e.what());
    }
  };
  if (m.has("layers")) {
    const YAML::Node n = m.node("layers");
    std::string list;
    if (n.IsSequence()) {
      for (const auto& item : n) {
        if (!item.IsScalar()) m.fail("layers", "expected a list of layer names, found an item that is not a name");
        list += (list.empty() ? "" : ",") + item.Scalar();
      }
    } else if (n.IsScalar()) {
      list = n.Scalar();
    }
    f.layers = checked("layers", [&] { return parse_layers(list); });
  }
  if (auto legend = m.optional_string("legend")) {
    f.legend = checked("legend", [&] { return parse_legend_position(*legend); });
  }
  if (m.has("bounds")) {
    const std::vector<double> b = m.numbers("bounds");
    if (b.size() != 4 || !(b[0] < b[2] && b[1] < b[3])) {
      m.fail("bounds", "expected [xmin, ymin, xmax, ymax] with xmin < xmax and ymin < ymax");
    }
    limits::check_point({b[0], b[1]}, m.where() + ": figure.bounds corner");
    limits::check_point({b[2], b[3]}, m.where() + ": figure.bounds corner");
    f.bounds = render::Rect::from_corners({b[0], b[1]}, {b[2], b[3]});
  }
  if (m.has("width")) f.output.width_px = read_pixel_size(m, "width");
  if (m.has("height")) f.output.height_px = read_pixel_size(m, "height");
  if (m.has("dpi")) f.output.dpi = read_dpi(m);
  if (m.has("max_group")) {
    const double g = m.number("max_group");
    if (g != std::floor(g) || g < 1 || g > 64) m.fail("max_group", "expected a whole number of pursuers from 1 to 64");
    f.team.max_group = static_cast<int>(g);
  }
  if (m.has("region_speed")) {
    const double v = m.number("region_speed");
    if (!(std::isfinite(v) && v > 0.0)) m.fail("region_speed", "expected a positive speed below every pursuer's");
    f.team.region_speed = v;
  }
  const bool team_keys = m.has("max_group") || m.has("region_speed");
  if (team_keys && !scenario.is_team()) {
    m.fail(m.has("max_group") ? "max_group" : "region_speed", "applies to team scenarios (pursuers: and evaders: lists) only");
  }
  m.finish();
  return f;
}

render::Style find_figure_style(const std::string& style, const std::string& size, const std::string& preset) {
  if (preset.empty()) return render::find_style(style, game_roles());
  if (!size.empty()) {
    throw Error("a preset sets the figure size: give the preset '" + preset + "' or the size '" + size + "', not both");
  }
  const render::Preset found = render::find_preset(preset);  // an unknown preset fails first
  return render::with_preset(render::find_style(style, game_roles()), found);
}

render::Style settings_style(const FigureSettings& s) { return find_figure_style(s.style, s.size, s.preset); }

namespace {

render::Figure one_panel_figure(render::Panel panel, const FigureSettings& settings, const std::string& scenario_line) {
  render::Figure fig;
  if (settings.legend != LegendPosition::automatic && has(settings.layers, Layer::legend)) panel.legend = settings.legend;
  if (settings.bounds) panel.bounds = settings.bounds;  // else the panel's own (a team panel frames its action)
  fig.panels.push_back(std::move(panel));
  fig.caption = settings.caption.value_or(scenario_line);
  fig.size = settings.size;
  return fig;
}

}  // namespace

render::Figure scenario_figure(const GamePlay& play, const render::Style& style, const FigureSettings& settings) {
  return one_panel_figure(game_panel(play, style, settings.layers, settings.title), settings, scenario_caption(play));
}

render::Figure team_scenario_figure(const TeamGamePlay& play, const render::Style& style, const FigureSettings& settings) {
  return one_panel_figure(team_panel(play, style, settings.layers, settings.title, settings.bounds), settings,
                          team_caption(play));
}

}  // namespace tptdg::figures
