#include <cmath>
#include <string>

#include "figure_options.hpp"
#include "game3d.hpp"
#include "space_figure.hpp"
#include "game_panel.hpp"
#include "landscape.hpp"
#include "run.hpp"
#include "scenario_options.hpp"
#include "tptdg/error.hpp"
#include "tptdg/parse.hpp"
#include "tptdg/render/cairo_canvas.hpp"
#include "tptdg/render/pgf_canvas.hpp"
#include "tube.hpp"
#include "tptdg/format.hpp"

namespace tptdg::cli {
namespace {

double degrees(const cxxopts::ParseResult& args, const char* name) {
  return parse_number_argument(args[name].as<std::string>(), std::string("--") + name);
}

// A 3-D scenario drawn in space (game3d.hpp): the only view of it, so the plane's and the 2-D
// views' flags are errors, as are outputs that cannot hold its raster.
int render_in_space(const cxxopts::ParseResult& args, const Scenario& scenario, const std::string& path,
                    render::OutputFormat format) {
  for (const char* flag : {"view", "grid", "what", "legend", "bounds", "svg-text"}) {
    if (!args.count(flag)) continue;
    const std::string given = std::string("--") + flag + (std::string(flag) == "view" ? " " + args["view"].as<std::string>() : "");
    throw Error(given + " applies to 2-D scenarios; a 3-D scenario (a sphere, an ellipsoid or an h(x, y, z) target) is drawn in space: "
                        "leave it out");
  }
  figures::View3dOptions view3d = figures::game3d_view_defaults();
  if (args.count("azimuth")) view3d.azimuth_deg = degrees(args, "azimuth");
  if (args.count("elevation")) view3d.elevation_deg = degrees(args, "elevation");
  figures::FigureSettings settings = figures::read_figure_settings(scenario);
  apply_figure_flags(args, settings);
  const figures::SpaceFigure f = figures::space_figure(scenario, settings, view3d, format);
  print_warnings("render", f.warnings);
  render::render_file(f.figure.figure, f.style, path, f.figure.output);
  return k_exit_ok;
}

}  // namespace

int render_command(int argc, char** argv, std::ostream& out) {
  cxxopts::Options options("tptdg-figure render",
                           "Draws a scenario as PNG, SVG, PDF, EPS, or PGF/TikZ for LaTeX (by the extension of -o): the evader's plane "
                           "(target, barrier curve, Apollonius circle, trajectories, the game's points), the "
                           "value landscape, or the barrier tube; a team scenario: the players with their names, each "
                           "evader's lens, the assignment, the team barrier B_all = 0 and the team play; a 3-D scenario "
                           "in space (target, barrier surface, Apollonius sphere, the simulated paths).");
  add_scenario_options(options);
  add_simulation_options(options);
  add_figure_options(options);
  add_team_figure_options(options, "figure", true);
  options.add_options()
      ("o,output", "output file: .png, .svg, .pdf, .eps, .pgf or .tikz", cxxopts::value<std::string>())
      ("svg-text", "SVG output with <text> elements in the style's fonts (editable in Inkscape) instead of glyph outlines")
      ("latex-preamble", "print the preamble lines a LaTeX document needs to \\input the .pgf/.tikz output "
                         "(of --style, default paper), and exit")
      ("view", "plane (the evader's plane, pursuer fixed at its start), landscape (the value over the "
               "evader's plane, 3-D) or tube (the barrier curve for the moving pursuer stacked in time, 3-D)",
       cxxopts::value<std::string>()->default_value("plane"));
  options.add_options("3-D view")
      ("azimuth", "camera azimuth, degrees counter-clockwise from +x (default: landscape -125, tube -60, 3-D scenario -60)",
       cxxopts::value<std::string>())
      ("elevation", "camera elevation, degrees from -90 to 90 (default: landscape 40, tube 22, 3-D scenario 25)",
       cxxopts::value<std::string>())
      ("grid", "landscape: value grid nodes per side, " + std::to_string(figures::k_landscape_min_grid) + " to " +
                   std::to_string(figures::k_landscape_max_grid) + " (default " +
                   std::to_string(figures::k_landscape_default_grid) + ")",
       cxxopts::value<std::string>());
  cxxopts::ParseResult args;
  if (parse_or_help(options, argc, argv, args, out)) return k_exit_ok;
  if (args.count("latex-preamble")) {
    out << render::latex_preamble(render::find_style(args.count("style") ? args["style"].as<std::string>() : "paper",
                                                     figures::game_roles()));
    return k_exit_ok;
  }
  if (!args.count("output")) throw Error("no output file: pass -o FILE.png, FILE.svg, FILE.pdf, FILE.eps, FILE.pgf or FILE.tikz");
  const std::string path = args["output"].as<std::string>();
  const render::OutputFormat format = render::format_from_path(path);  // an unknown extension fails before any work
  const Scenario scenario = scenario_from(args, Scenario::EvaderPosition::required, Teams::allowed);
  if (scenario.dimension() == 3) return render_in_space(args, scenario, path, format);
  const std::string view = args["view"].as<std::string>();
  if (view != "plane" && view != "landscape" && view != "tube") {
    throw Error("unknown --view " + quote_input(view) + "; use plane, landscape or tube");
  }
  const bool three_d = view != "plane";
  const bool svg_text = args.count("svg-text") > 0;
  if (svg_text && format != render::OutputFormat::svg) {
    throw Error("--svg-text applies to .svg output only, not '" + path + "'; write FILE.svg or drop --svg-text");
  }
  if (svg_text && three_d) {
    throw Error("--svg-text applies to --view plane only: a 3-D view is a raster layer, which SVG text output cannot hold");
  }
  if (three_d && (format == render::OutputFormat::pgf || format == render::OutputFormat::tikz)) {
    throw Error("--view " + view + " draws its 3-D view as a raster layer, which PGF and TikZ output cannot hold; "
                "write .png, .svg, .pdf or .eps");
  }
  for (const char* flag : {"azimuth", "elevation"}) {
    if (!three_d && args.count(flag)) {
      throw Error(std::string("--") + flag + " applies to --view landscape and tube, not plane");
    }
  }
  if (view != "landscape" && args.count("grid")) throw Error("--grid applies to --view landscape only");
  if (view == "tube" && args.count("bounds")) throw Error("--bounds applies to --view plane and landscape, not tube");
  for (const char* flag : {"what", "legend"}) {
    if (three_d && args.count(flag)) throw Error(std::string("--") + flag + " applies to --view plane only");
  }

  // Everything the flags can get wrong is checked before the game is played.
  figures::View3dOptions view3d =
      view == "tube" ? figures::tube_view_defaults() : figures::landscape_view_defaults();
  if (args.count("azimuth")) view3d.azimuth_deg = degrees(args, "azimuth");
  if (args.count("elevation")) view3d.elevation_deg = degrees(args, "elevation");
  figures::validate(view3d);
  const int grid = args.count("grid") ? parse_whole_argument(args["grid"].as<std::string>(), "--grid",
                                                             figures::k_landscape_min_grid, figures::k_landscape_max_grid)
                                      : figures::k_landscape_default_grid;

  figures::FigureSettings settings = figures::read_figure_settings(scenario);
  apply_figure_flags(args, settings);
  apply_team_figure_flags(args, scenario, settings.team);
  settings.output.svg_text = svg_text;
  const render::Style style = figures::settings_style(settings);
  if (scenario.is_team()) {
    if (three_d) throw Error("--view " + view + " draws a two-player game; a team scenario is drawn in the plane (--view plane)");
    if (has(settings.layers, figures::Layer::dispersal)) {
      throw Error("--what dispersal: a team figure has no dispersal curve (it belongs to one pursuer's Apollonius centre); drop it");
    }
    const figures::TeamGamePlay play = figures::play_team(scenario, scenario.target->build(), settings.team);
    print_warnings("render", play.target->warnings());
    print_warnings("render", play.solution.warnings);
    render::render_file(figures::team_scenario_figure(play, style, settings), style, path, settings.output);
    return k_exit_ok;
  }
  if (!three_d) {
    const figures::GamePlay play = figures::play(scenario);
    print_warnings("render", play.target->warnings());
    render::render_file(figures::scenario_figure(play, style, settings), style, path, settings.output);
    return k_exit_ok;
  }
  view3d.title = settings.title;
  view3d.caption = settings.caption;
  view3d.size = settings.size;
  const auto [width, height] = figures::view3d_pixel_size(style, settings.size, settings.output);
  const figures::GamePlay play = figures::play(scenario);
  print_warnings("render", play.target->warnings());
  figures::Figure3d figure;
  if (view == "landscape") {
    const figures::LandscapeData data = figures::compute_landscape(play, grid, settings.bounds);
    if (data.failed_cells > 0) {
      print_warnings("render", {std::to_string(data.failed_cells) +
                                " grid nodes where the attack point did not converge are left out of the surface"});
    }
    figure = figures::landscape_figure(data, style, view3d, width, height);
  } else {
    const figures::TubeData data = figures::compute_tube(play);
    figure = figures::tube_figure(data, style, view3d, width, height);
  }
  render::render_file(figure.figure, style, path, figure.output);
  return k_exit_ok;
}

}  // namespace tptdg::cli
