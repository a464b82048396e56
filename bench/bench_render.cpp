// A 1280x720 animation-frame-like figure (slides style) with a few thousand segments: layout
// alone, drawing into an image, and drawing plus PNG encoding and writing.
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>

#include "tptdg/render/cairo_canvas.hpp"

namespace {

using namespace tptdg;
using namespace tptdg::render;

const std::vector<std::string> k_roles{
    "target",        "barrier",       "apollonius",    "dominance",     "pursuer_path",
    "evader_path",   "pursuer_start", "evader_start",  "pursuer_final", "evader_final",
    "capture_point", "projection",    "attack_point",  "crossing",      "target_surface", "barrier_surface", "apollonius_surface"};

struct Fixture {
  Style style = find_style("slides", k_roles);
  Figure figure;
  std::size_t segments = 0;

  Fixture() {
    Panel p;
    Scene& s = p.scene;
    auto curve = [&](int n, auto f) {
      std::vector<Vec2> pts;
      for (int i = 0; i <= n; ++i) pts.push_back(f(static_cast<double>(i) / n));
      segments += pts.size() - 1;
      return pts;
    };
    s.add_path(curve(600, [](double t) {
                 return Vec2(1.2 * std::cos(2 * M_PI * t), 0.8 * std::sin(2 * M_PI * t));
               }),
               true, style.role("target"), {"Target", 1});
    s.add_path(curve(800, [](double t) {
                 const double x = -3 + 6 * t;
                 return Vec2(x, 1.5 + 0.25 * x * x);
               }),
               false, style.role("barrier"), {"Barrier", 1});
    const std::vector<Vec2> pp = curve(1500, [](double t) {
      return Vec2(2.5 - 2.0 * t + 0.05 * std::sin(40 * t), 4.0 - 2.3 * t + 0.3 * std::sin(3 * t));
    });
    const std::vector<Vec2> ep = curve(1500, [](double t) {
      return Vec2(-2.5 + 1.7 * t + 0.05 * std::cos(30 * t), 4.2 - 1.6 * t);
    });
    s.add_circle(Vec2(-1, 2.6), 0.9, style.role("dominance"));
    s.add_circle(Vec2(-1, 2.6), 0.9, style.role("apollonius"), {"Apollonius circle", 1});
    s.add_path(pp, false, style.role("pursuer_path"), {"Pursuer", 2});
    s.add_path(ep, false, style.role("evader_path"), {"Evader", 2});
    s.add_arrow_along(pp, 0.5, style.role("pursuer_path"));
    s.add_arrow_along(ep, 0.5, style.role("evader_path"));
    s.add_marker(pp.front(), style.role("pursuer_start"), {"Pursuer", 3});
    s.add_marker(ep.front(), style.role("evader_start"), {"Evader", 3});
    s.add_marker(pp.back(), style.role("capture_point"), {"Capture point", 4});
    s.add_text({pp.front(), "<i>x</i><sub>P</sub>(0)", Vec2(6, 0), Anchor::west});
    p.x_label = "<i>x</i>";
    p.y_label = "<i>y</i>";
    p.title = "<i>t</i> = 1.25";
    figure.panels.push_back(std::move(p));
    figure.caption = "Frame of an animation";
  }
};

RenderOptions hd() {
  RenderOptions o;
  o.width_px = 1280;
  o.height_px = 720;
  return o;
}

void BM_Layout(benchmark::State& state) {
  Fixture f;
  for (auto _ : state) benchmark::DoNotOptimize(layout_figure(f.figure, f.style));
  state.counters["segments"] = static_cast<double>(f.segments);
}
BENCHMARK(BM_Layout)->Unit(benchmark::kMillisecond);

void BM_RenderImage(benchmark::State& state) {
  Fixture f;
  for (auto _ : state) benchmark::DoNotOptimize(render_image(f.figure, f.style, hd()));
  state.counters["segments"] = static_cast<double>(f.segments);
}
BENCHMARK(BM_RenderImage)->Unit(benchmark::kMillisecond);

void BM_RenderPngFile(benchmark::State& state) {
  Fixture f;
  const std::string path =
      (std::filesystem::temp_directory_path() / "tptdg_bench_render.png").string();
  for (auto _ : state) render_file(f.figure, f.style, path, hd());
  std::filesystem::remove(path);
  state.counters["segments"] = static_cast<double>(f.segments);
}
BENCHMARK(BM_RenderPngFile)->Unit(benchmark::kMillisecond);

void BM_RenderSvg(benchmark::State& state) {
  Fixture f;
  for (auto _ : state) benchmark::DoNotOptimize(render_bytes(f.figure, f.style, OutputFormat::svg));
}
BENCHMARK(BM_RenderSvg)->Unit(benchmark::kMillisecond);

}  // namespace
