#pragma once
// The flags of the figure-making commands (render, paper, animate), applied over a scenario's
// `figure:` section.

#include <cxxopts.hpp>

#include <optional>
#include <string>

#include "figure_settings.hpp"

namespace tptdg::cli {

/// Adds --style, --size, --preset, --width, --height, --dpi, --what, --title, --caption, --legend, --bounds.
void add_figure_options(cxxopts::Options& options);

/// Adds --bounds XMIN,YMIN,XMAX,YMAX (the world rectangle to show) to `group`.
void add_bounds_option(cxxopts::Options& options, const std::string& group);

/// The --bounds rectangle if given; throws tptdg::Error unless it is four finite numbers with
/// XMIN < XMAX and YMIN < YMAX.
std::optional<render::Rect> bounds_from(const cxxopts::ParseResult& args);

/// A --width/--height style flag: whole pixels from 1 to render::k_max_image_side.
int pixels(const cxxopts::ParseResult& args, const char* name);

/// Applies the flags (those given) over `settings`; throws tptdg::Error for bad values.
void apply_figure_flags(const cxxopts::ParseResult& args, figures::FigureSettings& settings);

/// Adds --max-group and, with `region_speed`, --region-speed (team figures) to `group`.
void add_team_figure_options(cxxopts::Options& options, const std::string& group, bool region_speed);

/// Applies --max-group and --region-speed over `team`; throws tptdg::Error when one is given for a
/// two-player scenario, or has a bad value.
void apply_team_figure_flags(const cxxopts::ParseResult& args, const Scenario& scenario, figures::TeamFigureOptions& team);

}  // namespace tptdg::cli
