// Uses an installed tptdg the way a downstream program would: solves the game, draws the scenario's
// figure and writes an HTML report of it into the directory given as argv[1], then prints the
// templates directory the library reads its styles from (the test checks it is the installed one).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "tptdg/figures/figure_settings.hpp"
#include "tptdg/figures/game_panel.hpp"
#include "tptdg/figures/game_report.hpp"
#include "tptdg/game.hpp"
#include "tptdg/render/cairo_canvas.hpp"
#include "tptdg/render/report.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: downstream OUT_DIR\n");
    return 2;
  }
  const std::filesystem::path out = argv[1];
  tptdg::Scenario scenario;
  scenario.target = tptdg::TargetSpec{};
  scenario.target->kind = tptdg::TargetSpec::Kind::circle;
  scenario.pursuer.position = tptdg::Vec2(0, -2);
  scenario.pursuer.speed = 1.0;
  scenario.evader.position = tptdg::Vec2(3, 2);
  scenario.evader.speed = 0.5;

  const auto target = scenario.target->build();
  const tptdg::GameSolution s = tptdg::solve_game(*target, scenario.state(), scenario.speeds());
  std::printf("B = %.6f\n", s.barrier);

  const tptdg::figures::GamePlay play = tptdg::figures::play(scenario);
  tptdg::figures::FigureSettings settings;
  settings.style = "web";
  const tptdg::render::Style style = tptdg::render::find_style(settings.style, tptdg::figures::game_roles());
  const std::string png = (out / "figure.png").string();
  tptdg::render::render_file(tptdg::figures::scenario_figure(play, style, settings), style, png, settings.output);

  tptdg::figures::ReportSettings report;
  report.style = "web";
  report.landscape = false;
  report.video = false;
  tptdg::render::ReportModel model;
  model.title = "Downstream";
  model.sections.push_back(tptdg::figures::report_section(play, report));
  tptdg::render::ReportOptions options;
  options.pdf = false;
  const tptdg::render::ReportOutputs written = tptdg::render::write_report(model, "", out.string(), options);

  std::printf("templates: %s\n", tptdg::render::templates_dir().c_str());
  const bool ok = std::isfinite(s.barrier) && s.game == tptdg::GameKind::capture &&
                  std::filesystem::file_size(png) > 1000 && std::filesystem::file_size(written.html_path) > 1000;
  return ok ? 0 : 1;
}
