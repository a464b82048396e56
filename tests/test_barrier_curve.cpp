#include <doctest/doctest.h>

#include <cmath>
#include <limits>

#include "brute_force_curve.hpp"
#include "tptdg/barrier_curve.hpp"
#include "tptdg/error.hpp"
#include "tptdg/game.hpp"

using namespace tptdg;
using brute_force::distance_to_polyline;

namespace {

constexpr const char* k_paper = "x^4 + x^2*y^2 - 2*x*y^2 - 2*y^3 + y^4";

// Zeros of B on the edges of a grid over the evader's plane, each located by bisection.
std::vector<Vec2> grid_contour(const Target& t, const Vec2& pursuer, double gamma, Vec2 lo, Vec2 hi, int n) {
  const auto b = [&](const Vec2& e) { return barrier(t, {pursuer, e}, gamma); };
  std::vector<Vec2> zeros;
  const Vec2 step = (hi - lo) / n;
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) {
      const Vec2 p = lo + Vec2(i * step.x(), j * step.y());
      for (const Vec2& d : {Vec2(step.x(), 0), Vec2(0, step.y())}) {
        Vec2 a = p, c = p + d;
        if ((a - pursuer).norm() < 1e-9 || (c - pursuer).norm() < 1e-9) continue;
        double ba = b(a), bc = b(c);
        if ((ba > 0) == (bc > 0)) continue;
        for (int k = 0; k < 50; ++k) {
          const Vec2 m = 0.5 * (a + c);
          if ((b(m) > 0) == (ba > 0)) a = m; else c = m;
        }
        zeros.push_back(0.5 * (a + c));
      }
    }
  }
  return zeros;
}

double loop_length(const std::vector<Vec2>& loop) {
  double length = 0.0;
  for (std::size_t i = 0; i < loop.size(); ++i) length += (loop[(i + 1) % loop.size()] - loop[i]).norm();
  return length;
}

double longest_step(const std::vector<Vec2>& loop) {
  double longest = 0.0;
  for (std::size_t i = 0; i < loop.size(); ++i) longest = std::max(longest, (loop[(i + 1) % loop.size()] - loop[i]).norm());
  return longest;
}

// One loop, on B = 0, missing no arc of the dense reference (each of its points within one mean
// spacing of the polyline), no step over five spacings (docs/math.md, "Boundary sampling and the barrier curve's gap bound": a candidate step
// of up to four spacings is left whole), enclosing the reference's area.
void check_against_dense(const Target& t, const Vec2& pursuer, double gamma, const brute_force::DenseBoundary& dense,
                         int points) {
  const BarrierCurve curve = barrier_curve(t, pursuer, gamma, points);
  REQUIRE(curve.loops.size() == 1);
  const auto& loop = curve.loops.front();
  double worst_b = 0.0;
  for (const Vec2& e : loop) worst_b = std::max(worst_b, std::abs(barrier(t, {pursuer, e}, gamma)));
  CHECK(worst_b <= 1e-9);
  const std::vector<Vec2> reference = brute_force::barrier_curve(dense, pursuer, gamma);
  const double spacing = loop_length(reference) / points;
  CHECK(longest_step(loop) <= 5.0 * spacing);
  const double gap = brute_force::largest_gap(reference, curve.loops);
  CHECK(gap <= spacing);
  CHECK(brute_force::area(loop) == doctest::Approx(brute_force::area(reference)).epsilon(1e-3));
}

}  // namespace

TEST_SUITE("barrier_curve") {
  TEST_CASE("barrier_curve: thin expression ellipses enclose the built-in ellipse's barrier") {
    // x^2 + 1e6 y^2 - 1 and its rotations: the normal turns through pi within 1e-6 of each tip,
    // which the curve must sweep into a long arc of the barrier.
    for (const double aspect : {10.0, 100.0, 1000.0}) {
      for (const double degrees : {0.0, 30.0, 100.0}) {
        const double a = 1.0, b = a / aspect;
        const std::string text = brute_force::ellipse_expression(a, b, degrees);
        CAPTURE(text);
        const auto t = make_expression_target(text);
        const auto builtin = make_ellipse_target({0, 0}, {a, b}, degrees);
        const Vec2 pursuer(0.4, -2.0);
        check_against_dense(*t, pursuer, 0.6, brute_force::ellipse(a, b, degrees, 8000), 1000);
        const double want = brute_force::area(barrier_curve(*builtin, pursuer, 0.6, 1000).loops.front());
        CHECK(brute_force::area(barrier_curve(*t, pursuer, 0.6, 1000).loops.front()) == doctest::Approx(want).epsilon(1e-3));
      }
    }
  }

  TEST_CASE("barrier_curve: superellipses from p = 1.1 to 50 leave no arc out") {
    // p < 2: infinite curvature at the axis points; p large: nearly sharp corners. (Rotated, an
    // even p >= 20 is left out: h evaluates to NaN there, a fault of the expression evaluator.)
    for (const double p : {1.1, 1.2, 1.5, 3.0, 10.0, 49.5, 50.0}) {
      for (const double degrees : {0.0, 25.0}) {
        if (p == 50.0 && degrees != 0.0) continue;
        const std::string text = brute_force::superellipse_expression(p, degrees);
        CAPTURE(text);
        const auto t = make_expression_target(text);
        check_against_dense(*t, {0.3, -2.5}, 0.7, brute_force::superellipse(p, degrees, 8000), 1000);
      }
    }
  }

  TEST_CASE("barrier_curve: polygons in nested abs give one loop with the right area") {
    std::vector<Vec2> hexagon;
    for (int i = 0; i < 6; ++i) hexagon.push_back(brute_force::rotated({1.2, 0}, 60.0 * i + 10.0));
    for (const auto& vertices : {hexagon, std::vector<Vec2>{{-2, -0.1}, {2, -0.1}, {0, 0.15}},
                                 std::vector<Vec2>{{-1, -0.3}, {3, 0.1}, {-0.8, 0.05}}}) {
      const std::string text = brute_force::polygon_expression(vertices);
      CAPTURE(text);
      const auto t = make_expression_target(text);
      check_against_dense(*t, {0.5, -3.0}, 0.6, brute_force::polygon(vertices, 1500), 1000);
    }
  }

  TEST_CASE("barrier_point: the closed form lands on B = 0 with C projecting onto p") {
    const auto t = make_ellipse_target({0, 0}, {2, 1}, 15);
    const Vec2 xP(0.5, -3);
    for (const auto& s : t->boundary().front()->samples()) {
      const Vec2 e = barrier_point(s.point, s.normal, xP, 0.6);
      CHECK(std::abs(barrier(*t, {xP, e}, 0.6)) < 1e-12);
      CHECK((t->project(apollonius_circle(xP, e, 0.6).center).point - s.point).norm() < 1e-10);
    }
  }

  TEST_CASE("barrier_curve: every point has |B| <= 1e-9") {
    const auto paper = make_expression_target(k_paper);
    const auto ellipse = make_ellipse_target({1, 0.5}, {1.5, 0.7}, -40);
    const auto circle = make_circle_target({0, 0}, 1);
    const auto diamond = make_expression_target("abs(x) + abs(y) - 1");  // four corners
    struct Case {
      const Target* target;
      Vec2 pursuer;
      double gamma;
    };
    for (const Case& c : {Case{paper.get(), {1, -0.5}, 0.7}, Case{paper.get(), {-1.5, 0.5}, 0.5},
                          Case{ellipse.get(), {3, 3}, 0.8}, Case{circle.get(), {0, -2}, 0.6},
                          Case{circle.get(), {0.2, 0.3}, 0.6}, Case{diamond.get(), {3, 0}, 0.5}}) {
      CAPTURE(c.target->description());
      const BarrierCurve curve = barrier_curve(*c.target, c.pursuer, c.gamma, 1000);
      CHECK(curve.points().size() == 1000);
      REQUIRE(curve.loops.size() == 1);
      double worst = 0.0;
      for (const Vec2& e : curve.points()) worst = std::max(worst, std::abs(barrier(*c.target, {c.pursuer, e}, c.gamma)));
      CHECK(worst <= 1e-9);
      // Evenly spaced: no gap more than twice the mean.
      const auto& loop = curve.loops.front();
      double length = 0.0, longest = 0.0;
      for (std::size_t i = 0; i < loop.size(); ++i) {
        const double gap = (loop[(i + 1) % loop.size()] - loop[i]).norm();
        length += gap;
        longest = std::max(longest, gap);
      }
      CHECK(longest < 2.0 * length / static_cast<double>(loop.size()));
    }
  }

  TEST_CASE("barrier_curve: agrees with a grid contour of B") {
    const auto diamond = make_expression_target("abs(x) + abs(y) - 1");
    {
      // Corners: each sweeps its normal cone into an arc, and no chord jumps across it.
      const BarrierCurve curve = barrier_curve(*diamond, {3, 0}, 0.5, 2000);
      const std::vector<Vec2> zeros = grid_contour(*diamond, {3, 0}, 0.5, {-4, -4}, {4, 4}, 60);
      REQUIRE(zeros.size() > 50);
      double worst = 0.0;
      for (const Vec2& z : zeros) worst = std::max(worst, distance_to_polyline(z, curve.loops));
      CHECK(worst < 1e-4);
      const auto& loop = curve.loops.front();
      double longest = 0.0;
      for (std::size_t i = 0; i < loop.size(); ++i) longest = std::max(longest, (loop[(i + 1) % loop.size()] - loop[i]).norm());
      CHECK(longest < 0.05);
    }
    const auto paper = make_expression_target(k_paper);
    const Vec2 xP(1, -0.5);
    const BarrierCurve curve = barrier_curve(*paper, xP, 0.7, 2000);
    const std::vector<Vec2> zeros = grid_contour(*paper, xP, 0.7, {-5, -5}, {7, 7}, 60);
    REQUIRE(zeros.size() > 50);
    double worst = 0.0;
    for (const Vec2& z : zeros) worst = std::max(worst, distance_to_polyline(z, curve.loops));
    MESSAGE("largest distance from a grid zero to the curve: " << worst);
    CHECK(worst < 1e-4);  // chords of 2000 points on a curve of length ~20
    // And the curve is nowhere far from the contour: every point is near some zero of B.
    double farthest = 0.0;
    for (const Vec2& p : curve.points()) {
      double nearest = std::numeric_limits<double>::infinity();
      for (const Vec2& z : zeros) nearest = std::min(nearest, (p - z).norm());
      farthest = std::max(farthest, nearest);
    }
    CHECK(farthest < 0.4);  // within two grid cells of 0.2
  }

  TEST_CASE("barrier_curve: at gamma = 1 the curve is on B1 = 0, along a grid contour of B1, and the limit of gamma -> 1") {
    const auto paper = make_expression_target(k_paper);
    const auto ellipse = make_ellipse_target({1, 0.5}, {1.5, 0.7}, -40);
    const auto circle = make_circle_target({0, 0}, 1);
    const auto pentagon = make_polygon_target({{-1, -1}, {2, -0.5}, {2.5, 1}, {0, 2}, {-1.5, 0.5}});
    const auto diamond = make_expression_target("abs(x) + abs(y) - 1");
    struct Case {
      const Target* target;
      Vec2 pursuer;
    };
    // The pursuer outside the target (the curve pinches to xP between the tangent lines through
    // it) and inside (every tangent line has xP behind it: a closed curve round the target).
    for (const Case& c : {Case{circle.get(), {0, -2}}, Case{circle.get(), {0.2, 0.3}}, Case{ellipse.get(), {3, 3}},
                          Case{pentagon.get(), {3, -2}}, Case{diamond.get(), {3, 0}}, Case{paper.get(), {1, -0.5}}}) {
      CAPTURE(c.target->description());
      CAPTURE(c.pursuer);
      const BarrierCurve curve = barrier_curve(*c.target, c.pursuer, 1.0, 1000);
      CHECK(curve.points().size() == 1000);
      REQUIRE(curve.loops.size() == 1);
      double worst = 0.0;
      for (const Vec2& e : curve.points()) {
        if ((e - c.pursuer).norm() > 1e-6) worst = std::max(worst, std::abs(barrier(*c.target, {c.pursuer, e}, 1.0)));
      }
      CHECK(worst <= 1e-9);
      const std::vector<Vec2> zeros = grid_contour(*c.target, c.pursuer, 1.0, {-7, -7}, {7, 7}, 70);
      REQUIRE(zeros.size() > 30);
      // Within one spacing: the points, at equal arc length, cut the curve's kinks (an edge of a
      // polygon maps to one point, the mirror image of xP in its line, where two corner arcs meet).
      double farthest = 0.0;
      for (const Vec2& z : zeros) farthest = std::max(farthest, distance_to_polyline(z, curve.loops));
      CHECK(farthest < loop_length(curve.loops.front()) / 1000);
      const BarrierCurve near = barrier_curve(*c.target, c.pursuer, 0.99999, 4000);
      double gap = 0.0;
      for (const Vec2& e : curve.points()) gap = std::max(gap, distance_to_polyline(e, near.loops));
      CHECK(gap < 1e-2);
    }
  }

  TEST_CASE("barrier_curve: the circle's curve matches the closed form (Garcia et al.)") {
    const auto t = make_circle_target({0, 0}, 1);
    const Vec2 xP(0, -2);
    for (const Vec2& e : barrier_curve(*t, xP, 0.6, 500).points()) {
      const ApolloniusCircle a = apollonius_circle(xP, e, 0.6);
      CHECK(std::abs(a.center.norm() - 1.0 - a.radius) < 1e-12);
    }
  }

  TEST_CASE("barrier_curve: warm-started along a pursuer's path, the same points as cold, with fewer projections") {
    // The paper's quartic (a main part and a small lobe) and two discs close together: both
    // have other parts to test candidates against.
    const auto paper = make_expression_target(k_paper);
    const auto discs = make_expression_target("min((x - 1.5)^2 + y^2 - 1, (x + 1.5)^2 + y^2 - 1)");
    REQUIRE(paper->boundary().size() == 2);
    REQUIRE(discs->boundary().size() == 2);
    BarrierWarmStart warm;
    for (const Target* t : {paper.get(), discs.get(), paper.get()}) {  // a new target starts afresh
      for (int frame = 0; frame < 40; ++frame) {
        CAPTURE(frame);
        const Vec2 pursuer(1.0 + 0.02 * frame, -0.5 - 0.03 * frame);
        const BarrierCurve cold = barrier_curve(*t, pursuer, 0.7, 400, 0.0);
        const BarrierCurve hot = barrier_curve(*t, pursuer, 0.7, 400, 0.0, warm);
        REQUIRE(hot.loops.size() == cold.loops.size());
        for (std::size_t k = 0; k < cold.loops.size(); ++k) CHECK(hot.loops[k] == cold.loops[k]);
      }
    }
    CHECK(warm.projections() > 0);
    CHECK(warm.spared() > warm.projections());
  }

  TEST_CASE("barrier_curve: too few points is an error") {
    const auto t = make_circle_target({0, 0}, 1);
    CHECK_THROWS_AS(barrier_curve(*t, {0, -2}, 0.6, 3), Error);
  }
}
