#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <string>

#include "test_support.hpp"
#include "tptdg/barrier_curve.hpp"
#include "tptdg/capture_radius.hpp"
#include "tptdg/error.hpp"
#include "tptdg/game.hpp"
#include "tptdg/simulate.hpp"

using namespace tptdg;

namespace {

// The evader, running straight to z, gets there before the pursuer comes within l of it: the
// inequality of docs/math.md written out here, independently of the library's oval_margin.
bool reaches_first(const Vec2& z, const GameState& s, double gamma, double l) {
  return std::hypot(z.x() - s.evader.x(), z.y() - s.evader.y()) <=
         gamma * (std::hypot(z.x() - s.pursuer.x(), z.y() - s.pursuer.y()) - l);
}

// The oval's boundary point in direction u from the evader, by bisection on the inequality
// (not the closed-form root): the region is star-shaped about xE.
Vec2 oval_point_by_bisection(const GameState& s, double gamma, double l, const Vec2& u) {
  double lo = 0.0, hi = 1.0;
  while (reaches_first(s.evader + hi * u, s, gamma, l)) hi *= 2.0;
  for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
    const double m = 0.5 * (lo + hi);
    (reaches_first(s.evader + m * u, s, gamma, l) ? lo : hi) = m;
  }
  return s.evader + lo * u;
}

std::vector<Vec2> dense_boundary(const Target& t, int count) {
  std::vector<Vec2> out;
  for (const auto& curve : t.boundary()) {
    for (const auto& b : curve->sample(count)) out.push_back(b.point);
    for (const auto& c : curve->corners()) out.push_back(c.point);  // a polygon's vertices exactly
  }
  return out;
}

// Brute force of the game of kind with radius l: the oval sampled at `angles` directions, the
// target's boundary at `count` points. Attack iff some target point is reached first (a target
// inside the oval has its boundary inside too); otherwise the distance between the samplings.
struct OvalBruteForce {
  bool attack = false;
  double distance = 0.0;       // capture: min over the samples of |oval - target|
  double deepest_margin = 0.0;  // attack: the most negative |z - xE| - gamma (|z - xP| - l)
};

OvalBruteForce brute_force(const std::vector<Vec2>& target_points, const GameState& s, double gamma, double l,
                           int angles) {
  OvalBruteForce out;
  for (const Vec2& p : target_points) {
    const double m = (p - s.evader).norm() - gamma * ((p - s.pursuer).norm() - l);
    out.deepest_margin = std::min(out.deepest_margin, m);
    if (reaches_first(p, s, gamma, l)) out.attack = true;
  }
  if (out.attack) return out;
  out.distance = std::numeric_limits<double>::infinity();
  for (int i = 0; i < angles; ++i) {
    const double a = 2.0 * std::numbers::pi * i / angles;
    const Vec2 q = oval_point_by_bisection(s, gamma, l, {std::cos(a), std::sin(a)});
    for (const Vec2& p : target_points) out.distance = std::min(out.distance, (q - p).norm());
  }
  return out;
}

std::vector<std::pair<std::string, std::shared_ptr<const Target>>> convex_targets() {
  return {{"circle", make_circle_target({0.5, -0.2}, 1.0)},
          {"ellipse", make_ellipse_target({0.5, -1}, {3, 1}, 35)},
          {"hexagon", make_polygon_target({{1, 0}, {0.5, 0.9}, {-0.5, 0.9}, {-1, 0}, {-0.5, -0.9}, {0.5, -0.9}})}};
}

struct Sampled {
  GameState state;
  double gamma, l;
};

// States round the target with the players apart and the evader outside, l up to 0.9 |xE - xP|.
std::vector<Sampled> sample_states(const Target& t, int count, unsigned seed, double gamma_max = 0.95) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0), unit(0.0, 1.0);
  const double r = t.size();
  const Vec2 c = t.interior_point();
  std::vector<Sampled> out;
  while (static_cast<int>(out.size()) < count) {
    const GameState s{c + 2.0 * r * Vec2(u(rng), u(rng)), c + 2.0 * r * Vec2(u(rng), u(rng))};
    const double d = (s.evader - s.pursuer).norm();
    if (d < 0.2 * r || t.project(s.evader).distance < 0.05 * r) continue;
    out.push_back({s, 0.05 + (gamma_max - 0.05) * unit(rng), 0.9 * d * unit(rng)});
  }
  return out;
}

}  // namespace

TEST_SUITE("capture_radius") {
  TEST_CASE("oval_radius: the closed-form root is on the oval, the oval is convex, for gamma and l/d over their range") {
    const GameState s{{0.3, -1.0}, {2.0, 0.5}};
    const double d = (s.evader - s.pursuer).norm();
    for (const double gamma : {0.05, 0.3, 0.7, 0.95, 0.999}) {
      for (const double f : {0.0, 0.1, 0.5, 0.9, 0.999}) {
        CAPTURE(gamma);
        CAPTURE(f);
        const double l = f * d;
        const std::vector<Vec2> oval = dominance_oval(s.pursuer, s.evader, gamma, l, 720);
        double worst_margin = 0.0, smallest_turn = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < oval.size(); ++i) {
          const Vec2& a = oval[i];
          const Vec2& b = oval[(i + 1) % oval.size()];
          const Vec2& c = oval[(i + 2) % oval.size()];
          const double scale = (a - s.pursuer).norm();
          worst_margin = std::max(worst_margin, std::abs((a - s.evader).norm() - gamma * ((a - s.pursuer).norm() - l)) / scale);
          smallest_turn = std::min(smallest_turn, cross(b - a, c - b));
          // The bisection of the inequality finds the same boundary point.
          const Vec2 u = (a - s.evader).normalized();
          CHECK((oval_point_by_bisection(s, gamma, l, u) - a).norm() <= 1e-9 * scale);
        }
        CHECK(worst_margin <= 1e-12);
        CHECK(smallest_turn > 0.0);  // every turn counter-clockwise: convex (docs/math.md proves it)
      }
    }
  }

  TEST_CASE("capture_contact: B_l against brute force of the oval on a circle, an ellipse and a hexagon") {
    for (const auto& named : convex_targets()) {
      const auto& t = named.second;  // (clang 14 cannot CAPTURE a structured binding)
      CAPTURE(named.first);
      const std::vector<Vec2> points = dense_boundary(*t, 3000);
      const double size = t->size();
      int captures = 0, attacks = 0;
      for (const Sampled& x : sample_states(*t, 60, 7)) {
        CAPTURE(x.state.pursuer);
        CAPTURE(x.state.evader);
        CAPTURE(x.gamma);
        CAPTURE(x.l);
        const CaptureContact c = capture_contact(*t, x.state.pursuer, x.state.evader, x.gamma, x.l);
        CHECK(c.certified);
        const OvalBruteForce b = brute_force(points, x.state, x.gamma, x.l, 1500);
        // B_l is at least B at every sampled point of the capture circle (it is their maximum).
        double best_sampled = -std::numeric_limits<double>::infinity();
        for (int i = 0; i < 720; ++i) {
          const double a = 2.0 * std::numbers::pi * i / 720;
          const Vec2 k = x.state.pursuer + x.l * Vec2(std::cos(a), std::sin(a));
          best_sampled = std::max(best_sampled, barrier(*t, {k, x.state.evader}, x.gamma));
        }
        CHECK(c.barrier >= best_sampled - 1e-9 * size);
        if (b.attack) {
          if (b.deepest_margin < -1e-6 * size) {
            ++attacks;
            CHECK(c.barrier <= 0.0);
          }
        } else if (b.distance > 1e-3 * size) {
          ++captures;
          CHECK(c.barrier > 0.0);
          // Both samplings are within about spacing^2 curvature of their curves.
          CHECK(c.barrier == doctest::Approx(b.distance).epsilon(2e-4).scale(size));
          CHECK(c.barrier <= b.distance + 1e-9 * size);  // the samples lie on the curves
          // x*_l is on the oval and dist(x*_l, Omega) = B_l.
          CHECK(std::abs(oval_margin(c.capture_point, x.state.pursuer, x.state.evader, x.gamma, x.l)) <= 1e-9 * size);
          CHECK(t->project(c.capture_point).distance == doctest::Approx(c.barrier).epsilon(1e-9).scale(size));
        }
      }
      MESSAGE(named.first << ": " << captures << " capture-set and " << attacks << " attack-set states against brute force");
      CHECK(captures >= 10);
      CHECK(attacks >= 5);
    }
  }

  TEST_CASE("capture_contact: l = 0 is B exactly, B_l -> B linearly as l -> 0, and grows with l") {
    for (const auto& named : convex_targets()) {
      const auto& t = named.second;  // (clang 14 cannot CAPTURE a structured binding)
      CAPTURE(named.first);
      for (const Sampled& x : sample_states(*t, 20, 11)) {
        CAPTURE(x.state.pursuer);
        CAPTURE(x.state.evader);
        const double b = barrier(*t, x.state, x.gamma);
        CHECK(barrier(*t, x.state, x.gamma, 0.0) == b);
        CHECK(capture_contact(*t, x.state.pursuer, x.state.evader, x.gamma, 0.0).barrier == b);
        const double d = (x.state.evader - x.state.pursuer).norm();
        const double e2 = barrier(*t, x.state, x.gamma, 1e-2 * d) - b;
        const double e6 = barrier(*t, x.state, x.gamma, 1e-6 * d) - b;
        CHECK(e2 >= -1e-12 * t->size());
        CHECK(e6 >= -1e-12 * t->size());
        CHECK(std::abs(e6) <= 1e-3 * std::abs(e2) + 1e-11 * t->size());  // linear: a factor 1e-4 expected
        double previous = b;
        for (const double f : {0.1, 0.3, 0.5, 0.7, 0.9}) {
          const double bl = barrier(*t, x.state, x.gamma, f * d);
          CHECK(bl >= previous - 1e-12 * t->size());  // a larger radius only helps the pursuer
          previous = bl;
        }
      }
    }
  }

  TEST_CASE("capture_barrier_point: the oval of each curve point touches the target, and l = 0 is barrier_point") {
    for (const auto& named : convex_targets()) {
      const auto& t = named.second;  // (clang 14 cannot CAPTURE a structured binding)
      CAPTURE(named.first);
      const Vec2 pursuer{2.5, -2.0};
      for (const double gamma : {0.3, 0.7, 0.95}) {
        for (const double l : {0.05, 0.4, 1.0}) {
          const BarrierCurve curve = barrier_curve(*t, pursuer, gamma, 200, l);
          REQUIRE(!curve.points().empty());
          double worst = 0.0;
          for (const Vec2& e : curve.points()) worst = std::max(worst, std::abs(barrier(*t, {pursuer, e}, gamma, l)));
          CAPTURE(gamma);
          CAPTURE(l);
          CHECK(worst <= 1e-8 * t->size());
        }
        for (const auto& b : t->boundary().front()->sample(50)) {
          const auto at_zero = capture_barrier_point(b.point, b.normal, pursuer, gamma, 0.0);
          REQUIRE(at_zero.has_value());
          CHECK((*at_zero - barrier_point(b.point, b.normal, pursuer, gamma)).norm() <= 1e-12 * t->size());
        }
      }
    }
    // l = 0 gives the point-capture curve itself.
    const auto e = make_ellipse_target({0.5, -1}, {3, 1}, 35);
    CHECK(barrier_curve(*e, {2.5, -2}, 0.7, 300, 0.0).points() == barrier_curve(*e, {2.5, -2}, 0.7, 300).points());
  }

  TEST_CASE("solve_game: with a capture radius the capture point is on the oval, the attack point is the point-capture one, values shift by l") {
    const auto t = make_ellipse_target({0.5, -1}, {3, 1}, 35);
    const Speeds speeds{1.0, 0.6};
    const double l = 0.4;
    const GameState capture_state{{1.0, 1.5}, {3.0, 3.5}};
    const GameSolution c = solve_game(*t, capture_state, speeds, {AttackSolver::ipopt, true, l});
    REQUIRE(c.game == GameKind::capture);
    CHECK(c.capture_radius == l);
    CHECK(c.value == c.barrier);
    CHECK(c.barrier > barrier(*t, capture_state, speeds.gamma()));
    CHECK(std::abs(oval_margin(c.point, capture_state.pursuer, capture_state.evader, speeds.gamma(), l)) <= 1e-9);
    CHECK(t->project(c.point).distance == doctest::Approx(c.value).epsilon(1e-9));
    // Both arrive together: the pursuer l short of x*, the evader at it.
    CHECK(c.terminal_time == doctest::Approx((c.point - capture_state.evader).norm() / speeds.evader).epsilon(1e-9));
    CHECK((c.capture_pursuer_point - capture_state.pursuer).norm() == doctest::Approx(l).epsilon(1e-12));
    CHECK(std::abs(cross(c.u_pursuer, c.capture_pursuer_point - capture_state.pursuer)) <= 1e-9);  // k* on the way

    const GameState attack_state{{-3.0, 2.0}, {2.0, 1.2}};
    const GameSolution a0 = solve_game(*t, attack_state, speeds, {AttackSolver::ipopt});
    const GameSolution a = solve_game(*t, attack_state, speeds, {AttackSolver::ipopt, true, l});
    REQUIRE(a.game == GameKind::attack);
    REQUIRE(a0.game == GameKind::attack);
    CHECK(a.barrier <= 0.0);
    CHECK((a.point - a0.point).norm() <= 1e-12);
    CHECK(a.value == doctest::Approx(a0.value - l).epsilon(1e-12));
    CHECK(a.value > 0.0);
    CHECK(a.warnings.empty());
  }

  TEST_CASE("solve_game, barrier: a negative, non-finite or covering capture radius is a one-line error") {
    const auto t = make_circle_target({0, 0}, 1);
    const GameState s{{0, -2}, {3, 2}};  // 5 apart
    const auto message = [&](double l) {
      try {
        (void)solve_game(*t, s, {1.0, 0.5}, {AttackSolver::newton, true, l});
      } catch (const Error& e) {
        return std::string(e.what());
      }
      return std::string("no error");
    };
    CHECK(message(-0.1).find("capture radius must be a finite number >= 0, got -0.1; use 0 for point capture") != std::string::npos);
    CHECK(message(std::numeric_limits<double>::quiet_NaN()).find("finite number >= 0") != std::string::npos);
    CHECK(message(std::numeric_limits<double>::infinity()).find("finite number >= 0") != std::string::npos);
    CHECK(message(5.0).find("covers the evader (|xE - xP| = 5)") != std::string::npos);
    CHECK(message(7.0).find("use a radius below 5 or move the players apart") != std::string::npos);
    for (const double l : {-1.0, 5.0, 7.0}) CHECK(message(l).find('\n') == std::string::npos);
    CHECK_THROWS_AS((void)barrier(*t, s, 0.5, -1.0), Error);
    CHECK_THROWS_AS((void)barrier_curve(*t, s.pursuer, 0.5, 100, -1.0), Error);
    CHECK_THROWS_AS((void)solve_game(*t, s, {0.5, 1.0}, {AttackSolver::newton, true, 1.0}), Error);  // vE > vP
  }

  TEST_CASE("simulate: the oval decides the winner: the winner's optimal play beats 200 deviations per state on 50 states") {
    // 25 capture-set and 25 attack-set states on an ellipse, l from 0.05 to 0.9 |xE - xP|. Capture
    // set: the optimal pursuer (playing the game with radius l) against the optimal evader and 200
    // deviations (100 fixed headings, 100 headings turned from the optimal) always captures, and
    // the evader is then no nearer the target than B_l (to the discretisation). Attack set: the
    // evader running straight at x+ (its optimal path) against the optimal pursuer and 200
    // deviations always arrives. The sanitizer build plays every k_sweep_stride-th deviation.
    const auto t = make_ellipse_target({0.5, -1}, {3, 1}, 35);
    const double dt = 2e-2, slack = 2.0 * dt;
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
    int capture_states = 0, attack_states = 0, games = 0;
    for (const Sampled& x : sample_states(*t, 400, 3, 0.8)) {
      if (capture_states + attack_states == 50) break;
      const Speeds speeds{1.0, x.gamma};
      const double l = std::max(x.l, 0.05 * (x.state.evader - x.state.pursuer).norm());
      const GameSolution g = solve_game(*t, x.state, speeds, {AttackSolver::newton, true, l});
      // Away from the barrier, where the discretisation could decide.
      if (std::abs(g.barrier) < 0.05 * t->size()) continue;
      const bool capture = g.game == GameKind::capture;
      if (capture ? capture_states == 25 : attack_states == 25) continue;
      ++(capture ? capture_states : attack_states);
      CAPTURE(x.state.pursuer);
      CAPTURE(x.state.evader);
      CAPTURE(x.gamma);
      CAPTURE(l);
      SimulationOptions o;
      o.dt = dt;
      o.t_max = 60;
      o.capture_radius = l;
      const auto optimal_p = make_strategy(Role::pursuer, "optimal");
      const auto optimal_e = make_strategy(Role::evader, "optimal");
      struct Heading final : Strategy {
        explicit Heading(Vec2 direction) : u(direction.normalized()) {}
        Vec2 control(const GameState&, const DecisionContext&) const override { return u; }
        std::string name() const override { return "heading"; }
        Vec2 u;
      };
      struct Turned final : Strategy {
        Turned(Role r, double a) : role(r), c(std::cos(a)), s(std::sin(a)) {}
        Vec2 control(const GameState&, const DecisionContext& context) const override {
          const GameSolution& sol = context.solution();
          const Vec2 u = role == Role::pursuer ? sol.u_pursuer : sol.u_evader;
          return {c * u.x() - s * u.y(), s * u.x() + c * u.y()};
        }
        std::string name() const override { return "turned"; }
        bool needs_solution() const override { return true; }
        Role role;
        double c, s;
      };
      const Heading to_attack_point(g.point - x.state.evader);
      const Strategy& winner = capture ? static_cast<const Strategy&>(*optimal_p) : to_attack_point;
      const Role loser = capture ? Role::evader : Role::pursuer;
      const auto play = [&](const Strategy& other) {
        ++games;
        return capture ? simulate(*t, x.state, speeds, winner, other, o) : simulate(*t, x.state, speeds, other, winner, o);
      };
      const auto check = [&](const SimulationResult& r) {
        CAPTURE(to_string(r.outcome));
        if (capture) {
          REQUIRE(r.outcome == Outcome::capture);
          CHECK(t->project(r.final_state.evader).distance >= g.value - slack);
        } else {
          REQUIRE(r.outcome == Outcome::attack);
          CHECK((r.final_state.evader - r.final_state.pursuer).norm() - l >= -slack);
        }
      };
      // Optimal against optimal: the winner B_l says, with the value.
      const SimulationResult both = play(capture ? static_cast<const Strategy&>(*optimal_e) : *optimal_p);
      check(both);
      if (capture) CHECK(t->project(both.final_state.evader).distance == doctest::Approx(g.value).epsilon(slack));
      for (int k = 0; k < 200; ++k) {
        const double a = angle(rng);
        if (k % k_sweep_stride != 0) continue;
        CAPTURE(k);
        if (k < 100) check(play(Heading({std::cos(a), std::sin(a)})));
        else check(play(Turned(loser, a / 2.0)));
      }
    }
    MESSAGE(capture_states << " capture-set and " << attack_states << " attack-set states, " << games << " games");
    CHECK(capture_states == 25);
    CHECK(attack_states == 25);
  }

  TEST_CASE("solve_game: a capture radius on a target that is not convex warns, and B_l > 0 is a lower bound of the oval's distance") {
    // Two overlapping discs, a waist with two inward corners (docs/math.md, "Capture radius": only B_l > 0 => capture and a witness => attack
    // are proven there; the value is that of the best Apollonius disk holding the oval).
    const auto t = make_expression_target("min((x - 0.8)^2 + y^2 - 1, (x + 0.8)^2 + y^2 - 1)");
    REQUIRE(!t->is_convex());
    const std::vector<Vec2> points = dense_boundary(*t, 3000);
    int positive = 0;
    for (const Sampled& x : sample_states(*t, 40, 9)) {
      CAPTURE(x.state.pursuer);
      CAPTURE(x.state.evader);
      const GameSolution g = solve_game(*t, x.state, {1.0, x.gamma}, {AttackSolver::newton, true, x.l});
      bool warned = false;
      for (const auto& w : g.warnings) warned |= w.find("capture radius on a target that is not convex") != std::string::npos;
      CHECK(warned);
      const OvalBruteForce b = brute_force(points, x.state, x.gamma, x.l, 1000);
      bool unproven = false;
      for (const auto& w : g.warnings) unproven |= w.find("is not proven") != std::string::npos;
      if (g.barrier > 0.0) {
        ++positive;
        CHECK(!b.attack);
        CHECK(g.barrier <= b.distance + 1e-9 * t->size());
      } else if (!unproven) {
        CHECK(b.attack);  // a point of the target inside the oval was found
      }
    }
    CHECK(positive >= 5);
    // A convex target with the same radius does not warn.
    const auto disc = make_circle_target({0, 0}, 1);
    CHECK(solve_game(*disc, {{0, -3}, {3, 2}}, {1.0, 0.5}, {AttackSolver::newton, true, 0.5}).warnings.empty());
  }
}
