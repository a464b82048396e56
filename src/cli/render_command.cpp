#include "figure_options.hpp"
#include "game_panel.hpp"
#include "run.hpp"
#include "scenario_options.hpp"
#include "tptdg/error.hpp"
#include "tptdg/render/cairo_canvas.hpp"

namespace tptdg::cli {

int render_command(int argc, char** argv, std::ostream& out) {
  cxxopts::Options options("tptdg-figure render",
                           "Draws a scenario: target, barrier curve, Apollonius circle, trajectories and the "
                           "game's points, as PNG, SVG or PDF (by the extension of -o).");
  add_scenario_options(options);
  add_simulation_options(options);
  add_figure_options(options);
  options.add_options()
      ("o,output", "output file: .png, .svg or .pdf", cxxopts::value<std::string>())
      ("view", "plane (the evader's plane, pursuer fixed at its start)",
       cxxopts::value<std::string>()->default_value("plane"));
  cxxopts::ParseResult args;
  if (parse_or_help(options, argc, argv, args, out)) return k_exit_ok;
  if (!args.count("output")) throw Error("no output file: pass -o FILE.png, FILE.svg or FILE.pdf");
  const std::string path = args["output"].as<std::string>();
  render::format_from_path(path);  // an unknown extension fails before any work
  const std::string view = args["view"].as<std::string>();
  if (view != "plane") throw Error("unknown --view '" + view + "'; use plane");

  const Scenario scenario = scenario_from(args);
  figures::FigureSettings settings = figures::read_figure_settings(scenario);
  apply_figure_flags(args, settings);
  const render::Style style = render::find_style(settings.style, figures::game_roles());
  const figures::GamePlay play = figures::play(scenario);
  print_warnings("render", play.target->warnings());
  render::render_file(figures::scenario_figure(play, style, settings), style, path, settings.output);
  return k_exit_ok;
}

}  // namespace tptdg::cli
