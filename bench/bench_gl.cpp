// The 3-D canvas on OSMesa: a 1280x720 value landscape from a 200x200 grid (about 80k triangles)
// with 4x MSAA, its zero contour, base outline and axes box; and a tube. Real time is what counts
// (llvmpipe rasterises in its own threads).
//
//   cmake --build build --target bench_gl && build/bench/bench_gl
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "tptdg/render/gl_axes.hpp"
#include "tptdg/render/gl_canvas.hpp"
#include "tptdg/render/gl_mesh.hpp"

using namespace tptdg::render;

namespace {

constexpr int k_width = 1280;
constexpr int k_height = 720;
constexpr double k_pi = std::numbers::pi;

double value(double x, double y) { return std::sqrt(x * x + 0.6 * y * y) - 1.0 + 0.15 * std::sin(3 * x); }

GlGrid grid(int n) {
  GlGrid g{-2.0, 2.0, -2.0, 2.0, n, n, {}};
  g.z.resize(static_cast<std::size_t>(n) * n);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      g.z[static_cast<std::size_t>(j) * n + i] = value(-2.0 + 4.0 * i / (n - 1), -2.0 + 4.0 * j / (n - 1));
    }
  }
  return g;
}

GlColor by_sign(const Vec3& p) {
  const float t = static_cast<float>(std::min(std::abs(p.z()) / 1.5, 1.0));
  return p.z() >= 0 ? GlColor{0.97f - 0.84f * t, 0.97f - 0.57f * t, 0.97f - 0.3f * t, 1.0f}
                    : GlColor{0.97f - 0.27f * t, 0.97f - 0.88f * t, 0.97f - 0.8f * t, 1.0f};
}

const GlBox k_box{Vec3(-2, -2, -1.2), Vec3(2, 2, 2)};

GlCamera camera() {
  GlCamera c;
  c.bounds = k_box;
  c.box_aspect = Vec3(1, 1, 0.7);
  c.margin_px = 60;
  return c;
}

GlScene landscape(const GlGrid& g, const GlView* view) {
  GlScene scene;
  scene.meshes.push_back(make_height_field(g));
  GlMesh& surface = scene.meshes.back();
  for (const Vec3& p : surface.positions) surface.values.push_back(p.z());
  surface.colormap = {{-1.5, GlColor::rgb(0x8B1A1A)}, {0.0, GlColor::rgb(0xF4A582)},
                      {0.0, GlColor::rgb(0x92C5DE)}, {2.0, GlColor::rgb(0x1F4E8C)}};
  GlPolyline contour;
  contour.closed = true;
  contour.width_px = 2.0;
  for (int k = 0; k < 400; ++k) {
    const double a = 2 * k_pi * k / 400;
    double lo = 0, hi = 2;
    for (int it = 0; it < 40; ++it) {
      const double m = 0.5 * (lo + hi);
      (value(m * std::cos(a), m * std::sin(a)) < 0 ? lo : hi) = m;
    }
    contour.points.emplace_back(lo * std::cos(a), lo * std::sin(a), 0.0);
  }
  scene.lines.push_back(contour);
  GlPolyline base;
  base.closed = true;
  for (int k = 0; k < 200; ++k) {
    const double a = 2 * k_pi * k / 200;
    base.points.emplace_back(0.5 * std::cos(a), 0.3 * std::sin(a), k_box.min.z());
  }
  scene.lines.push_back(base);
  if (view) {
    add_axes(scene, make_axes_box(k_box, GlAxisTicks{{-2, -1, 0, 1, 2}, {-2, -1, 0, 1, 2}, {-1, 0, 1, 2}},
                                  *view));
  }
  return scene;
}

// Render only: one canvas reused, scene built once (the steady state of a figure or animation).
void BM_landscape_render(benchmark::State& state) {
  const GlGrid g = grid(200);
  GlScene bare = landscape(g, nullptr);
  const GlView view = make_view(bare, camera(), k_width, k_height);
  const GlScene scene = landscape(g, &view);
  GlCanvas canvas(GlCanvasOptions{static_cast<int>(state.range(0)), static_cast<int>(state.range(1))});
  canvas.render(scene, view);  // warm up: context, shader compilation
  for (auto _ : state) {
    Image image = canvas.render(scene, view);
    benchmark::DoNotOptimize(image.pixels.data());
  }
  // The surface is the first non-backdrop mesh (add_axes puts the panes first).
  state.counters["triangles"] = static_cast<double>(scene.meshes[3].triangles.size() / 3);
}
BENCHMARK(BM_landscape_render)->Args({4, 1})->Args({0, 1})->Args({4, 2})->Unit(benchmark::kMillisecond)->UseRealTime();

// Everything a one-off figure pays: mesh from the grid, view, a new canvas (context, shaders,
// framebuffers), render. The grid values themselves are not included.
void BM_landscape_cold(benchmark::State& state) {
  const GlGrid g = grid(200);
  for (auto _ : state) {
    GlScene bare = landscape(g, nullptr);
    const GlView view = make_view(bare, camera(), k_width, k_height);
    const GlScene scene = landscape(g, &view);
    GlCanvas canvas;
    Image image = canvas.render(scene, view);
    benchmark::DoNotOptimize(image.pixels.data());
  }
}
BENCHMARK(BM_landscape_cold)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_height_field_mesh(benchmark::State& state) {
  const GlGrid g = grid(200);
  for (auto _ : state) {
    GlMesh mesh = make_height_field(g, by_sign);
    benchmark::DoNotOptimize(mesh.positions.data());
  }
}
BENCHMARK(BM_height_field_mesh)->Unit(benchmark::kMillisecond);

void BM_tube_render(benchmark::State& state) {
  std::vector<std::vector<Vec3>> rings;
  for (int r = 0; r <= 100; ++r) {
    const double t = r / 25.0;
    std::vector<Vec3> ring;
    for (int k = 0; k < 128; ++k) {
      const double a = 2 * k_pi * k / 128;
      ring.emplace_back(0.3 * std::sin(t) + (1 - 0.15 * t) * std::cos(a), 0.2 * t + 0.8 * std::sin(a), t);
    }
    rings.push_back(ring);
  }
  GlScene scene;
  scene.meshes.push_back(make_tube(rings));
  GlPolyline path;
  path.width_px = 2.5;
  path.hidden_color = GlColor{0.8f, 0.0f, 0.0f, 0.35f};
  for (int k = 0; k <= 200; ++k) {
    const double t = -0.5 + 5.0 * k / 200;
    path.points.emplace_back(-1.6 + 0.8 * t, 0.4 * std::cos(t), t);
  }
  scene.lines.push_back(path);
  GlCamera c;
  c.box_aspect = Vec3(1, 1, 1.3);
  const GlView view = make_view(scene, c, k_width, k_height);
  GlCanvas canvas;
  canvas.render(scene, view);
  for (auto _ : state) {
    Image image = canvas.render(scene, view);
    benchmark::DoNotOptimize(image.pixels.data());
  }
}
BENCHMARK(BM_tube_render)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
