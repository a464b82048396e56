#include "figure_build.hpp"
#include "game_report.hpp"
#include "landscape.hpp"
#include "run.hpp"
#include "figure_settings.hpp"
#include "scenario_options.hpp"
#include "tptdg/error.hpp"
#include "tptdg/limits.hpp"
#include "tptdg/parse.hpp"
#include "tptdg/version.hpp"

namespace tptdg::cli {

int report_command(int argc, char** argv, std::ostream& out) {
  cxxopts::Options options("tptdg-figure report",
                           "Compiles a self-contained HTML report and a PDF of the same content (printed by headless "
                           "Chromium) for one or more scenarios: parameters, solution table, 2-D figure, 3-D value "
                           "landscape and animation; a 3-D scenario (sphere or ellipsoid target): its figure and "
                           "animation in space.");
  options.positional_help("SCENARIO.yaml...");
  options.add_options()
      ("scenarios", "scenario files", cxxopts::value<std::vector<std::string>>())
      ("o,output", "output directory: report.html and report.pdf", cxxopts::value<std::string>())
      ("template", "a directory of report templates (as templates/report) to use instead of the built-in ones",
       cxxopts::value<std::string>())
      ("title", "report title", cxxopts::value<std::string>()->default_value("Target-defense game report"))
      ("style", "figure style", cxxopts::value<std::string>()->default_value("paper"))
      ("grid", "landscape grid size", cxxopts::value<std::string>()->default_value("120"))
      ("no-pdf", "write only the HTML")
      ("no-video", "leave out the animations")
      ("no-landscape", "leave out the 3-D landscapes")
      ("h,help", "show this help");
  options.parse_positional({"scenarios"});
  cxxopts::ParseResult args;
  if (parse_or_help(options, argc, argv, args, out)) return k_exit_ok;
  if (!args.count("scenarios")) throw Error("no scenario: pass one or more SCENARIO.yaml files");
  if (!args.count("output")) throw Error("no output directory: pass -o DIR");
  const int grid = parse_whole_argument(args["grid"].as<std::string>(), "--grid", figures::k_landscape_min_grid,
                                        figures::k_landscape_max_grid);
  const std::string title = limits::check_text(args["title"].as<std::string>(), "--title");

  figures::ReportSettings settings;
  settings.style = args["style"].as<std::string>();
  settings.video = !args.count("no-video");
  settings.landscape = !args.count("no-landscape");
  settings.grid = grid;
  const std::string template_dir = args.count("template") ? args["template"].as<std::string>() : "";
  const std::string out_dir = args["output"].as<std::string>();
  render::ReportOptions report;
  report.pdf = !args.count("no-pdf");

  // Check the templates and the output before the (slow) sections are made.
  render::check_report_templates(template_dir.empty() ? render::builtin_report_templates()
                                                      : render::load_report_templates(template_dir));
  figures::OutputDirectory output_dir(out_dir);
  render::check_report_output(out_dir, report);

  render::ReportModel model;
  model.title = title;
  model.generator = "tptdg " + std::string(version());
  for (const auto& path : args["scenarios"].as<std::vector<std::string>>()) {
    Scenario scenario = load_scenario(path);
    if (scenario.dimension() == 3) {  // the game in space: optimal play from the start
      scenario.require_complete();
      const figures::Game3dData game = figures::compute_game3d(scenario);
      print_warnings("report", game.solution.warnings);
      model.sections.push_back(figures::report_section(game, settings));
      continue;
    }
    if (scenario.is_team()) {
      scenario.require_complete_team();
      const figures::TeamGamePlay play =
          figures::play_team(scenario, scenario.target->build(), figures::read_figure_settings(scenario).team);
      print_warnings("report", play.target->warnings());
      model.sections.push_back(figures::team_report_section(play, settings));
      continue;
    }
    scenario.require_complete();
    const figures::GamePlay play = figures::play(scenario);
    print_warnings("report", play.target->warnings());
    model.sections.push_back(figures::report_section(play, settings));
  }
  const render::ReportOutputs written = render::write_report(model, template_dir, out_dir, report);
  output_dir.keep();
  out << "wrote: " << written.html_path << "\n";
  if (!written.pdf_path.empty()) out << "wrote: " << written.pdf_path << "\n";
  return k_exit_ok;
}

}  // namespace tptdg::cli
