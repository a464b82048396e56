#include "space_figure.hpp"

#include "game3d.hpp"
#include "tptdg/error.hpp"

namespace tptdg::figures {

SpaceFigure space_figure(const Scenario& scenario, const FigureSettings& settings, View3dOptions view,
                         render::OutputFormat format) {
  if (format == render::OutputFormat::pgf || format == render::OutputFormat::tikz) {
    throw Error("a 3-D scenario is drawn as a raster layer, which PGF and TikZ output cannot hold; write .png, .svg, .pdf or .eps");
  }
  validate(view);
  if (settings.bounds) throw Error("figure: bounds applies to 2-D scenarios; a 3-D view frames everything it draws: leave it out");
  render::Style style = settings_style(settings);
  view.title = settings.title;
  view.caption = settings.caption;
  view.size = settings.size;
  const auto [width, height] = view3d_pixel_size(style, settings.size, settings.output);
  const Game3dData data = compute_game3d(scenario);
  Figure3d figure = game3d_figure(data, style, view, width, height);
  std::vector<std::string> warnings = data.target->warnings();
  warnings.insert(warnings.end(), data.solution.warnings.begin(), data.solution.warnings.end());
  return {std::move(figure), std::move(style), std::move(warnings)};
}

}  // namespace tptdg::figures
