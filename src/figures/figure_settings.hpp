#pragma once
// The `figure:` section of a scenario file and the command-line flags that override it.

#include <optional>
#include <string>

#include "game_play.hpp"
#include "team_play.hpp"
#include "layers.hpp"
#include "tptdg/render/cairo_canvas.hpp"
#include "tptdg/render/figure.hpp"
#include "tptdg/yaml_reader.hpp"

namespace tptdg::figures {

struct FigureSettings {
  std::string style = "paper";              ///< a style name or a style file
  std::string size;                         ///< a size of the style ("column"); empty: its default
  std::string preset;                       ///< a venue preset (render/preset.hpp); empty: none
  Layers layers = default_layers();
  std::string title;                        ///< panel title (markup)
  std::optional<std::string> caption;       ///< figure caption (markup); unset: the scenario line
  render::LegendPosition legend = render::LegendPosition::automatic;
  std::optional<render::Rect> bounds;       ///< world rectangle; unset: fit everything
  render::RenderOptions output;             ///< pixel size or dpi
  TeamFigureOptions team;                   ///< team scenarios: max_group, region_speed
};

/// Reads `figure:` (keys style, size, preset, layers, title, caption, legend, bounds, width, height, dpi;
/// for team scenarios max_group and region_speed)
/// with line and column in errors; defaults where the section or a key is missing.
FigureSettings read_figure_settings(const Scenario& scenario);

/// A whole number of pixels from 1 to render::k_max_image_side at `key` (width, height), and a
/// resolution from 1 to 9600 at `dpi`: shared by scenario `figure:` sections and manifests.
int read_pixel_size(YamlMap& m, const char* key);
double read_dpi(YamlMap& m);

/// The caption a --caption flag or a `caption:` key gives: the word `none` is no caption (the
/// document sets its own), anything else is markup.
std::string caption_text(const std::string& given);

/// The style `style` (a name or a file), at the preset's size and type sizes if `preset` names
/// one. Throws tptdg::Error for an unknown style or preset, or a preset together with a `size`.
render::Style find_figure_style(const std::string& style, const std::string& size, const std::string& preset);

/// find_figure_style() of the settings' style, size and preset.
render::Style settings_style(const FigureSettings& settings);

/// Parses a legend position name ("automatic", "none", "upper_right", ..., "outside_below").
render::LegendPosition parse_legend_position(const std::string& name);

/// A one-panel figure of a played scenario.
render::Figure scenario_figure(const GamePlay& play, const render::Style& style, const FigureSettings& settings);
/// The same for a played team scenario (team_panel, team_caption).
render::Figure team_scenario_figure(const TeamGamePlay& play, const render::Style& style, const FigureSettings& settings);

}  // namespace tptdg::figures
