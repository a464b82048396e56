#include <doctest/doctest.h>

#include <cmath>
#include <limits>

#include "tptdg/barrier_curve.hpp"
#include "tptdg/error.hpp"
#include "tptdg/game.hpp"

using namespace tptdg;

namespace {

constexpr const char* k_paper = "x^4 + x^2*y^2 - 2*x*y^2 - 2*y^3 + y^4";

double distance_to_polyline(const Vec2& p, const std::vector<std::vector<Vec2>>& loops) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& loop : loops) {
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const Vec2 a = loop[i], b = loop[(i + 1) % loop.size()];
      const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
      best = std::min(best, (a + t * (b - a) - p).norm());
    }
  }
  return best;
}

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

}  // namespace

TEST_SUITE("barrier_curve") {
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

  TEST_CASE("barrier_curve: the circle's curve matches the closed form (Garcia et al.)") {
    const auto t = make_circle_target({0, 0}, 1);
    const Vec2 xP(0, -2);
    for (const Vec2& e : barrier_curve(*t, xP, 0.6, 500).points()) {
      const ApolloniusCircle a = apollonius_circle(xP, e, 0.6);
      CHECK(std::abs(a.center.norm() - 1.0 - a.radius) < 1e-12);
    }
  }

  TEST_CASE("barrier_curve: too few points is an error") {
    const auto t = make_circle_target({0, 0}, 1);
    CHECK_THROWS_AS(barrier_curve(*t, {0, -2}, 0.6, 3), Error);
  }
}
