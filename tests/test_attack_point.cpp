#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "brute_force.hpp"
#include "test_support.hpp"
#include "tptdg/attack_point.hpp"
#include "tptdg/game.hpp"

using namespace tptdg;

namespace {

// Where the test's rays start inside one part of a target, and their march step (below the
// part's thinnest width; for a convex part, past its far side: one bisection from the origin).
struct Part {
  Vec2 origin;
  double step;
};

// A target given twice: as the solver's expression and as the test's own C++ function, with
// its parts (the main part first).
struct Shape {
  std::string expression;
  brute::Shape h;
  std::vector<Part> parts;
  bool smooth;  // C^2 boundary (finite curvature everywhere)
};

double sq(double v) { return v * v; }

Shape circle() { return {"x^2 + y^2 - 1", [](const Vec2& z) { return z.squaredNorm() - 1.0; }, {{{0, 0}, 2.5}}, true}; }
// A 10:3 ellipse rotated by atan(3/4).
Shape ellipse() {
  return {"((0.8*x + 0.6*y)/2)^2 + ((-0.6*x + 0.8*y)/0.6)^2 - 1",
          [](const Vec2& z) { return sq((0.8 * z.x() + 0.6 * z.y()) / 2) + sq((-0.6 * z.x() + 0.8 * z.y()) / 0.6) - 1; },
          {{{0, 0}, 2.5}}, true};
}
// The paper's quartic: a main part and a small second one below it, touching at the origin (a
// singular point, where neither is convex; the states below stay away from it).
Shape quartic() {
  return {"x^4 + x^2*y^2 - 2*x*y^2 - 2*y^3 + y^4",
          [](const Vec2& z) {
            const double x = z.x(), y = z.y();
            return x * x * x * x + x * x * y * y - 2 * x * y * y - 2 * y * y * y + y * y * y * y;
          },
          {{{0.5, 1.0}, 0.05}, {{0.11, -0.06}, 5e-3}}, true};
}
// |x|^p + |y|^p <= 1: infinite curvature at the axis points for p < 2, nearly a square for p = 50.
Shape superellipse(double p) {
  return {"abs(x)^" + std::to_string(p) + " + abs(y)^" + std::to_string(p) + " - 1",
          [p](const Vec2& z) { return std::pow(std::abs(z.x()), p) + std::pow(std::abs(z.y()), p) - 1; }, {{{0, 0}, 2.5}},
          p >= 2.0};
}
// A hexagon (a zonotope): |x| + |y| + |x - y| <= 2.
Shape hexagon() {
  return {"abs(x) + abs(y) + abs(x - y) - 2",
          [](const Vec2& z) { return std::abs(z.x()) + std::abs(z.y()) + std::abs(z.x() - z.y()) - 2; }, {{{0, 0}, 2.5}},
          false};
}

std::vector<brute::RadialShape> parts(const Shape& s) {
  std::vector<brute::RadialShape> out;
  for (const Part& p : s.parts) out.push_back({s.h, p.origin, p.step});
  return out;
}

// The evader on the ray from the main part's origin at angle theta, at the distance d from the
// boundary where the barrier equals b (bisected), and the pursuer 2.5 away from the boundary
// point, turned by phi from the ray. Nothing if B never reaches b along the ray.
std::optional<GameState> state_with_barrier(const Target& t, const Shape& shape, double theta, double phi,
                                            double gamma, double b) {
  const Vec2 u(std::cos(theta), std::sin(theta)), q = parts(shape).front().at(theta);
  const Vec2 pursuer = q + 2.5 * Vec2(std::cos(theta + phi), std::sin(theta + phi));
  const auto B = [&](double d) { return barrier(t, {pursuer, q + d * u}, gamma); };
  double lo = 0.0, hi = 1e-3;
  while (B(hi) <= b) {
    lo = hi;
    hi *= 2.0;
    if (hi > 1e4) return std::nullopt;
  }
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    (B(mid) <= b ? lo : hi) = mid;
  }
  return GameState{pursuer, q + lo * u};
}

// One solve checked against the brute force: no worse than the best boundary point, on the
// boundary, and at the brute force's point.
void check_against_brute_force(const Target& t, const Shape& shape, const GameState& s, double gamma,
                               const AttackPoint& a) {
  const brute::CurveMinimum brute = brute::brute_force_attack_point(parts(shape), s.pursuer, s.evader, gamma);
  CAPTURE(shape.expression);
  CAPTURE(s.pursuer);
  CAPTURE(s.evader);
  CAPTURE(gamma);
  CAPTURE(a.status);
  CAPTURE(a.point);
  CAPTURE(brute.point);
  REQUIRE(brute.value <= 0.0);  // B <= 0: the attack set
  CHECK(a.status.find("not in the attack set") == std::string::npos);
  CAPTURE(a.objective - brute.value);
  // No worse than the brute force, and not far better (which only an infeasible point could be;
  // a little better is the brute force missing a feature narrower than its finest spacing).
  CHECK(a.objective <= brute.value + 1e-12);
  CHECK(a.objective >= brute.value - 1e-11);
  CHECK(std::abs(a.objective - brute::Objective{s.pursuer, s.evader, gamma}(a.point)) <= 1e-15);
  CHECK(std::abs(t.h(a.point)) <= 1e-12);
  CHECK((a.point - brute.point).norm() <= 1e-6);
}

struct Rate {
  int converged = 0, total = 0;
  double percent() const { return 100.0 * converged / total; }
};

}  // namespace

TEST_SUITE("attack_point") {
  TEST_CASE("solve_attack_point: the issue's state just inside the barrier (B = -3e-9) is an attack") {
    const auto t = make_expression_target("x^2+y^2-1");
    const GameState s{{3.1721749930240883, -0.8254252631087928}, {1.7111929599766116, 2.9085924564548593}};
    const GameSolution g = solve_game(*t, s, {1.0, 0.7});
    REQUIRE(g.barrier <= 0.0);
    CHECK(g.barrier > -1e-8);
    CHECK(g.game == GameKind::attack);
    CHECK(g.attack.converged);
    CHECK(g.value == doctest::Approx(3.2e-9).epsilon(0.05));
    CHECK((g.point - Vec2(0.0472832, 0.9988815)).norm() < 1e-6);
    // The projection of C onto the target is in the Apollonius disk (f <= 0), and the attack
    // point is no worse than it.
    const double at_projection = brute::Objective{s.pursuer, s.evader, 0.7}(t->project(g.apollonius.center).point);
    CHECK(at_projection <= 0.0);
    CHECK(g.attack.objective <= at_projection + 1e-15);
  }

  TEST_CASE("solve_attack_point: states at B = -1e-9, -1e-7, -1e-5 on five shapes equal the brute force") {
    const double gamma = 0.7;
    for (const Shape& shape : {circle(), ellipse(), quartic(), superellipse(4), hexagon()}) {
      const auto t = make_expression_target(shape.expression);
      int states = 0, sample = 0;
      for (const double b : {-1e-9, -1e-7, -1e-5}) {
        for (const double theta : {0.3, 1.4, 2.6, 5.5}) {
          for (const double phi : {0.8, -2.4}) {
            if (sample++ % k_sweep_stride != 0) continue;
            const auto s = state_with_barrier(*t, shape, theta, phi, gamma, b);
            if (!s) continue;
            CAPTURE(b);
            REQUIRE(barrier(*t, *s, gamma) <= 0.0);
            CHECK(barrier(*t, *s, gamma) == doctest::Approx(b).epsilon(1e-3));
            ++states;
            for (const AttackSolver solver : {AttackSolver::newton, AttackSolver::ipopt}) {
              const AttackPoint a = solve_attack_point(*t, s->pursuer, s->evader, gamma, solver);
              check_against_brute_force(*t, shape, *s, gamma, a);
              CAPTURE(shape.expression);
              CAPTURE(a.status);
              if (solver == AttackSolver::newton) CHECK(a.converged);
            }
          }
        }
      }
      CAPTURE(shape.expression);
      CHECK(states >= 20 / k_sweep_stride);
    }
  }

  TEST_CASE("solve_attack_point: superellipses with p from 1.1 to 50 equal the brute force") {
    // For p < 2 the curvature is infinite at the axis points: with the evader above (0, 1) the
    // attack point lies just beside it, where Newton's method used to stop and call it optimal.
    const double gamma = 0.7;
    for (const double p : {1.1, 1.2, 1.5, 2.0, 3.0, 4.0, 10.0, 50.0}) {
      const Shape shape = superellipse(p);
      const auto t = make_expression_target(shape.expression);
      int states = 0;
      for (const double theta : {0.3, std::numbers::pi / 2, 2.6, std::numbers::pi, 5.5}) {
        for (const double phi : {0.8, -2.4, 1.9}) {
          for (const double b : {-1e-7, -0.05}) {
            const auto s = state_with_barrier(*t, shape, theta, phi, gamma, b);
            if (!s) continue;
            ++states;
            const AttackPoint a = solve_attack_point(*t, s->pursuer, s->evader, gamma, AttackSolver::newton);
            check_against_brute_force(*t, shape, *s, gamma, a);
            CHECK(a.converged);
          }
        }
      }
      CAPTURE(p);
      CHECK(states >= 25);
    }
  }

  TEST_CASE("solve_attack_point: the issue's superellipse p = 1.2 state is not stopped at (0, 1)") {
    const Shape shape = superellipse(1.2);
    const auto t = make_expression_target("abs(x)^1.2+abs(y)^1.2-1");
    for (const AttackSolver solver : {AttackSolver::newton, AttackSolver::ipopt}) {
      for (const double phi : {0.8, -2.4}) {
        const auto s = state_with_barrier(*t, shape, std::numbers::pi / 2, phi, 0.7, -0.05);
        REQUIRE(s);
        const AttackPoint a = solve_attack_point(*t, s->pursuer, s->evader, 0.7, solver);
        CHECK(std::abs(a.point.x()) > 1e-6);
        check_against_brute_force(*t, shape, *s, 0.7, a);
      }
    }
  }

  TEST_CASE("solve_attack_point: Ipopt converges on >= 99% of smooth-target states, gamma 0.01 to 0.95") {
    // The rate is Ipopt's own: a solve it did not finish is returned from the scan and Newton
    // with converged false. BENCHMARKS.md quotes the rates printed here.
    Rate smooth, rough;
    int sample = 0;
    std::vector<Shape> shapes = {circle(), ellipse(), quartic(), superellipse(2.5), superellipse(4),
                                 superellipse(10), superellipse(1.5), hexagon()};
    for (const Shape& shape : shapes) {
      const auto t = make_expression_target(shape.expression);
      for (const double gamma : {0.01, 0.1, 0.5, 0.7, 0.95}) {
        for (const double theta : {0.3, 1.4, 2.6, 5.5}) {
          for (const double phi : {0.8, -2.4}) {
            for (const double b : {-1e-9, -1e-5, -1e-2}) {
              if (sample++ % k_sweep_stride != 0) continue;
              const auto s = state_with_barrier(*t, shape, theta, phi, gamma, b);
              if (!s) continue;
              const AttackPoint a = solve_attack_point(*t, s->pursuer, s->evader, gamma, AttackSolver::ipopt);
              check_against_brute_force(*t, shape, *s, gamma, a);
              Rate& r = shape.smooth ? smooth : rough;
              ++r.total;
              r.converged += a.converged;
              if (!a.converged) {
                CHECK(a.status.find("the best point of the boundary scan") != std::string::npos);
                if (shape.smooth) MESSAGE(shape.expression << " gamma " << gamma << ": " << a.status);
              }
            }
          }
        }
      }
    }
    MESSAGE("Ipopt converged on " << smooth.converged << " of " << smooth.total << " smooth-target states ("
                                  << smooth.percent() << "%) and " << rough.converged << " of " << rough.total
                                  << " non-smooth ones (" << rough.percent() << "%)");
    CHECK(smooth.total >= 400 / k_sweep_stride);
    CHECK(smooth.percent() >= 99.0);
  }
}
