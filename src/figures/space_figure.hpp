#pragma once
// A 3-D scenario's figure in space as `render` draws it, for every front end that draws one (the
// CLI's render, the Python package's render and figure): the game solved and meshed
// (compute_game3d), the figure settings' style, title, caption and size, and a camera.

#include <string>
#include <vector>

#include "figure_settings.hpp"
#include "tptdg/render/cairo_canvas.hpp"
#include "view3d.hpp"

namespace tptdg::figures {

struct SpaceFigure {
  Figure3d figure;  ///< draw it with render_file / render_bytes and figure.output
  render::Style style;
  std::vector<std::string> warnings;  ///< the target's and the solver's, for the front end to print
};

/// The figure of a 3-D scenario: `view`'s camera (game3d_view_defaults() unless the front end
/// changed it), its title, caption and size from `settings`. Throws tptdg::Error for a bad view,
/// `figure: bounds` (a 3-D view frames everything it draws), an output `format` that cannot hold
/// the raster (PGF, TikZ), and whatever compute_game3d rejects.
SpaceFigure space_figure(const Scenario& scenario, const FigureSettings& settings, View3dOptions view,
                         render::OutputFormat format);

}  // namespace tptdg::figures
