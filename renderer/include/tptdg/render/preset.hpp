#pragma once
/// \file
/// Venue presets (templates/presets.yaml): the figure size and type sizes a journal or a slide
/// format asks for (IEEE, Elsevier, AIAA columns, beamer frames), applied over any style, with
/// dash patterns for the line roles so that every curve stays distinguishable in greyscale print.

#include <map>
#include <string>
#include <vector>

#include "tptdg/render/style.hpp"

namespace tptdg::render {

struct Preset {
  std::string name;         ///< "ieee-column"
  std::string description;  ///< what it is for, with its source
  FigureSize size;          ///< the figure width; height 0 is automatic
  double font_size_pt = 8.0;
  double tick_font_size_pt = 7.0;
  double legend_font_size_pt = 7.0;
  double title_font_size_pt = 8.0;
  double caption_font_size_pt = 8.0;
  /// Dash patterns per role, in multiples of the role's line width (so they suit any style).
  std::map<std::string, std::vector<double>> dashes;
};

/// Reads a presets file (see templates/presets.yaml); throws tptdg::Error "FILE:LINE:COLUMN: ..."
/// for unknown keys and bad values.
std::vector<Preset> load_presets(const std::string& path);

/// templates_dir()/presets.yaml, the shipped presets.
std::string presets_path();

/// The preset called `name` in presets_path(); throws tptdg::Error listing the
/// known presets for any other name.
Preset find_preset(const std::string& name);

/// `style` at the preset's size (a size named after the preset, made the default) and font sizes,
/// its line roles dashed as the preset says (roles the style lacks are skipped).
Style with_preset(Style style, const Preset& preset);

}  // namespace tptdg::render
