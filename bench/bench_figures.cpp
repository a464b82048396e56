// Figure speed targets (issue 3): `tptdg-figure paper` (4 panels and 2 composites, 3 formats each)
// under 1.5 s wall on the 2-core machine; a single 1280x720 PNG figure under 60 ms. Issue 11: the
// PGF of Figure 1 under 50 ms and 300 KB; pdflatex of a document with all six in PGF under 10 s.
// Issue 8: one animation frame of 10 pursuers against 10 evaders at 1280x720 under 60 ms.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>

#include <time.h>

#include "figure_build.hpp"
#include "game_panel.hpp"
#include "paper_figures.hpp"
#include "team_animation.hpp"
#include "tptdg/render/cairo_canvas.hpp"

namespace {

using namespace tptdg;
using namespace tptdg::figures;

// Everything the paper command does after parsing its flags: play the scenarios, lay out and
// encode 18 files, two figures at a time.
void paper_command_equivalent(benchmark::State& state) {
  const auto dir = std::filesystem::temp_directory_path() / "tptdg-bench-paper";
  std::filesystem::create_directories(dir);
  for (auto _ : state) {
    BuildOptions o;
    o.output_dir = dir.string();
    o.jobs = 2;
    o.force = true;
    build_figures(paper_figure_jobs("paper", {"png", "svg", "pdf"}), o);
  }
  std::filesystem::remove_all(dir);
}
BENCHMARK(paper_command_equivalent)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);

// One 1280x720 PNG of the paper's scenario in the slides style, drawn and encoded to bytes.
void png_1280x720(benchmark::State& state) {
  const GamePlay g = play(paper_capture_scenario());
  const render::Style style = render::find_style("slides", game_roles());
  render::Figure fig;
  fig.panels.push_back(game_panel(g, style, default_layers()));
  fig.caption = scenario_caption(g);
  for (auto _ : state) {
    benchmark::DoNotOptimize(render::render_bytes(fig, style, render::OutputFormat::png, {1280, 720, std::nullopt}));
  }
}
BENCHMARK(png_1280x720)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same including the play (solve, barrier curve, simulation).
void play_and_png_1280x720(benchmark::State& state) {
  const render::Style style = render::find_style("slides", game_roles());
  for (auto _ : state) {
    const GamePlay g = play(paper_capture_scenario());
    render::Figure fig;
    fig.panels.push_back(game_panel(g, style, default_layers()));
    benchmark::DoNotOptimize(render::render_bytes(fig, style, render::OutputFormat::png, {1280, 720, std::nullopt}));
  }
}
BENCHMARK(play_and_png_1280x720)->Unit(benchmark::kMillisecond)->UseRealTime();

// The paper's Figure 1 (two panels, shared legend, caption) from its played scenarios to the bytes
// of `format`, layout included; the bytes are reported as a counter.
void encode_figure_1(benchmark::State& state, render::OutputFormat format, const render::RenderOptions& options) {
  PlayCache cache;
  const auto jobs = paper_figure_jobs("paper", {"pgf"});
  const auto job = std::find_if(jobs.begin(), jobs.end(), [](const FigureJob& j) { return j.name == "fig1"; });
  const render::Style style = render::find_style(job->style, game_roles());
  const render::Figure fig = make_figure(*job, style, cache);
  std::size_t bytes = 0;
  for (auto _ : state) {
    const std::string out = render::render_bytes(fig, style, format, options);
    bytes = out.size();
    benchmark::DoNotOptimize(out);
  }
  state.counters["bytes"] = static_cast<double>(bytes);
}

void pgf_figure_1(benchmark::State& state) { encode_figure_1(state, render::OutputFormat::pgf, {}); }
BENCHMARK(pgf_figure_1)->Unit(benchmark::kMillisecond)->UseRealTime();

void eps_figure_1(benchmark::State& state) { encode_figure_1(state, render::OutputFormat::eps, {}); }
BENCHMARK(eps_figure_1)->Unit(benchmark::kMillisecond)->UseRealTime();

void svg_text_figure_1(benchmark::State& state) {
  render::RenderOptions options;
  options.svg_text = true;
  encode_figure_1(state, render::OutputFormat::svg, options);
}
BENCHMARK(svg_text_figure_1)->Unit(benchmark::kMillisecond)->UseRealTime();

// pdflatex of one document that inputs all six paper figures as PGF (the files written once).
void pdflatex_six_pgf_figures(benchmark::State& state) {
  const auto dir = std::filesystem::temp_directory_path() / "tptdg-bench-pgf";
  std::filesystem::create_directories(dir);
  BuildOptions o;
  o.output_dir = dir.string();
  o.force = true;
  const auto jobs = paper_figure_jobs("paper", {"pgf"});
  build_figures(jobs, o);
  std::ofstream doc(dir / "all.tex");
  doc << "\\documentclass{article}\n\\usepackage{pgf}\n\\textwidth=7.2in\n\\begin{document}\n";
  for (const FigureJob& j : jobs) doc << "\\noindent\\input{" << j.name << ".pgf}\n\n";
  doc << "\\end{document}\n";
  doc.close();
  const std::string command =
      "cd '" + dir.string() + "' && pdflatex -interaction=nonstopmode -halt-on-error all.tex > /dev/null 2>&1";
  for (auto _ : state) {
    if (std::system(command.c_str()) != 0) state.SkipWithError("pdflatex failed (is TeX Live installed?)");
  }
  std::filesystem::remove_all(dir);
}
BENCHMARK(pdflatex_six_pgf_figures)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

// One frame of a 10-vs-10 team animation at 1280x720 in the slides style, as `animate` draws it:
// the moment recomputed (positions, the assignment solved afresh with groups of two, a lens per
// evader), drawn. Players over the ring 2 to 6 radii round the unit circle (fixed seed); the
// frame in the middle of the play.
void team_frame_10v10_1280x720(benchmark::State& state) {
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> radius(2.0, 6.0), angle(0.0, 6.283185307179586), pursuer(1.0, 1.3),
      evader(0.5, 0.9);
  Scenario s;
  s.target = TargetSpec{};
  s.target->kind = TargetSpec::Kind::circle;
  std::vector<PlayerSpec> pursuers, evaders;
  for (int k = 0; k < 20; ++k) {
    const double r = radius(rng), a = angle(rng);
    PlayerSpec p;
    p.position = Vec2(r * std::cos(a), r * std::sin(a));
    p.speed = k < 10 ? pursuer(rng) : evader(rng);
    p.name = (k < 10 ? "P" : "E") + std::to_string(k % 10 + 1);
    (k < 10 ? pursuers : evaders).push_back(p);
  }
  set_players(s, pursuers, evaders);
  s.simulation.dt = 0.01;
  auto g = std::make_shared<const TeamGamePlay>(play_team(s, s.target->build(), {}));
  const render::Style style = render::find_style("slides", game_roles());
  const FrameClock clock = make_frame_clock(g->result.t_final, {30.0, 2.0, std::nullopt}, "nothing");
  const TeamAnimation animation(g, style, clock, default_layers(), 1280, 720);
  const int frame = clock.frames / 2;
  render::Image image;
  std::size_t groups = 0;
  // The two parts' CPU time on this thread (the machine's load inflates wall time).
  const auto cpu_ms = [] {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
  };
  double moment_ms = 0.0, draw_ms = 0.0;
  for (auto _ : state) {
    const double start = cpu_ms();
    groups = team_moment_at(*g, clock.time_of(frame)).assignment.size();
    const double solved = cpu_ms();
    animation.draw(frame, image);
    moment_ms += solved - start;
    draw_ms += cpu_ms() - solved;
  }
  state.counters["groups"] = static_cast<double>(groups);
  state.counters["moment_cpu_ms"] = moment_ms / static_cast<double>(state.iterations());
  state.counters["draw_cpu_ms"] = draw_ms / static_cast<double>(state.iterations());
}
BENCHMARK(team_frame_10v10_1280x720)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
