// Figure speed targets (issue 3): `tptdg-figure paper` (4 panels and 2 composites, 3 formats each)
// under 1.5 s wall on the 2-core machine; a single 1280x720 PNG figure under 60 ms.
#include <benchmark/benchmark.h>

#include <filesystem>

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
  fig.panels.push_back(game_panel(g, style, all_layers()));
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
    fig.panels.push_back(game_panel(g, style, all_layers()));
    benchmark::DoNotOptimize(render::render_bytes(fig, style, render::OutputFormat::png, {1280, 720, std::nullopt}));
  }
}
BENCHMARK(play_and_png_1280x720)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
