// Tests of the 3-D views: the value landscape (signed value, grid, zero crossing on the barrier
// curve, thread independence, mesh cut at the target, rendered colours), the barrier tube (rings,
// crossing at t_switch), the shared layout (options, sizes, determinism) and the CLI's --view.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "game_panel.hpp"
#include "game_play.hpp"
#include "landscape.hpp"
#include "tptdg/apollonius.hpp"
#include "tptdg/error.hpp"
#include "tptdg/game.hpp"
#include "tptdg/render/cairo_canvas.hpp"
#include "tptdg/render/image.hpp"
#include "tube.hpp"
#include "view3d.hpp"

using namespace tptdg;
using render::Vec3;

namespace {

const std::string k_examples = std::string(TPTDG_SOURCE_DIR) + "/examples/";

// The paper's capture scenario; with pure pursuit it is the paper's Figure 1(b) play.
const figures::GamePlay& paper_play(bool pure_pursuit = false) {
  static const figures::GamePlay optimal = [] {
    return figures::play(load_scenario(k_examples + "paper-capture.yaml"));
  }();
  static const figures::GamePlay pursuit = [] {
    Scenario s = load_scenario(k_examples + "paper-capture.yaml");
    s.pursuer.strategy = "pure-pursuit";
    return figures::play(s);
  }();
  return pure_pursuit ? pursuit : optimal;
}

const render::Style& paper_style() {
  static const render::Style style = render::find_style("paper", figures::game_roles());
  return style;
}

struct Rgb {
  int r, g, b;
};

Rgb pixel(const render::Image& image, double x, double y) {
  const int i = std::clamp(static_cast<int>(std::floor(x)), 0, image.width - 1);
  const int j = std::clamp(static_cast<int>(std::floor(y)), 0, image.height - 1);
  const std::uint32_t p = image.at(i, j);
  return {static_cast<int>((p >> 16) & 0xFF), static_cast<int>((p >> 8) & 0xFF),
          static_cast<int>(p & 0xFF)};
}

double distance_to_loops(const std::vector<std::vector<Vec2>>& loops, const Vec2& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& loop : loops) {
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const Vec2& a = loop[i];
      const Vec2& b = loop[(i + 1) % loop.size()];
      const Vec2 ab = b - a;
      const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-300), 0.0, 1.0);
      best = std::min(best, (a + t * ab - p).norm());
    }
  }
  return best;
}

Vec2 node(const render::GlGrid& g, int i, int j) {
  return {g.x_min + (g.x_max - g.x_min) * i / (g.nx - 1), g.y_min + (g.y_max - g.y_min) * j / (g.ny - 1)};
}

double z_at(const render::GlGrid& g, int i, int j) {
  return g.z[static_cast<std::size_t>(j) * static_cast<std::size_t>(g.nx) + static_cast<std::size_t>(i)];
}

// The grid's own zero crossings: the sign changes along grid edges, interpolated linearly.
std::vector<Vec2> zero_crossings(const render::GlGrid& g) {
  std::vector<Vec2> out;
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      for (const auto [di, dj] : {std::array<int, 2>{1, 0}, std::array<int, 2>{0, 1}}) {
        if (i + di >= g.nx || j + dj >= g.ny) continue;
        const double a = z_at(g, i, j);
        const double b = z_at(g, i + di, j + dj);
        if (!std::isfinite(a) || !std::isfinite(b) || (a > 0.0) == (b > 0.0)) continue;
        const double t = a / (a - b);
        out.push_back(node(g, i, j) + t * (node(g, i + di, j + dj) - node(g, i, j)));
      }
    }
  }
  return out;
}

figures::View3dOptions from_above() {
  figures::View3dOptions o;
  o.azimuth_deg = -90.0;
  o.elevation_deg = 90.0;
  return o;
}

}  // namespace

TEST_SUITE("views3d") {
  TEST_CASE("signed_value: +B in the capture set, -Va in the attack set, NaN in the target") {
    const figures::GamePlay& g = paper_play();
    const Target& target = *g.target;
    const double gamma = g.speeds.gamma();
    const Vec2 xp = g.start.pursuer;
    int capture = 0, attack = 0;
    for (int k = 0; k < 60; ++k) {
      const Vec2 xe(-2.5 + 6.5 * std::fmod(0.618034 * k, 1.0), -1.0 + 6.0 * std::fmod(0.414214 * k + 0.1, 1.0));
      CAPTURE(xe.transpose());
      const double v = figures::signed_value(target, xp, xe, gamma);
      if (!(target.h(xe) > 0.0)) {
        CHECK(std::isnan(v));
        continue;
      }
      const double b = barrier(target, {xp, xe}, gamma);
      const double value = game_value(target, {xp, xe}, gamma);
      if (b > 0.0) {
        CHECK(v == doctest::Approx(value).epsilon(1e-12));
        CHECK(v == doctest::Approx(b).epsilon(1e-12));
        ++capture;
      } else {
        CHECK(v == doctest::Approx(-value).epsilon(1e-12));
        CHECK(v <= 0.0);
        ++attack;
      }
    }
    CHECK(capture > 5);
    CHECK(attack > 5);
    // At the start state: the paper's B = Vc = 0.140051.
    CHECK(figures::signed_value(target, xp, g.start.evader, gamma) == doctest::Approx(0.140051).epsilon(1e-5));
  }

  TEST_CASE("compute_landscape: the grid is the same with 1 thread and with several") {
    const figures::GamePlay& g = paper_play();
    const auto one = figures::compute_landscape(g, 60, std::nullopt, 1);
    const auto three = figures::compute_landscape(g, 60, std::nullopt, 3);
    const auto many = figures::compute_landscape(g, 60, std::nullopt, 0);
    REQUIRE(one.grid.z.size() == 3600u);
    for (const auto* other : {&three, &many}) {
      REQUIRE(other->grid.z.size() == one.grid.z.size());
      CHECK(std::memcmp(one.grid.z.data(), other->grid.z.data(), one.grid.z.size() * sizeof(double)) == 0);
      CHECK(std::memcmp(one.h.data(), other->h.data(), one.h.size() * sizeof(double)) == 0);
      CHECK(other->failed_cells == one.failed_cells);
      CHECK(other->inside_cells == one.inside_cells);
    }
    CHECK(one.failed_cells == 0);
    CHECK(one.inside_cells > 0);
    CHECK(one.min_value < 0.0);
    CHECK(one.max_value > 0.0);
  }

  TEST_CASE("compute_landscape: the surface's zero crossing lies on the closed-form barrier curve") {
    const figures::GamePlay& g = paper_play();
    const auto d = figures::compute_landscape(g, 200);
    CHECK(d.failed_cells == 0);
    const double cell = std::max((d.grid.x_max - d.grid.x_min) / (d.grid.nx - 1),
                                 (d.grid.y_max - d.grid.y_min) / (d.grid.ny - 1));
    const std::vector<Vec2> crossings = zero_crossings(d.grid);
    REQUIRE(crossings.size() > 200u);
    double worst = 0.0;
    for (const Vec2& p : crossings) worst = std::max(worst, distance_to_loops(g.barrier.loops, p));
    MESSAGE("largest distance of a grid zero crossing to the barrier curve: " << worst / cell << " cells");
    CHECK(worst < 0.5 * cell);
    // All round the curve: every 10-degree sector about the target's interior point has crossings,
    // and every point of the curve has a crossing within a cell.
    const Vec2 c = g.target->interior_point();
    std::array<int, 36> sectors{};
    for (const Vec2& p : crossings) {
      const double a = std::atan2(p.y() - c.y(), p.x() - c.x()) + std::numbers::pi;
      ++sectors[static_cast<std::size_t>(std::min(35.0, std::floor(a / (2 * std::numbers::pi) * 36)))];
    }
    for (std::size_t k = 0; k < sectors.size(); ++k) {
      CAPTURE(k);
      CHECK(sectors[k] > 0);
    }
    for (const Vec2& b : g.barrier.points()) {
      double nearest = std::numeric_limits<double>::infinity();
      for (const Vec2& p : crossings) nearest = std::min(nearest, (p - b).norm());
      CAPTURE(b.transpose());
      CHECK(nearest < cell);
    }
  }

  TEST_CASE("compute_landscape: bad grid sizes and extents are errors") {
    const figures::GamePlay& g = paper_play();
    CHECK_THROWS_WITH_AS(figures::compute_landscape(g, 7), doctest::Contains("--grid 7"), Error);
    CHECK_THROWS_WITH_AS(figures::compute_landscape(g, 2001), doctest::Contains("8 to 2000"), Error);
    CHECK_THROWS_AS(figures::compute_landscape(g, 20, render::Rect::from_corners({0, 0}, {0, 1})), Error);
    // Entirely inside the target: nothing to draw.
    CHECK_THROWS_WITH_AS(figures::compute_landscape(g, 10, render::Rect::from_corners({0.5, 0.8}, {0.7, 1.0})),
                         doctest::Contains("no grid node lies outside the target"), Error);
  }

  TEST_CASE("landscape_content: an extent that cuts the barrier and the target clips what is drawn") {
    const figures::GamePlay& g = paper_play();
    const auto d = figures::compute_landscape(g, 40, render::Rect::from_corners({-1.0, -1.0}, {2.5, 3.0}));
    CHECK(d.grid.x_min == -1.0);
    CHECK(d.grid.y_max == 3.0);
    const figures::View3dContent c = figures::landscape_content(d, paper_style());
    int finite = 0;
    for (const auto& line : c.scene.lines) {
      for (const Vec3& p : line.points) {
        if (!std::isfinite(p.x())) continue;
        ++finite;
        CHECK(p.x() >= -1.0);
        CHECK(p.x() <= 2.5);
        CHECK(p.y() >= -1.0);
        CHECK(p.y() <= 3.0);
      }
    }
    CHECK(finite > 100);
    CHECK(c.scene.markers.size() == 1u);  // the evader's start (3, 1) is outside, the pursuer's inside
    CHECK(c.legend.size() == 3u);
    CHECK_NOTHROW(figures::landscape_figure(d, paper_style(), figures::landscape_view_defaults(), 400, 300));
  }

  TEST_CASE("landscape_mesh: the surface is cut on the target's boundary at -|xE - xP|") {
    const figures::GamePlay& g = paper_play();
    const auto d = figures::compute_landscape(g, 50);
    const render::GlMesh mesh = figures::landscape_mesh(d);
    REQUIRE(mesh.values.size() == mesh.positions.size());
    int cuts = 0;
    for (std::size_t k = 0; k < mesh.positions.size(); ++k) {
      const Vec2 p = mesh.positions[k].head<2>();
      CHECK(mesh.values[k] == mesh.positions[k].z());
      CHECK(g.target->h(p) > 0.0);  // nothing inside the target
      if (std::abs(g.target->h(p)) < 1e-9) {
        ++cuts;
        CHECK(mesh.positions[k].z() == doctest::Approx(-(p - d.pursuer).norm()).epsilon(1e-12));
      }
    }
    CHECK(cuts > 20);
    // The level line at 0 of the mesh is the grid's zero crossing: on the barrier curve.
    const render::GlPolyline zero = figures::landscape_contours(mesh, {0.0});
    const double cell = (d.grid.x_max - d.grid.x_min) / (d.grid.nx - 1);
    int pieces = 0;
    for (const Vec3& p : zero.points) {
      if (!std::isfinite(p.x())) continue;
      ++pieces;
      CHECK(distance_to_loops(g.barrier.loops, p.head<2>()) < 0.5 * cell);
    }
    CHECK(pieces > 100);
  }

  TEST_CASE("render_landscape: seen from above, capture is blue, attack red, barrier and target dark") {
    const figures::GamePlay& g = paper_play();
    const auto d = figures::compute_landscape(g, 120);
    const render::Style& style = paper_style();
    const figures::Figure3d f = figures::landscape_figure(d, style, from_above(), 900, 900);
    const render::Image image = render::render_image(f.figure, style, f.output);
    REQUIRE(image.width == 900);
    REQUIRE(image.height == 900);
    const figures::View3dContent content = figures::landscape_content(d, style);
    const render::GlGrid& grid = d.grid;
    // Nodes well inside each region and away from the level lines (drawn at whole values).
    int blue = 0, red = 0;
    for (int j = 4; j < grid.ny - 4; j += 7) {
      for (int i = 4; i < grid.nx - 4; i += 7) {
        const double z = z_at(grid, i, j);
        if (!std::isfinite(z) || std::abs(z) < 0.4 || std::abs(z - std::round(z)) < 0.15) continue;
        bool clear = true;  // no node within 2 cells is inside the target or of the other sign
        for (int dj = -2; dj <= 2; ++dj) {
          for (int di = -2; di <= 2; ++di) {
            const double w = z_at(grid, i + di, j + dj);
            clear = clear && std::isfinite(w) && (w > 0.0) == (z > 0.0);
          }
        }
        const Vec2 p = node(grid, i, j);
        // Not under the players' start markers.
        if (!clear || (p - d.pursuer).norm() < 0.4 || (p - d.evader).norm() < 0.4) continue;
        const auto at = f.view.project(Vec3(p.x(), p.y(), z));
        const Rgb c = pixel(image, at.x, at.y);
        CAPTURE(p.transpose());
        CAPTURE(z);
        if (z > 0.0) {
          CHECK(c.b > c.r + 50);
          ++blue;
        } else {
          CHECK(c.r > c.b + 50);
          ++red;
        }
      }
    }
    CHECK(blue > 30);
    CHECK(red > 20);
    // The closed-form barrier curve at height 0 and the target outline at the base are dark lines.
    int barrier_dark = 0, barrier_total = 0;
    const auto barrier_points = g.barrier.points();
    for (std::size_t k = 0; k < barrier_points.size(); k += 10) {
      const auto at = f.view.project(Vec3(barrier_points[k].x(), barrier_points[k].y(), 0.0));
      const Rgb c = pixel(image, at.x, at.y);
      barrier_dark += c.r + c.g + c.b < 200;
      ++barrier_total;
    }
    CHECK(barrier_dark >= barrier_total * 95 / 100);
    int target_dark = 0, target_total = 0;
    const auto& reference = g.target->boundary().front()->reference();
    for (std::size_t k = 0; k < reference.size(); k += 16) {
      const Vec2& p = reference[k].point;
      const auto at = f.view.project(Vec3(p.x(), p.y(), content.box.min.z()));
      const Rgb c = pixel(image, at.x, at.y);
      target_dark += c.r + c.g + c.b < 250;
      ++target_total;
    }
    MESSAGE("dark target outline samples: " << target_dark << " of " << target_total);
    CHECK(target_dark >= target_total * 9 / 10);
  }

  TEST_CASE("landscape_figure: renders are byte-identical and of the size asked for") {
    const figures::GamePlay& g = paper_play();
    const auto d = figures::compute_landscape(g, 60);
    const render::Style& style = paper_style();
    const auto a = figures::landscape_figure(d, style, figures::landscape_view_defaults(), 640, 480);
    const auto b = figures::landscape_figure(d, style, figures::landscape_view_defaults(), 640, 480);
    const std::string pa = render::render_bytes(a.figure, style, render::OutputFormat::png, a.output);
    const std::string pb = render::render_bytes(b.figure, style, render::OutputFormat::png, b.output);
    CHECK(pa == pb);
    const render::Image image = figures::render_landscape(d, style, figures::landscape_view_defaults(), 640, 480);
    CHECK(image.width == 640);
    CHECK(image.height == 480);
    // A reused canvas gives the same pixels.
    render::GlCanvas canvas;
    const render::Image again = figures::render_landscape(d, style, figures::landscape_view_defaults(), 640, 480, &canvas);
    CHECK(again.pixels == image.pixels);
    // Vector formats embed the raster under vector text, deterministically too.
    const std::string sa = render::render_bytes(a.figure, style, render::OutputFormat::svg, a.output);
    CHECK(sa.find("<svg") != std::string::npos);
    CHECK(sa.find("<image") != std::string::npos);
    CHECK(sa == render::render_bytes(b.figure, style, render::OutputFormat::svg, b.output));
    CHECK(render::render_bytes(a.figure, style, render::OutputFormat::pdf, a.output) ==
          render::render_bytes(b.figure, style, render::OutputFormat::pdf, b.output));
  }

  TEST_CASE("landscape_figure: labels stay inside the image and apart at several angles") {
    const figures::GamePlay& g = paper_play();
    const auto d = figures::compute_landscape(g, 40);
    const render::Style& style = paper_style();
    for (const auto angles : {std::array<double, 2>{-125, 40}, std::array<double, 2>{-60, 30},
                                std::array<double, 2>{30, 20}, std::array<double, 2>{150, 60},
                                std::array<double, 2>{-90, 90}, std::array<double, 2>{-45, 0},
                                std::array<double, 2>{-100, -30}}) {
      const double az = angles[0], el = angles[1];  // not a structured binding: CAPTURE takes it by reference
      CAPTURE(az);
      CAPTURE(el);
      figures::View3dOptions o;
      o.azimuth_deg = az;
      o.elevation_deg = el;
      for (const auto shape : {std::array<int, 3>{1280, 720, 0}, std::array<int, 3>{800, 800, 0},
                              std::array<int, 3>{1280, 720, 1}}) {
        const int w = shape[0], h = shape[1], steady = shape[2];  // not a structured binding: CAPTURE takes it by reference
        CAPTURE(w);
        CAPTURE(steady);
        o.steady = steady != 0;
        const figures::Figure3d f = figures::landscape_figure(d, style, o, w, h);
        const auto [layout, size] = render::resolve_render(f.figure, style, f.output);
        const render::PanelLayout& pl = layout.panels.at(0);
        std::vector<render::Rect> boxes;
        std::vector<std::string> names;
        for (const auto& t : pl.scene_texts) {
          boxes.push_back(t.box);
          names.push_back(t.markup);
        }
        if (pl.legend) {
          boxes.push_back(pl.legend->box);
          names.push_back("legend");
        }
        for (std::size_t i = 0; i < boxes.size(); ++i) {
          CHECK(pl.plot.contains(boxes[i], 1e-6));
          for (std::size_t j = i + 1; j < boxes.size(); ++j) {
            CAPTURE(names[i]);
            CAPTURE(names[j]);
            CHECK_FALSE(boxes[i].intersects(boxes[j]));
          }
        }
      }
    }
  }

  TEST_CASE("landscape_figure: steady framing is the same at every azimuth") {
    const figures::GamePlay& g = paper_play();
    const auto d = figures::compute_landscape(g, 30);
    const render::Style& style = paper_style();
    const render::GlBox box = figures::landscape_content(d, style).box;
    const Vec3 centre = 0.5 * (box.min + box.max);
    const Vec3 top(centre.x(), centre.y(), box.max.z());
    figures::View3dOptions o = figures::landscape_view_defaults();
    o.steady = true;
    std::optional<render::GlProjected> c0, t0;
    for (double az : {-125.0, 0.0, 77.0, 200.0, 359.0}) {
      CAPTURE(az);
      o.azimuth_deg = az;
      const figures::Figure3d f = figures::landscape_figure(d, style, o, 960, 540);
      const auto c = f.view.project(centre);
      const auto t = f.view.project(top);
      if (!c0) {
        c0 = c;
        t0 = t;
      }
      CHECK(c.x == doctest::Approx(c0->x).epsilon(1e-9));
      CHECK(c.y == doctest::Approx(c0->y).epsilon(1e-9));
      CHECK(t.y == doctest::Approx(t0->y).epsilon(1e-9));  // the same scale
    }
  }

  TEST_CASE("view3d: bad camera angles and sizes are errors") {
    figures::View3dOptions o;
    o.azimuth_deg = std::numeric_limits<double>::quiet_NaN();
    CHECK_THROWS_WITH_AS(figures::validate(o), doctest::Contains("--azimuth"), Error);
    o.azimuth_deg = std::numeric_limits<double>::infinity();
    CHECK_THROWS_AS(figures::validate(o), Error);
    o.azimuth_deg = 725.0;  // any finite azimuth turns round
    CHECK_NOTHROW(figures::validate(o));
    for (double e : {90.5, -91.0, std::numeric_limits<double>::quiet_NaN()}) {
      o.elevation_deg = e;
      CHECK_THROWS_WITH_AS(figures::validate(o), doctest::Contains("--elevation"), Error);
    }
    o.elevation_deg = -90.0;
    CHECK_NOTHROW(figures::validate(o));

    const figures::GamePlay& g = paper_play();
    const auto d = figures::compute_landscape(g, 20);
    const render::Style& style = paper_style();
    CHECK_THROWS_WITH_AS(figures::landscape_figure(d, style, figures::landscape_view_defaults(), 2000, 120),
                         doctest::Contains("too small"), Error);
    CHECK_NOTHROW(figures::landscape_figure(d, style, figures::landscape_view_defaults(), 120, 90));
    CHECK_THROWS_AS(figures::landscape_figure(d, style, figures::landscape_view_defaults(), 0, 90), Error);
    render::RenderOptions out;
    CHECK(figures::view3d_pixel_size(style, "", out) == std::pair<int, int>(2100, 1575));  // 3.5 in at 600 dpi, 4:3
    out.width_px = 1000;
    CHECK(figures::view3d_pixel_size(style, "", out) == std::pair<int, int>(1000, 750));
    out.height_px = 200;
    CHECK(figures::view3d_pixel_size(style, "", out) == std::pair<int, int>(1000, 200));
    out.width_px.reset();
    CHECK(figures::view3d_pixel_size(style, "", out) == std::pair<int, int>(267, 200));
  }

  TEST_CASE("compute_tube: rings of equal size on the barrier of the moving pursuer") {
    const figures::GamePlay& g = paper_play(true);
    const figures::TubeData d = figures::compute_tube(g, 40, 120);
    REQUIRE(g.simulation.t_switch);
    REQUIRE(d.switch_ring);
    CHECK(d.times.size() == 41u);  // 40 equal steps and t_switch
    CHECK(d.rings.size() == d.times.size());
    CHECK(d.times.front() == 0.0);
    CHECK(d.times.back() == doctest::Approx(g.simulation.t_final));
    CHECK(std::is_sorted(d.times.begin(), d.times.end()));
    CHECK(d.times[*d.switch_ring] == *g.simulation.t_switch);
    const double gamma = g.speeds.gamma();
    for (std::size_t k = 0; k < d.rings.size(); ++k) {
      CAPTURE(k);
      REQUIRE(d.rings[k].size() == 120u);
      const Vec2 xp = figures::state_at(g.simulation, d.times[k]).pursuer;
      double worst = 0.0, area = 0.0, length = 0.0;
      std::size_t worst_i = 0;
      for (std::size_t i = 0; i < d.rings[k].size(); ++i) {
        const Vec2& p = d.rings[k][i];
        const Vec2& q = d.rings[k][(i + 1) % d.rings[k].size()];
        const double b = std::abs(barrier(*g.target, {xp, p}, gamma));
        if (b > worst) {
          worst = b;
          worst_i = i;
        }
        area += cross(p, q) / 2.0;
        length += (q - p).norm();
      }
      CAPTURE(worst_i);
      CAPTURE(d.rings[k][worst_i].transpose());
      CHECK(worst < 1e-8);  // barrier_curve's exact points
      CHECK(area > 0.0);    // counter-clockwise
      if (k + 1 < d.rings.size()) {
        // Point 0 moves little from ring to ring: the tube does not twist.
        CHECK((d.rings[k][0] - d.rings[k + 1][0]).norm() < 0.05 * length);
      }
    }
    // The same rings whatever the thread count.
    const figures::TubeData one = figures::compute_tube(g, 40, 120, 1);
    for (std::size_t k = 0; k < d.rings.size(); ++k) CHECK(one.rings[k] == d.rings[k]);
    CHECK_THROWS_AS(figures::compute_tube(g, 1, 120), Error);
    CHECK_THROWS_AS(figures::compute_tube(g, 40, 4), Error);
  }

  TEST_CASE("tube: the evader's line pierces the tube at t_switch (the paper's Figure 1(b))") {
    const figures::GamePlay& g = paper_play(true);
    const double ts = *g.simulation.t_switch;
    const figures::TubeData d = figures::compute_tube(g);
    const std::vector<double> crossings = figures::tube_crossings(d);
    // The rings are polylines through exact curve points: the evader at t_switch lies on the true
    // curve, a chord's sagitta (about 1e-3) off the drawn one.
    const double spacing = d.times[1] - d.times[0];
    REQUIRE(crossings.size() == 1u);
    CHECK(std::abs(crossings[0] - ts) < 0.25 * spacing);
    MESSAGE("crossing: " << crossings[0] << ", t_switch " << ts << ", ring spacing " << spacing);
    // Outside the tube before, inside after (the attack set).
    CHECK(figures::signed_distance_to_ring(d.rings[*d.switch_ring - 1], figures::state_at(g.simulation, d.times[*d.switch_ring - 1]).evader) > 0.0);
    CHECK(figures::signed_distance_to_ring(d.rings[*d.switch_ring + 1], figures::state_at(g.simulation, d.times[*d.switch_ring + 1]).evader) < 0.0);
    // Without the ring at t_switch, the crossing found between its neighbours is still there.
    figures::TubeData coarse = d;
    coarse.times.erase(coarse.times.begin() + static_cast<std::ptrdiff_t>(*d.switch_ring));
    coarse.rings.erase(coarse.rings.begin() + static_cast<std::ptrdiff_t>(*d.switch_ring));
    const std::vector<double> c = figures::tube_crossings(coarse);
    REQUIRE(c.size() == 1u);
    CHECK(std::abs(c[0] - ts) < 0.25 * spacing);
    MESSAGE("crossing between rings: " << c[0] << ", t_switch " << ts);

    // In the picture, the crossing marker sits where the line meets the tube.
    const render::Style& style = paper_style();
    const figures::Figure3d f = figures::tube_figure(d, style, figures::tube_view_defaults(), 960, 720);
    const render::Image image = render::render_image(f.figure, style, f.output);
    const auto at = f.view.project(Vec3(d.evader_at_switch.x(), d.evader_at_switch.y(), ts));
    const Rgb mark = pixel(image, at.x, at.y);
    CHECK(mark.r > 200);
    CHECK(mark.g > 160);
    CHECK(mark.b < 100);
  }

  TEST_CASE("tube_figure: renders are byte-identical, and a game over at t = 0 is an error") {
    const figures::GamePlay& g = paper_play(true);
    const figures::TubeData d = figures::compute_tube(g, 24, 64);
    const render::Style& style = paper_style();
    const auto a = figures::tube_figure(d, style, figures::tube_view_defaults(), 640, 480);
    const auto b = figures::tube_figure(d, style, figures::tube_view_defaults(), 640, 480);
    CHECK(render::render_bytes(a.figure, style, render::OutputFormat::png, a.output) ==
          render::render_bytes(b.figure, style, render::OutputFormat::png, b.output));
    Scenario s = load_scenario(k_examples + "paper-capture.yaml");
    s.evader.position = Vec2(1.0, 1.0);  // inside the target: attack at t = 0
    const figures::GamePlay over = figures::play(s);
    CHECK_THROWS_WITH_AS(figures::compute_tube(over), doctest::Contains("ends at t = 0"), Error);
  }

  TEST_CASE("render --view: 3-D views from the command line, and their errors") {
    const std::string dir = std::filesystem::temp_directory_path() / "tptdg-views3d-cli";
    std::filesystem::create_directories(dir);
    const std::string capture = k_examples + "paper-capture.yaml";
    SUBCASE("landscape and tube as PNG at the size asked for, byte-identical run to run") {
      for (const std::string view : {"landscape", "tube"}) {
        CAPTURE(view);
        std::vector<std::string> args{"render", capture, "--view", view, "--width", "480", "--height", "360",
                                      "-o", dir + "/" + view + ".png"};
        if (view == "landscape") args.insert(args.end(), {"--grid", "40", "--azimuth", "-100", "--elevation", "35"});
        if (view == "tube") args.insert(args.end(), {"--pursuer-strategy", "pure-pursuit"});
        const CliResult r = run_cli(args);
        CHECK(r.status == 0);
        CHECK(r.error_lines() == 0);
        const render::Image image = render::read_png(dir + "/" + view + ".png");
        CHECK(image.width == 480);
        CHECK(image.height == 360);
        const std::string first = read_file(dir + "/" + view + ".png");
        REQUIRE(run_cli(args).status == 0);
        CHECK(read_file(dir + "/" + view + ".png") == first);
      }
    }
    SUBCASE("SVG and PDF embed the raster under vector labels") {
      for (const std::string ext : {"svg", "pdf"}) {
        const CliResult r = run_cli({"render", capture, "--view", "landscape", "--grid", "30", "--width", "400",
                                     "-o", dir + "/l." + ext});
        CHECK(r.status == 0);
        const std::string bytes = read_file(dir + "/l." + ext);
        CHECK(bytes.find(ext == "svg" ? "<svg" : "%PDF") != std::string::npos);
      }
    }
    SUBCASE("bad input: one line, exit 2") {
      auto bad = [&](std::vector<std::string> more, const std::string& message) {
        std::vector<std::string> args{"render", capture, "-o", dir + "/bad.png"};
        args.insert(args.end(), more.begin(), more.end());
        const CliResult r = run_cli(args);
        CAPTURE(message);
        CHECK(r.status == 2);
        CHECK(r.out.empty());
        CHECK(r.error_lines() == 1);
        CHECK(r.err.find(message) != std::string::npos);
      };
      bad({"--view", "surface"}, "unknown --view 'surface'; use plane, landscape or tube");
      bad({"--view", "landscape", "--elevation", "95"}, "--elevation must be a number of degrees from -90 to 90");
      bad({"--view", "landscape", "--elevation", "nan"}, "--elevation");
      bad({"--view", "tube", "--azimuth", "inf"}, "--azimuth");
      bad({"--view", "landscape", "--azimuth", "east"}, "--azimuth");
      bad({"--view", "landscape", "--grid", "5"}, "--grid 5: use a whole number from 8 to 2000");
      bad({"--view", "landscape", "--grid", "50.5"}, "--grid 50.5");
      bad({"--view", "tube", "--grid", "50"}, "--grid applies to --view landscape only");
      bad({"--azimuth", "30"}, "--azimuth applies to --view landscape and tube");
      bad({"--view", "landscape", "--what", "target"}, "--what applies to --view plane only");
      bad({"--view", "landscape", "--width", "2000", "--height", "120", "--grid", "10"}, "too small");
    }
    std::filesystem::remove_all(dir);
  }
}
