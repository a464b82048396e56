#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "tptdg/error.hpp"
#include "tptdg/simulate.hpp"

using namespace tptdg;

namespace {

constexpr const char* k_paper = "x^4 + x^2*y^2 - 2*x*y^2 - 2*y^3 + y^4";
const Speeds k_speeds{1.0, 0.7};

SimulationResult play(const Target& t, const GameState& s, const std::string& p, const std::string& e,
                      double dt = 1e-3, std::optional<double> radius = std::nullopt) {
  SimulationOptions o;
  o.dt = dt;
  o.t_max = 60;
  o.capture_radius = radius;
  return simulate(t, s, k_speeds, *make_strategy(Role::pursuer, p), *make_strategy(Role::evader, e), o);
}

// A deviation: the optimal heading turned by a fixed angle.
class TurnedOptimal final : public Strategy {
 public:
  TurnedOptimal(Role role, double angle) : role_(role), c_(std::cos(angle)), s_(std::sin(angle)) {}
  Vec2 control(const GameState&, const DecisionContext& context) const override {
    const GameSolution& g = context.solution();
    const Vec2 u = role_ == Role::pursuer ? g.u_pursuer : g.u_evader;
    return {c_ * u.x() - s_ * u.y(), s_ * u.x() + c_ * u.y()};
  }
  std::string name() const override { return "turned optimal"; }
  bool needs_solution() const override { return true; }

 private:
  Role role_;
  double c_, s_;
};

// The payoffs of the paper: capture game J_c = dist(xE(t_c), Omega), attack game J_a = |xE - xP|
// at the attack.
double payoff(const Target& t, const SimulationResult& r) {
  if (r.outcome == Outcome::capture) return t.project(r.final_state.evader).distance;
  return (r.final_state.evader - r.final_state.pursuer).norm();
}

}  // namespace

TEST_SUITE("simulate") {
  TEST_CASE("simulate: optimal play ends at the capture point and keeps B constant") {
    const auto t = make_expression_target(k_paper);
    const GameState s{{1, -0.5}, {3, 1}};
    const GameSolution g = solve_game(*t, s, k_speeds);
    const SimulationResult r = play(*t, s, "optimal", "optimal", 1e-3, 1e-7);
    CHECK(r.outcome == Outcome::capture);
    CHECK(!r.t_switch);
    CHECK((r.final_state.evader - g.point).norm() < 1e-6);
    CHECK((r.final_state.pursuer - g.point).norm() < 1e-6);
    CHECK(r.t_final == doctest::Approx(g.terminal_time).epsilon(1e-6));
    for (const auto& row : r.trajectory) CHECK(row.barrier == doctest::Approx(g.barrier).epsilon(1e-9));
  }

  TEST_CASE("simulate: optimal play ends at the attack point; B stays <= 0") {
    const auto t = make_expression_target(k_paper);
    const GameState s{{1, -0.5}, {2.5, 1}};
    const GameSolution g = solve_game(*t, s, k_speeds);
    const SimulationResult r = play(*t, s, "optimal", "optimal");
    CHECK(r.outcome == Outcome::attack);
    CHECK(!r.t_switch);
    CHECK((r.final_state.evader - g.point).norm() < 1e-9);
    CHECK(r.t_final == doctest::Approx(g.terminal_time).epsilon(1e-9));
    CHECK((r.final_state.evader - r.final_state.pursuer).norm() == doctest::Approx(g.value).epsilon(1e-9));
    for (const auto& row : r.trajectory) CHECK(row.barrier <= 0.0);
  }

  TEST_CASE("simulate: pure pursuit lets the state cross the barrier (paper, Figure 1(b))") {
    const auto t = make_expression_target(k_paper);
    const SimulationResult r = play(*t, {{1, -0.5}, {3, 1}}, "pure-pursuit", "optimal");
    CHECK(r.outcome == Outcome::attack);
    REQUIRE(r.t_switch);
    CHECK(*r.t_switch > 0.0);
    CHECK(*r.t_switch < r.t_final);
    CHECK(r.trajectory.front().barrier > 0.0);
    CHECK(r.trajectory.back().barrier <= 0.0);
    CHECK(t->h(r.final_state.evader) == doctest::Approx(0.0).epsilon(1e-12));
    // B changes sign exactly once, at t_switch.
    for (const auto& row : r.trajectory) CHECK((row.barrier > 0.0) == (row.t < *r.t_switch));
  }

  TEST_CASE("simulate: an evader heading straight for the target retreats into the capture set (Figure 2(b))") {
    const auto t = make_expression_target(k_paper);
    const SimulationResult r = play(*t, {{1, -0.5}, {2.5, 1}}, "optimal", "straight:1.8,0.6");
    CHECK(r.outcome == Outcome::capture);
    REQUIRE(r.t_switch);
    CHECK(r.trajectory.front().barrier <= 0.0);
    CHECK(r.trajectory.back().barrier > 0.0);
  }

  TEST_CASE("simulate: capture and attack events are located inside a step") {
    const auto t = make_circle_target({0, 0}, 1);
    // Evader runs straight away along a line, the pursuer follows: capture when the gap closes
    // to the radius, at (d0 - r) / (vP - vE), whatever the step.
    const SimulationResult c = play(*t, {{5, 0}, {7, 0}}, "pure-pursuit", "pure-evasion", 0.1, 0.25);
    CHECK(c.outcome == Outcome::capture);
    CHECK(c.t_final == doctest::Approx((2.0 - 0.25) / 0.3).epsilon(1e-12));
    // Evader runs for the centre from distance 4: attack at (4 - 1) / vE.
    const SimulationResult a = play(*t, {{0, 6}, {4, 0}}, "straight:0,6", "straight:0,0", 0.1);
    CHECK(a.outcome == Outcome::attack);
    CHECK(a.t_final == doctest::Approx(3.0 / 0.7).epsilon(1e-12));
    CHECK(a.final_state.evader.x() == doctest::Approx(1.0).epsilon(1e-12));
  }

  TEST_CASE("simulate: an evader starting inside the target has attacked at t = 0") {
    const auto t = make_circle_target({0, 0}, 1);
    const SimulationResult r = play(*t, {{0, 3}, {0.5, 0}}, "optimal", "optimal");
    CHECK(r.outcome == Outcome::attack);
    CHECK(r.t_final == 0.0);
    CHECK(r.trajectory.size() == 1);
  }

  TEST_CASE("simulate: t_max ends the game as a timeout") {
    const auto t = make_circle_target({0, 0}, 1);
    SimulationOptions o;
    o.dt = 0.01;
    o.t_max = 0.5;
    const SimulationResult r = simulate(*t, {{0, 6}, {4, 0}}, k_speeds, *make_strategy(Role::pursuer, "straight:0,6"),
                                        *make_strategy(Role::evader, "straight:4,0"), o);
    CHECK(r.outcome == Outcome::timeout);
    CHECK(r.t_final == doctest::Approx(0.5));
  }

  TEST_CASE("simulate: bad options and strategy names are errors") {
    const auto t = make_circle_target({0, 0}, 1);
    const GameState s{{0, 6}, {4, 0}};
    const auto p = make_strategy(Role::pursuer, "optimal");
    const auto e = make_strategy(Role::evader, "optimal");
    for (const double dt : {0.0, -1e-3, std::nan("")}) {
      SimulationOptions o;
      o.dt = dt;
      CHECK_THROWS_WITH_AS(simulate(*t, s, k_speeds, *p, *e, o), doctest::Contains("dt"), Error);
    }
    SimulationOptions negative_radius;
    negative_radius.capture_radius = -1.0;
    CHECK_THROWS_AS(simulate(*t, s, k_speeds, *p, *e, negative_radius), Error);
    CHECK_THROWS_WITH_AS(make_strategy(Role::pursuer, "pure-evasion"), doctest::Contains("pure-pursuit"), Error);
    CHECK_THROWS_WITH_AS(make_strategy(Role::evader, "pure-pursuit"), doctest::Contains("pure-evasion"), Error);
    CHECK_THROWS_AS(make_strategy(Role::evader, "straight:1"), Error);
    CHECK_THROWS_AS(make_strategy(Role::evader, "straight:1,x"), Error);
  }

  TEST_CASE("simulate: saddle point, no sampled deviation improves the deviating player's payoff") {
    // With one player on its optimal feedback strategy, 200 deviations of the other (100 fixed
    // headings, 100 turned versions of the optimal heading) never beat the value by more than the
    // discretisation allows (controls held for dt).
    const auto t = make_expression_target(k_paper);
    const double dt = 4e-3, slack = 2.0 * dt;
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
    const GameState states[] = {{{1, -0.5}, {3, 1}}, {{0, 3}, {2.5, 4}}, {{1, -0.5}, {2.5, 1}}, {{3, 0}, {-1, 2.5}}};
    for (const GameState& s : states) {
      CAPTURE(s.pursuer);
      CAPTURE(s.evader);
      const GameSolution g = solve_game(*t, s, k_speeds, {AttackSolver::newton});
      const bool capture = g.game == GameKind::capture;
      SimulationOptions o;
      o.dt = dt;
      o.t_max = 40;
      o.capture_radius = 1e-4;
      const auto optimal_p = make_strategy(Role::pursuer, "optimal");
      const auto optimal_e = make_strategy(Role::evader, "optimal");
      // Both optimal: the payoff is the value, to the discretisation.
      const double j0 = payoff(*t, simulate(*t, s, k_speeds, *optimal_p, *optimal_e, o));
      CHECK(j0 == doctest::Approx(g.value).epsilon(slack));
      for (const Role deviator : {Role::pursuer, Role::evader}) {
        double closest = std::numeric_limits<double>::infinity();  // of a deviation to the value
        for (int k = 0; k < 200; ++k) {
          std::unique_ptr<Strategy> d;
          const double a = angle(rng);
          if (k < 100) {
            const Vec2& from = deviator == Role::pursuer ? s.pursuer : s.evader;
            const Vec2 goal = from + 10.0 * Vec2(std::cos(a), std::sin(a));
            d = make_strategy(deviator, "straight:" + std::to_string(goal.x()) + "," + std::to_string(goal.y()));
          } else {
            d = std::make_unique<TurnedOptimal>(deviator, a / 2.0);
          }
          const Strategy& p = deviator == Role::pursuer ? *d : *optimal_p;
          const Strategy& e = deviator == Role::evader ? *d : *optimal_e;
          const SimulationResult r = simulate(*t, s, k_speeds, p, e, o);
          const double j = payoff(*t, r);
          CAPTURE(k);
          CAPTURE(to_string(r.outcome));
          CAPTURE(j);
          if (capture && deviator == Role::evader) {  // evader minimises J_c and must not attack
            CHECK(r.outcome == Outcome::capture);
            CHECK(j >= g.value - slack);
          } else if (capture) {                       // pursuer maximises J_c
            if (r.outcome == Outcome::capture) CHECK(j <= g.value + slack);
          } else if (deviator == Role::pursuer) {     // pursuer minimises J_a and cannot capture
            CHECK(r.outcome == Outcome::attack);
            CHECK(j >= g.value - slack);
          } else {                                    // evader maximises J_a
            if (r.outcome == Outcome::attack) CHECK(j <= g.value + slack);
          }
          const bool comparable = r.outcome == (capture ? Outcome::capture : Outcome::attack);
          if (comparable) closest = std::min(closest, std::abs(j - g.value));
        }
        MESSAGE(std::string(capture ? "capture" : "attack") << " state, "
                << std::string(deviator == Role::pursuer ? "pursuer" : "evader")
                << " deviating: closest payoff to the value " << closest);
      }
    }
  }
}
