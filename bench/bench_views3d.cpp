// The 3-D views: the value grid of the landscape (the expensive part, threaded), one 1280x720
// landscape frame (GL render, labels, Cairo composition), both together as the CLI does them,
// the barrier tube, and the game in space (a 3-D scenario: solve and meshes, then a frame). Wall-clock times (UseRealTime): the grid runs on several threads.
#include <benchmark/benchmark.h>

#include <string>

#include "game3d.hpp"
#include "game_panel.hpp"
#include "game_play.hpp"
#include "landscape.hpp"
#include "tptdg/render/cairo_canvas.hpp"
#include "tube.hpp"

using namespace tptdg;

namespace {

// examples/paper-capture.yaml, built in code.
Scenario paper_capture() {
  Scenario s;
  s.source = "bench";
  TargetSpec target;
  target.expression = "x^4 + x^2*y^2 - 2*x*y^2 - 2*y^3 + y^4";
  s.target = target;
  s.pursuer.position = Vec2(1.0, -0.5);
  s.pursuer.speed = 1.0;
  s.evader.position = Vec2(3.0, 1.0);
  s.evader.speed = 0.7;
  s.simulation.dt = 0.001;
  s.simulation.t_max = 20.0;
  return s;
}

const figures::GamePlay& capture_play() {
  static const figures::GamePlay play = figures::play(paper_capture());
  return play;
}

// The paper's Figure 1(b): pure pursuit against the optimal evader.
const figures::GamePlay& pursuit_play() {
  static const figures::GamePlay play = [] {
    Scenario s = paper_capture();
    s.pursuer.strategy = "pure-pursuit";
    return figures::play(s);
  }();
  return play;
}

const render::Style& style() {
  static const render::Style s = render::find_style("paper", figures::game_roles());
  return s;
}

void BM_LandscapeGrid(benchmark::State& state) {
  const auto& play = capture_play();
  const int grid = static_cast<int>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  for (auto _ : state) benchmark::DoNotOptimize(figures::compute_landscape(play, grid, std::nullopt, threads));
  state.SetLabel(std::to_string(grid) + "x" + std::to_string(grid) + ", " +
                 (threads == 0 ? std::string("hardware") : std::to_string(threads)) + " threads");
}
BENCHMARK(BM_LandscapeGrid)->Args({200, 1})->Args({200, 0})->Unit(benchmark::kMillisecond)->UseRealTime();

// One frame from a computed grid, with a kept canvas (as an animation would render it).
void BM_LandscapeFrame(benchmark::State& state) {
  const auto data = figures::compute_landscape(capture_play(), 200);
  render::GlCanvas canvas;
  const auto options = figures::landscape_view_defaults();
  for (auto _ : state) benchmark::DoNotOptimize(figures::render_landscape(data, style(), options, 1280, 720, &canvas));
}
BENCHMARK(BM_LandscapeFrame)->Unit(benchmark::kMillisecond)->UseRealTime();

// A frame of a turning camera: steady framing (margins probed at 12 azimuths), azimuth moving.
void BM_LandscapeOrbitFrame(benchmark::State& state) {
  const auto data = figures::compute_landscape(capture_play(), 200);
  render::GlCanvas canvas;
  auto options = figures::landscape_view_defaults();
  options.steady = true;
  for (auto _ : state) {
    options.azimuth_deg += 3.0;
    benchmark::DoNotOptimize(figures::render_landscape(data, style(), options, 1280, 720, &canvas));
  }
}
BENCHMARK(BM_LandscapeOrbitFrame)->Unit(benchmark::kMillisecond)->UseRealTime();

// What `render --view landscape --width 1280 --height 720 -o x.png` does after playing the game:
// the 200x200 grid, the frame, and the PNG bytes, with a fresh canvas.
void BM_LandscapeGridRenderPng(benchmark::State& state) {
  const auto& play = capture_play();
  const auto options = figures::landscape_view_defaults();
  for (auto _ : state) {
    const auto data = figures::compute_landscape(play, 200);
    const auto f = figures::landscape_figure(data, style(), options, 1280, 720);
    benchmark::DoNotOptimize(render::render_bytes(f.figure, style(), render::OutputFormat::png, f.output));
  }
}
BENCHMARK(BM_LandscapeGridRenderPng)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_TubeRings(benchmark::State& state) {
  const auto& play = pursuit_play();
  for (auto _ : state) benchmark::DoNotOptimize(figures::compute_tube(play));
}
BENCHMARK(BM_TubeRings)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_TubeFrame(benchmark::State& state) {
  const auto data = figures::compute_tube(pursuit_play());
  render::GlCanvas canvas;
  const auto options = figures::tube_view_defaults();
  for (auto _ : state) benchmark::DoNotOptimize(figures::render_tube(data, style(), options, 1280, 720, &canvas));
}
BENCHMARK(BM_TubeFrame)->Unit(benchmark::kMillisecond)->UseRealTime();

// examples/ellipsoid-3d.yaml, built in code.
Scenario ellipsoid_3d() {
  Scenario s;
  s.source = "bench";
  TargetSpec target;
  target.kind = TargetSpec::Kind::ellipsoid;
  target.center3 = Vec3(0.0, 0.0, 0.0);
  target.semi_axes3 = Vec3(2.0, 1.0, 0.7);
  target.rotation3_deg = Vec3(30.0, 20.0, 10.0);
  s.target = target;
  s.pursuer.position = Vec2(0.5, -2.5);
  s.pursuer.z = 1.0;
  s.pursuer.speed = 1.0;
  s.evader.position = Vec2(3.0, 1.5);
  s.evader.z = 1.0;
  s.evader.speed = 0.7;
  return s;
}

// Solving at the start (Ipopt's attack point) and meshing the target and the barrier surface.
void BM_Game3dCompute(benchmark::State& state) {
  const Scenario s = ellipsoid_3d();
  for (auto _ : state) benchmark::DoNotOptimize(figures::compute_game3d(s));
}
BENCHMARK(BM_Game3dCompute)->Unit(benchmark::kMillisecond)->UseRealTime();

// One 1280x720 frame of the game in space, with a kept canvas (translucent triangles sorted).
void BM_Game3dFrame(benchmark::State& state) {
  const auto data = figures::compute_game3d(ellipsoid_3d());
  render::GlCanvas canvas;
  const auto options = figures::game3d_view_defaults();
  for (auto _ : state) benchmark::DoNotOptimize(figures::render_game3d(data, style(), options, 1280, 720, &canvas));
}
BENCHMARK(BM_Game3dFrame)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
