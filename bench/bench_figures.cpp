// Figure speed targets (issue 3): `tptdg-figure paper` (4 panels and 2 composites, 3 formats each)
// under 1.5 s wall on the 2-core machine; a single 1280x720 PNG figure under 60 ms. Issue 11: the
// PGF of Figure 1 under 50 ms and 300 KB; pdflatex of a document with all six in PGF under 10 s.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "figure_build.hpp"
#include "game_panel.hpp"
#include "paper_figures.hpp"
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

}  // namespace
