#pragma once
// The flags of the figure-making commands (render, paper, animate), applied over a scenario's
// `figure:` section.

#include <cxxopts.hpp>

#include "figure_settings.hpp"

namespace tptdg::cli {

/// Adds --style, --size, --width, --height, --dpi, --what, --title, --caption, --legend.
void add_figure_options(cxxopts::Options& options);

/// A --width/--height style flag: whole pixels from 1 to render::k_max_image_side.
int pixels(const cxxopts::ParseResult& args, const char* name);

/// Applies the flags (those given) over `settings`; throws tptdg::Error for bad values.
void apply_figure_flags(const cxxopts::ParseResult& args, figures::FigureSettings& settings);

}  // namespace tptdg::cli
