// The game in 3-D, solved by the same code as in the plane: the sphere's closed form, the plane
// z = 0 against the 2-D game, the attack point against brute force of the surface, the HJI
// equation and the saddle point by simulated deviations.

#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "test_support.hpp"
#include "tptdg/error.hpp"
#include "tptdg/game.hpp"
#include "tptdg/target3.hpp"

using namespace tptdg;

namespace {

Vec3 lift(const Vec2& p) { return {p.x(), p.y(), 0.0}; }

// A unit vector uniformly on the sphere.
Vec3 random_direction(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Vec3(n(rng), n(rng), n(rng)).normalized();
}

// Both players move with the headings the callbacks give, Euler steps of dt for `steps` steps;
// the final state.
template <class Pursuer, class Evader>
GameState3 play(GameState3 x, const Speeds& v, double dt, int steps, Pursuer up, Evader ue) {
  for (int k = 0; k < steps; ++k) {
    const Vec3 a = up(x), b = ue(x);
    x.pursuer += dt * v.pursuer * a;
    x.evader += dt * v.evader * b;
  }
  return x;
}

}  // namespace

TEST_SUITE("game3") {
  TEST_CASE("barrier: the sphere's closed form B = |C - c| - rho - R") {
    const Vec3 c(0.5, -1, 2);
    const double rho = 1.3;
    const auto t = make_sphere_target(c, rho);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-6.0, 6.0), g(0.1, 0.95);
    int outside = 0;
    for (int k = 0; k < 200; ++k) {
      const GameState3 s{c + Vec3(u(rng), u(rng), u(rng)), c + Vec3(u(rng), u(rng), u(rng))};
      const double gamma = g(rng);
      const ApolloniusSphere<3> a = apollonius_sphere<3>(s.pursuer, s.evader, gamma);
      if ((a.center - c).norm() <= rho) continue;
      ++outside;
      CHECK(std::abs(barrier(*t, s, gamma) - ((a.center - c).norm() - rho - a.radius)) <=
            1e-12 * (1.0 + a.radius));
    }
    CHECK(outside > 100);
  }

  TEST_CASE("solve_game: in the plane z = 0 a sphere's game is the circle's game") {
    const auto sphere = make_sphere_target({0.5, 0.25, 0}, 1.0);
    const auto circle = make_circle_target({0.5, 0.25}, 1.0);
    const Speeds v{1.0, 0.6};
    int captures = 0, attacks = 0;
    for (const auto& state : {std::pair{Vec2(0, -2), Vec2(3, 2)}, {Vec2(1, -0.5), Vec2(2.5, 1)},
                              {Vec2(-3, 0), Vec2(2, 0.5)}, {Vec2(4, 4), Vec2(1.5, -1)}, {Vec2(0, 3), Vec2(0.2, -2.5)}}) {
      const Vec2 p = state.first, e = state.second;  // not a structured binding: CAPTURE takes it by reference
      const GameSolution s2 = solve_game(*circle, {p, e}, v);
      const GameSolution3 s3 = solve_game(*sphere, {lift(p), lift(e)}, v);
      CAPTURE(p);
      CAPTURE(e);
      CHECK(s3.winner == s2.winner);
      CHECK(s3.game == s2.game);
      CHECK(std::abs(s3.barrier - s2.barrier) <= 1e-9);
      CHECK(std::abs(s3.value - s2.value) <= 1e-9);
      CHECK((s3.point - lift(s2.point)).norm() <= 1e-9);
      CHECK((s3.u_pursuer - lift(s2.u_pursuer)).norm() <= 1e-9);
      CHECK((s3.u_evader - lift(s2.u_evader)).norm() <= 1e-9);
      CHECK(std::abs(s3.terminal_time - s2.terminal_time) <= 1e-9);
      (s2.game == GameKind::capture ? captures : attacks) += 1;
      if (s3.game == GameKind::attack) CHECK(s3.attack.converged);
    }
    CHECK(captures >= 2);
    CHECK(attacks >= 2);
  }

  TEST_CASE("solve_attack_point: an ellipsoid's attack point is the minimum of a dense brute force of the surface") {
    const Vec3 c(0, 0, 0), a(2, 1, 0.7), angles(30, 20, 10);
    const Mat3 r = rotation_from_euler_zyx_deg(angles);
    const auto t = make_ellipsoid_target(c, a, angles);
    std::mt19937 rng(11);
    int solved = 0;
    for (int k = 0; k < 40 && solved < 6; ++k) {
      const Vec3 xp = 4.0 * random_direction(rng), xe = 2.6 * random_direction(rng);
      const double gamma = 0.7;
      if (t->h(xe) <= 0.0 || barrier(*t, {xp, xe}, gamma) > 0.0) continue;
      ++solved;
      const AttackPointOf<3> ap = solve_attack_point(*t, xp, xe, gamma, AttackSolver::ipopt);
      const auto f = [&](const Vec3& z) { return -(z - xp).norm() + (z - xe).norm() / gamma; };
      double brute = std::numeric_limits<double>::infinity();
      const int nu = 600, nv = 300;
      for (int i = 0; i < nu; ++i) {
        for (int j = 0; j <= nv; ++j) {
          const double u = 2 * std::numbers::pi * i / nu, w = std::numbers::pi * j / nv;
          const Vec3 z = c + r * a.cwiseProduct(Vec3(std::sin(w) * std::cos(u), std::sin(w) * std::sin(u), std::cos(w)));
          if ((z - xe).norm() <= gamma * (z - xp).norm()) brute = std::min(brute, f(z));
        }
      }
      CAPTURE(k);
      CHECK(ap.converged);
      CHECK(std::abs(t->h(ap.point)) <= 1e-9);
      CHECK(ap.objective == doctest::Approx(f(ap.point)).epsilon(1e-14));
      CHECK(ap.objective <= brute + 1e-12);
      CHECK(brute - ap.objective <= 2e-3);
      // The Newton path (the simulation's per-step solve) certifies the same point.
      const AttackPointOf<3> newton = solve_attack_point(*t, xp, xe, gamma, AttackSolver::newton);
      CHECK(newton.converged);
      CHECK(newton.solver == AttackSolver::newton);
      CHECK(std::abs(t->h(newton.point)) <= 1e-9);
      CHECK((newton.point - ap.point).norm() <= 1e-7);
      CHECK(newton.objective <= ap.objective + 1e-10);
    }
    CHECK(solved >= 4);
  }

  TEST_CASE("hji_check: vP |grad_P V| = vE |grad_E V| in 3-D, capture and attack set") {
    const auto t = make_ellipsoid_target({0, 0, 0}, {2, 1, 0.7}, {30, 20, 10});
    const Speeds v{1.0, 0.7};
    const GameState3 capture{{0.5, -2.5, 1}, {3.5, 2, 1.5}};
    const GameState3 attack{{-4, -3, 2}, {2.2, 1, 0.4}};
    REQUIRE(solve_game(*t, capture, v).game == GameKind::capture);
    REQUIRE(solve_game(*t, attack, v).game == GameKind::attack);
    for (const GameState3& s : {capture, attack}) {
      const HjiCheckOf<3> h = hji_check(*t, s, v, 1e-5);
      CHECK(h.gradient_pursuer.norm() > 0.1);
      CHECK(std::abs(h.residual) <= 1e-6);
      // The optimal headings are the gradients' directions (signs as docs/math.md says).
      const GameSolution3 sol = solve_game(*t, s, v);
      const double sign = sol.game == GameKind::capture ? 1.0 : -1.0;
      CHECK((sign * h.gradient_pursuer.normalized() - sol.u_pursuer).norm() <= 1e-5);
      CHECK((-sign * h.gradient_evader.normalized() - sol.u_evader).norm() <= 1e-5);
    }
  }

  TEST_CASE("saddle point: with the pursuer optimal no evader heading lowers Vc, and the reverse (simulated)") {
    const auto t = make_ellipsoid_target({0, 0, 0}, {2, 1, 0.7}, {30, 20, 10});
    const Speeds v{1.0, 0.6};
    const GameState3 x0{{0.5, -2.5, 1}, {4, 2.5, 1.5}};
    const GameSolution3 s0 = solve_game(*t, x0, v);
    REQUIRE(s0.game == GameKind::capture);
    const double v0 = s0.value;
    const auto optimal_pursuer = [&](const GameState3& x) { return solve_game(*t, x, v).u_pursuer; };
    const auto optimal_evader = [&](const GameState3& x) { return solve_game(*t, x, v).u_evader; };
    const double dt = 2e-3, tolerance = 1e-4;
    const int steps = 250;
    std::mt19937 rng(5);
    double evader_gain = 0.0, pursuer_loss = 0.0;
    // Optimal against optimal keeps the value (straight lines to x*).
    const GameState3 both = play(x0, v, dt, steps, optimal_pursuer, optimal_evader);
    CHECK(std::abs(solve_game(*t, both, v).value - v0) <= tolerance);
    for (int k = 0; k < 12; ++k) {
      const Vec3 u = random_direction(rng);
      const GameState3 e = play(x0, v, dt, steps, optimal_pursuer, [&](const GameState3&) { return u; });
      const double ve = solve_game(*t, e, v).value;  // the evader wants it lower
      CHECK(ve >= v0 - tolerance);
      evader_gain = std::max(evader_gain, ve - v0);
      const GameState3 p = play(x0, v, dt, steps, [&](const GameState3&) { return u; }, optimal_evader);
      const GameSolution3 sp = solve_game(*t, p, v);
      const double vp = sp.game == GameKind::capture ? sp.value : -sp.value;  // the pursuer wants it higher
      CHECK(vp <= v0 + tolerance);
      pursuer_loss = std::max(pursuer_loss, v0 - vp);
    }
    // The deviations matter: some move the value by far more than the tolerance.
    CHECK(evader_gain > 100 * tolerance);
    CHECK(pursuer_loss > 100 * tolerance);
  }

  TEST_CASE("solve_game: 3-D bad states and options are errors") {
    const auto t = make_sphere_target({0, 0, 0}, 1.0);
    const Speeds v{1.0, 0.5};
    CHECK_THROWS_WITH_AS(static_cast<void>(solve_game(*t, {{1, 2, 3}, {1, 2, 3}}, v)), doctest::Contains("same point"), Error);
    CHECK_THROWS_WITH_AS(static_cast<void>(solve_game(*t, {{1, 2, std::nan("")}, {3, 2, 1}}, v)), doctest::Contains("must be finite"), Error);
    CHECK_THROWS_WITH_AS(static_cast<void>(solve_game(*t, {{0, -2, 0}, {3, 2, 0}}, v, {AttackSolver::ipopt, true, 0.1})), doctest::Contains("capture radius"), Error);
    const GameSolution3 in = solve_game(*t, {{0, -2, 0}, {0.1, 0.2, 0.3}}, v);
    CHECK(in.game == GameKind::attack);
    CHECK(in.terminal_time == 0.0);
  }
}
