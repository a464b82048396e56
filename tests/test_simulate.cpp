#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include <Eigen/Geometry>

#include "test_support.hpp"
#include "tptdg/error.hpp"
#include "tptdg/simulate.hpp"
#include "tptdg/target3.hpp"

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

// A constant control, whatever the state: a straight line at the player's top speed.
class Heading final : public Strategy {
 public:
  explicit Heading(Vec2 u) : u_(u.normalized()) {}
  Vec2 control(const GameState&, const DecisionContext&) const override { return u_; }
  std::string name() const override { return "heading"; }

 private:
  Vec2 u_;
};

// The evader runs from `from` along `u` (unit) with the pursuer parked far away: the game ends
// when the evader reaches the target.
SimulationResult run_across(const Target& t, const Vec2& from, const Vec2& u, double dt = 1e-3) {
  SimulationOptions o;
  o.dt = dt;
  o.t_max = 1.0;
  const Vec2 far(0, 1e3);
  return simulate(t, {far, from}, k_speeds, *make_strategy(Role::pursuer, "straight:0,1000"), Heading(u), o);
}

// The first s >= 0 with h(from + s u) <= 0, from samples spaced `spacing` (an upper bound, within
// `spacing` of the entry), or -1 if none up to `length`.
double dense_entry(const Target& t, const Vec2& from, const Vec2& u, double spacing, double length) {
  for (long i = 0; static_cast<double>(i) * spacing <= length; ++i) {
    const double s = static_cast<double>(i) * spacing;
    if (t.h(from + s * u) <= 0.0) return s;
  }
  return -1.0;
}

// The distance between the players along a trajectory falls at every step.
bool distance_falls(const SimulationResult& r) {
  for (std::size_t i = 1; i < r.trajectory.size(); ++i) {
    const auto gap = [&](std::size_t k) { return (r.trajectory[k].state.evader - r.trajectory[k].state.pursuer).norm(); };
    if (!(gap(i) < gap(i - 1))) return false;
  }
  return true;
}

// The payoffs of the paper: capture game J_c = dist(xE(t_c), Omega), attack game J_a = |xE - xP|
// at the attack.
double payoff(const Target& t, const SimulationResult& r) {
  if (r.outcome == Outcome::capture) return t.project(r.final_state.evader).distance;
  return (r.final_state.evader - r.final_state.pursuer).norm();
}

// One sampled deviation of a saddle-point test: the deviating player's payoff j (and the
// outcome) against the value, to `slack`.
void check_deviation(bool capture, Role deviator, Outcome outcome, double j, double value, double slack) {
  if (capture && deviator == Role::evader) {  // evader minimises J_c and must not attack
    CHECK(outcome == Outcome::capture);
    CHECK(j >= value - slack);
  } else if (capture) {                       // pursuer maximises J_c
    if (outcome == Outcome::capture) CHECK(j <= value + slack);
  } else if (deviator == Role::pursuer) {     // pursuer minimises J_a and cannot capture
    CHECK(outcome == Outcome::attack);
    CHECK(j >= value - slack);
  } else {                                    // evader maximises J_a
    if (outcome == Outcome::attack) CHECK(j <= value + slack);
  }
}

}  // namespace

TEST_SUITE("simulate") {
  TEST_CASE("simulate: optimal play ends at the capture point and keeps B constant") {
    const auto t = make_expression_target(k_paper);
    const GameState s{{1, -0.5}, {3, 1}};
    // A capture radius that is set is the game's: B is B_l, with the same radius as the solution.
    const GameSolution g = solve_game(*t, s, k_speeds, {AttackSolver::ipopt, true, 1e-7});
    const SimulationResult r = play(*t, s, "optimal", "optimal", 1e-3, 1e-7);
    CHECK(r.outcome == Outcome::capture);
    CHECK(!r.t_switch);
    CHECK((r.final_state.evader - g.point).norm() < 1e-6);
    CHECK((r.final_state.pursuer - g.point).norm() < 1e-6);
    CHECK(r.t_final == doctest::Approx(g.terminal_time).epsilon(1e-6));
    // The last row is the captured state (|xE - xP| <= l), where B_l is its limit dist(xE, Omega):
    // the evader is caught up to l short of x*.
    for (std::size_t i = 0; i + 1 < r.trajectory.size(); ++i) {
      CHECK(r.trajectory[i].barrier == doctest::Approx(g.barrier).epsilon(1e-9));
    }
    CHECK(r.trajectory.back().barrier == doctest::Approx(g.barrier).epsilon(1e-6));
  }

  TEST_CASE("simulate: at equal speeds the optimal pursuer keeps B1 > 0 against every evader tried, optimal play meets at x*") {
    const auto t = make_circle_target({0, 0}, 1);
    const Speeds equal{1.0, 1.0};
    const GameState s{{0, -2}, {0.5, 5}};
    const GameSolution g = solve_game(*t, s, equal);
    REQUIRE(g.barrier > 0.0);
    SimulationOptions o;
    o.t_max = 30;
    o.capture_radius = 1e-6;
    const auto optimal = make_strategy(Role::pursuer, "optimal");
    for (const char* evader : {"optimal", "pure-evasion", "straight:0,1", "straight:0.9,0.3", "straight:-0.7,0.7"}) {
      CAPTURE(evader);
      const SimulationResult r = simulate(*t, s, equal, *optimal, *make_strategy(Role::evader, evader), o);
      CHECK(r.outcome != Outcome::attack);
      CHECK(!r.t_switch);
      for (const auto& row : r.trajectory) CHECK(row.barrier > 0.0);
      if (std::string(evader) == "optimal") {
        CHECK(r.outcome == Outcome::capture);  // both head for x* and arrive together
        CHECK((r.final_state.evader - g.point).norm() < 1e-5);
      }
      if (std::string(evader) == "pure-evasion") CHECK(r.outcome == Outcome::timeout);  // never caught
    }
    // From the attack set the optimal evader reaches its attack point first.
    const GameState a{{0, -2}, {3, 2}};
    const GameSolution ga = solve_game(*t, a, equal);
    REQUIRE(ga.barrier < 0.0);
    const SimulationResult r = simulate(*t, a, equal, *optimal, *make_strategy(Role::evader, "optimal"), o);
    CHECK(r.outcome == Outcome::attack);
    CHECK((r.final_state.evader - ga.point).norm() < 1e-6);
    CHECK((r.final_state.evader - r.final_state.pursuer).norm() == doctest::Approx(ga.value).epsilon(1e-6));
  }

  TEST_CASE("simulate: optimal play ends at the attack point, B stays <= 0") {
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

  TEST_CASE("simulate: each sample records the controls that move the players to the next") {
    const auto t = make_expression_target(k_paper);
    const GameState s{{1, -0.5}, {2.5, 1}};
    const SimulationResult r = play(*t, s, "optimal", "optimal");
    REQUIRE(r.trajectory.size() > 2);
    // The optimal headings at the start are solve_game's.
    const GameSolution g = solve_game(*t, s, k_speeds, {AttackSolver::newton});
    CHECK((r.trajectory.front().u_pursuer - g.u_pursuer).norm() < 1e-9);
    CHECK((r.trajectory.front().u_evader - g.u_evader).norm() < 1e-9);
    for (std::size_t k = 0; k + 1 < r.trajectory.size(); ++k) {
      const TrajectorySample& a = r.trajectory[k];
      const TrajectorySample& b = r.trajectory[k + 1];
      const double dt = b.t - a.t;
      CHECK((b.state.pursuer - a.state.pursuer - k_speeds.pursuer * dt * a.u_pursuer).norm() < 1e-12);
      CHECK((b.state.evader - a.state.evader - k_speeds.evader * dt * a.u_evader).norm() < 1e-12);
    }
    CHECK(r.trajectory.back().u_pursuer == Vec2::Zero());
    CHECK(r.trajectory.back().u_evader == Vec2::Zero());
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
    // discretisation allows (controls held for dt). The sanitizer build plays every
    // k_sweep_stride-th of them.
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
          if (k % k_sweep_stride != 0) continue;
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
          check_deviation(capture, deviator, r.outcome, j, g.value, slack);
          const bool comparable = r.outcome == (capture ? Outcome::capture : Outcome::attack);
          if (comparable) closest = std::min(closest, std::abs(j - g.value));
        }
        MESSAGE(std::string(capture ? "capture" : "attack") << " state, "
                << std::string(deviator == Role::pursuer ? "pursuer" : "evader")
                << " deviating: closest payoff to the value " << closest);
      }
    }
  }

  TEST_CASE("simulate: arrivals across a needle-thin part are located exactly (x^2 + k y^2 - 1, k = 1e2 to 1e6)") {
    // The evader crosses the needle's axis where the needle is 5e-6 wide, at angles from 15 to
    // 165 degrees to it, and (a second family) where it is 2 / sqrt(k) wide. The entry is the smaller root of the
    // ellipse's quadratic along the line; a dense scan of h along the line, spaced a twentieth of
    // the chord, brackets it independently.
    for (const double k : {1e2, 1e3, 1e4, 1e5, 1e6}) {
      const auto t = make_expression_target("x^2 + " + std::to_string(static_cast<long>(k)) + "*y^2 - 1");
      for (const double half_width : {2.5e-6, 1.0 / std::sqrt(k)}) {
        const Vec2 q(std::sqrt(1.0 - k * half_width * half_width), 0.0);  // on the axis, inside
        for (const double degrees : {15.0, 40.0, 65.0, 90.0, 115.0, 140.0, 165.0}) {
          const double a = degrees * std::numbers::pi / 180.0;
          const Vec2 u(std::cos(a), -std::sin(a));
          double back = 0.01;  // from outside: a wide needle at a shallow angle needs a longer run
          while (t->h(q - back * u) <= 0.0) back *= 2.0;
          const Vec2 from = q - back * u;
          // (fx + s ux)^2 + k (fy + s uy)^2 = 1
          const double qa = u.x() * u.x() + k * u.y() * u.y();
          const double qb = 2.0 * (from.x() * u.x() + k * from.y() * u.y());
          const double qc = from.x() * from.x() + k * from.y() * from.y() - 1.0;
          const double root = std::sqrt(qb * qb - 4.0 * qa * qc);
          const double s_in = 2.0 * qc / (-qb + root), s_out = (-qb + root) / (2.0 * qa);
          CAPTURE(k);
          CAPTURE(half_width);
          CAPTURE(degrees);
          const double spacing = (s_out - s_in) / 20.0;
          const double dense = dense_entry(*t, from, u, spacing, s_out);
          REQUIRE(dense > 0.0);
          CHECK(dense - spacing <= s_in);
          CHECK(s_in <= dense);
          const SimulationResult r = run_across(*t, from, u);
          REQUIRE(r.outcome == Outcome::attack);
          CHECK(r.t_final * k_speeds.evader == doctest::Approx(s_in).epsilon(1e-10));
          CHECK((r.final_state.evader - (from + s_in * u)).norm() < 1e-10);
          CHECK(r.t_final * k_speeds.evader <= dense);
        }
      }
    }
  }

  TEST_CASE("simulate: optimal play arrives where and when solve says on a needle's thin part (issue 15)") {
    // x^2 + 1e6 y^2 - 1: evaders round the tip, the attack point on the part thinner than 1e-4;
    // a step carries the evader 7e-4, across it. The run must end there, not in a late capture.
    const auto t = make_expression_target("x^2 + 1000000*y^2 - 1");
    for (const double degrees : {-60.0, -30.0, -10.0, 10.0, 30.0, 60.0}) {
      const double a = degrees * std::numbers::pi / 180.0;
      const GameState s{{-2.5, 0.5}, {1.0 + 0.35 * std::cos(a), 0.35 * std::sin(a)}};
      const GameSolution g = solve_game(*t, s, k_speeds, {AttackSolver::newton});
      CAPTURE(degrees);
      REQUIRE(g.game == GameKind::attack);
      REQUIRE(std::abs(g.point.y()) < 5e-5);  // the needle is at most 1e-4 wide there
      const SimulationResult r = play(*t, s, "optimal", "optimal");
      REQUIRE(r.outcome == Outcome::attack);
      CHECK(r.t_final == doctest::Approx(g.terminal_time).epsilon(1e-6));
      CHECK((r.final_state.evader - g.point).norm() < 1e-6);
      // Independently: the evader never stepped over the target (dense h along each step).
      int inside = 0;
      for (std::size_t i = 1; i < r.trajectory.size(); ++i) {
        const Vec2 from = r.trajectory[i - 1].state.evader, to = r.trajectory[i].state.evader;
        for (int j = 0; j < 1000; ++j) inside += t->h(from + (to - from) * (j / 1000.0)) <= 0.0;
      }
      CHECK(inside == 0);
    }
  }

  TEST_CASE("simulate: arrivals across thin parts of non-convex and cornered targets are located (sphere tracing)") {
    // A banana (y - 2 x^2)^2 k + x^2 - 1 (non-convex) crossed upright near its tips, where the
    // entry is 2 x^2 + sqrt((1 - x^2) / k), and a thin diamond (corners: not certified convex)
    // crossed at angles near its tip; each against a dense scan of h along the line.
    const auto banana = make_expression_target("10000*(y - 2*x^2)^2 + x^2 - 1");
    REQUIRE(!banana->is_convex());
    for (const double half_width : {2.5e-6, 1e-4, 5e-3}) {
      for (const double sign : {-1.0, 1.0}) {
        const double x = sign * std::sqrt(1.0 - 1e4 * half_width * half_width);
        const Vec2 from(x, 2.0 * x * x + 0.01), u(0, -1);
        CAPTURE(half_width);
        CAPTURE(sign);
        const double s_in = from.y() - (2.0 * x * x + half_width);
        const double spacing = half_width / 10.0;
        const double dense = dense_entry(*banana, from, u, spacing, 0.02);
        REQUIRE(dense > 0.0);
        CHECK(dense - spacing <= s_in + 1e-12);
        const SimulationResult r = run_across(*banana, from, u);
        REQUIRE(r.outcome == Outcome::attack);
        CHECK(r.t_final * k_speeds.evader == doctest::Approx(s_in).epsilon(1e-9));
      }
    }
    const auto diamond = make_expression_target("abs(x) + 1000*abs(y) - 1");
    REQUIRE(!diamond->is_convex());
    for (const double degrees : {20.0, 55.0, 90.0, 125.0, 160.0}) {
      const double a = degrees * std::numbers::pi / 180.0;
      const Vec2 u(std::cos(a), -std::sin(a)), q(1.0 - 2.5e-3, 0.0);  // 5e-6 wide at q
      const Vec2 from = q - 0.01 * u;
      CAPTURE(degrees);
      const double spacing = 2.5e-7;
      const double dense = dense_entry(*diamond, from, u, spacing, 0.02);
      REQUIRE(dense > 0.0);
      const SimulationResult r = run_across(*diamond, from, u);
      REQUIRE(r.outcome == Outcome::attack);
      const double s = r.t_final * k_speeds.evader;
      CHECK(s <= dense);
      CHECK(s >= dense - spacing);
      CHECK(diamond->h(r.final_state.evader) <= 1e-12);
    }
  }

  TEST_CASE("simulate: a capture radius below vP dt is met inside the step, pure pursuit closes monotonically") {
    // Pure pursuit of an evader on a straight line: vP r + vE xi falls at the constant rate
    // vP^2 - vE^2 (xi: the gap along the evader's heading), so capture at r -> 0 comes at
    // (vP d0 + vE xi0) / (vP^2 - vE^2); holding headings for dt moves that by O(dt).
    const auto t = make_circle_target({0, -1e3}, 1);
    const double dt = 0.01;
    for (const double radius : {0.0, 1e-9, 1e-5, 1e-3}) {
      for (const double degrees : {0.0, 45.0, 90.0, 135.0, 170.0}) {
        const double a = degrees * std::numbers::pi / 180.0;
        const GameState s{{0, 0}, {1, 0}};
        SimulationOptions o;
        o.dt = dt;
        o.t_max = 20;
        o.capture_radius = radius;
        const SimulationResult r = simulate(*t, s, k_speeds, *make_strategy(Role::pursuer, "pure-pursuit"),
                                            Heading({std::cos(a), std::sin(a)}), o);
        CAPTURE(radius);
        CAPTURE(degrees);
        REQUIRE(r.outcome == Outcome::capture);
        const double vp = k_speeds.pursuer, ve = k_speeds.evader;
        CHECK(r.t_final == doctest::Approx((vp + ve * std::cos(a)) / (vp * vp - ve * ve)).epsilon(2.0 * dt));
        const double gap = (r.final_state.evader - r.final_state.pursuer).norm();
        CHECK(gap <= radius + 1e-12);
        CHECK(gap >= radius - 1e-12);
        CHECK(distance_falls(r));
      }
    }
  }

  TEST_CASE("simulate: an optimal pursuer within a step of a deviating evader meets it, no chatter") {
    // Capture-game states on the paper's target; the evader runs a fixed heading instead of its
    // optimal one. Once the pursuer is within a few steps the gap must fall at every step down to
    // the capture radius, far below vP dt.
    const auto t = make_expression_target(k_paper);
    const double dt = 0.01;
    for (const double degrees : {0.0, 60.0, 120.0, 180.0, 240.0, 300.0}) {
      const double a = degrees * std::numbers::pi / 180.0;
      for (const double radius : {0.0, 1e-9}) {
        SimulationOptions o;
        o.dt = dt;
        o.t_max = 30;
        o.capture_radius = radius;
        const GameState s{{1, -0.5}, {3, 1}};
        const SimulationResult r = simulate(*t, s, k_speeds, *make_strategy(Role::pursuer, "optimal"),
                                            Heading({std::cos(a), std::sin(a)}), o);
        CAPTURE(degrees);
        CAPTURE(radius);
        if (r.outcome != Outcome::capture) continue;  // this heading reached the target first
        const double gap = (r.final_state.evader - r.final_state.pursuer).norm();
        CHECK(gap <= radius + 1e-12);
        SimulationResult tail;
        for (const auto& row : r.trajectory) {
          if ((row.state.evader - row.state.pursuer).norm() < 5.0 * k_speeds.pursuer * dt) tail.trajectory.push_back(row);
        }
        CHECK(tail.trajectory.size() >= 2);
        CHECK(distance_falls(tail));
      }
    }
    // Both optimal with radius 0: they meet at the capture point at the terminal time.
    const GameState s{{1, -0.5}, {3, 1}};
    const GameSolution g = solve_game(*t, s, k_speeds);
    const SimulationResult r = play(*t, s, "optimal", "optimal", 1e-2, 0.0);
    REQUIRE(r.outcome == Outcome::capture);
    CHECK(r.t_final == doctest::Approx(g.terminal_time).epsilon(1e-9));
    CHECK((r.final_state.evader - g.point).norm() < 1e-8);
  }

  // The game in space (the same templates as in the plane).
  TEST_CASE("simulate in 3-D: with every point in z = 0 and a sphere, the game plays as in the plane with the circle") {
    const auto circle = make_circle_target({0.5, -0.25}, 1);
    const auto sphere = make_sphere_target({0.5, -0.25, 0}, 1);
    const auto lift = [](const Vec2& p) { return Vec3(p.x(), p.y(), 0.0); };
    const auto lift_name = [](const std::string& name) {
      return name.rfind("straight:", 0) == 0 ? name + ",0" : name;
    };
    struct Case {
      GameState start;
      const char* pursuer;
      const char* evader;
    };
    const Case cases[] = {{{{0, 3}, {4, 0}}, "optimal", "optimal"},       // capture set
                          {{{0, 4}, {2.5, 0}}, "optimal", "optimal"},     // attack set
                          {{{-3, -2}, {3, 3}}, "pure-pursuit", "straight:0.8,0.6"},
                          {{{0, 3}, {4, 0}}, "straight:2,2", "pure-evasion"},
                          {{{0, 3}, {2.5, 0}}, "pure-pursuit", "optimal"}};
    SimulationOptions o;
    o.dt = 4e-3;
    o.t_max = 30;
    for (const Case& c : cases) {
      CAPTURE(c.pursuer);
      CAPTURE(c.evader);
      CAPTURE(c.start.evader);
      const SimulationResult plane = simulate(*circle, c.start, k_speeds, *make_strategy(Role::pursuer, c.pursuer),
                                              *make_strategy(Role::evader, c.evader), o);
      const SimulationResult3 space =
          simulate(*sphere, {lift(c.start.pursuer), lift(c.start.evader)}, k_speeds,
                   *make_strategy<3>(Role::pursuer, lift_name(c.pursuer)), *make_strategy<3>(Role::evader, lift_name(c.evader)), o);
      CHECK(to_string(space.outcome) == std::string(to_string(plane.outcome)));
      CHECK(space.t_final == doctest::Approx(plane.t_final).epsilon(1e-9));
      CHECK(space.steps == plane.steps);
      CHECK(space.capture_radius == doctest::Approx(plane.capture_radius).epsilon(1e-12));
      CHECK(space.t_switch.has_value() == plane.t_switch.has_value());
      if (space.t_switch && plane.t_switch) CHECK(*space.t_switch == doctest::Approx(*plane.t_switch).epsilon(1e-9));
      CHECK((space.final_state.pursuer - lift(plane.final_state.pursuer)).norm() < 1e-9);
      CHECK((space.final_state.evader - lift(plane.final_state.evader)).norm() < 1e-9);
      REQUIRE(space.trajectory.size() == plane.trajectory.size());
      double b = 0.0, z = 0.0;
      for (std::size_t i = 0; i < space.trajectory.size(); ++i) {
        b = std::max(b, std::abs(space.trajectory[i].barrier - plane.trajectory[i].barrier));
        z = std::max({z, std::abs(space.trajectory[i].state.pursuer.z()), std::abs(space.trajectory[i].state.evader.z())});
      }
      CHECK(b < 1e-9);
      CHECK(z < 1e-12);  // nothing leaves the plane
    }
  }

  TEST_CASE("simulate in 3-D: saddle point on the ellipsoid, no sampled deviation improves the deviating player's payoff") {
    // As in the plane: one player optimal, the other on straight runs in random directions of
    // space or on its optimal heading turned about a random axis; the winner holds, and the
    // deviating player's payoff is no better than the value beyond the discretisation.
    const auto t = make_ellipsoid_target({0, 0, 0}, {2, 1, 0.7}, {30, 20, 10});
    const auto payoff3 = [&](const SimulationResult3& r) {
      if (r.outcome == Outcome::capture) return t->project(r.final_state.evader).distance;
      return (r.final_state.evader - r.final_state.pursuer).norm();
    };
    // The optimal heading turned by `angle` about `axis` (Rodrigues).
    class Turned final : public Strategy3 {
     public:
      Turned(Role role, Vec3 axis, double angle) : role_(role), k_(axis.normalized()), angle_(angle) {}
      Vec3 control(const GameState3&, const DecisionContext3& context) const override {
        const GameSolution3& g = context.solution();
        const Vec3 u = role_ == Role::pursuer ? g.u_pursuer : g.u_evader;
        return std::cos(angle_) * u + std::sin(angle_) * k_.cross(u) + (1.0 - std::cos(angle_)) * k_.dot(u) * k_;
      }
      std::string name() const override { return "turned optimal"; }
      bool needs_solution() const override { return true; }

     private:
      Role role_;
      Vec3 k_;
      double angle_;
    };
    const double dt = 4e-3, slack = 2.0 * dt;
    std::mt19937 rng(7);
    std::normal_distribution<double> normal;
    std::uniform_real_distribution<double> angle(-std::numbers::pi / 2, std::numbers::pi / 2);
    const GameState3 states[] = {{{0.5, -2.5, 1}, {3, 1.5, 1}}, {{2.5, 0.5, 1.5}, {3.5, 2, -0.5}}};
    for (const GameState3& s : states) {
      CAPTURE(s.evader);
      const GameSolution3 g = solve_game(*t, s, k_speeds, {AttackSolver::newton});
      const bool capture = g.game == GameKind::capture;
      CHECK(capture == (&s != &states[0]));  // the first state is in the attack set, the second in the capture set
      SimulationOptions o;
      o.dt = dt;
      o.t_max = 20;  // point capture, the default radius standing in (a set one is 2-D only)
      o.attack_solver = AttackSolver::newton;
      const auto optimal_p = make_strategy<3>(Role::pursuer, "optimal");
      const auto optimal_e = make_strategy<3>(Role::evader, "optimal");
      const double j0 = payoff3(simulate(*t, s, k_speeds, *optimal_p, *optimal_e, o));
      CHECK(j0 == doctest::Approx(g.value).epsilon(slack));
      for (const Role deviator : {Role::pursuer, Role::evader}) {
        for (int k = 0; k < 12; ++k) {
          const Vec3 direction(normal(rng), normal(rng), normal(rng));
          const double a = angle(rng);
          if (k % k_sweep_stride != 0) continue;
          std::unique_ptr<Strategy3> d;
          if (k < 6) {
            const Vec3 goal = (deviator == Role::pursuer ? s.pursuer : s.evader) + 10.0 * direction.normalized();
            d = make_strategy<3>(deviator, "straight:" + std::to_string(goal.x()) + "," + std::to_string(goal.y()) + "," +
                                               std::to_string(goal.z()));
          } else {
            d = std::make_unique<Turned>(deviator, direction, a);
          }
          const SimulationResult3 r = simulate(*t, s, k_speeds, deviator == Role::pursuer ? *d : *optimal_p,
                                               deviator == Role::evader ? *d : *optimal_e, o);
          const double j = payoff3(r);
          CAPTURE(k);
          CAPTURE(to_string(r.outcome));
          CAPTURE(j);
          check_deviation(capture, deviator, r.outcome, j, g.value, slack);
        }
      }
    }
  }

  TEST_CASE("simulate in 3-D: straight runs are exact, and a capture radius or a point of the plane is an error") {
    const auto t = make_sphere_target({0, 0, 0}, 1);
    const GameState3 s{{0, -2, 0.5}, {3, 2, 1}};
    SimulationOptions o;
    o.dt = 1e-2;
    o.t_max = 50;
    // The evader runs straight at the centre: it arrives at the sphere, located exactly in the step.
    const SimulationResult3 r = simulate(*t, s, Speeds{1.0, 0.6}, *make_strategy<3>(Role::pursuer, "straight:0,-2,5"),
                                         *make_strategy<3>(Role::evader, "straight:0,0,0"), o);
    CHECK(r.outcome == Outcome::attack);
    CHECK(r.final_state.evader.norm() == doctest::Approx(1.0).epsilon(1e-12));
    CHECK(r.t_final == doctest::Approx((s.evader.norm() - 1.0) / 0.6).epsilon(1e-12));
    CHECK((r.final_state.evader.normalized() - s.evader.normalized()).norm() < 1e-12);
    o.capture_radius = 0.1;
    CHECK_THROWS_WITH_AS(simulate(*t, s, k_speeds, *make_strategy<3>(Role::pursuer, "optimal"),
                                  *make_strategy<3>(Role::evader, "optimal"), o),
                         doctest::Contains("2-D only"), Error);
    CHECK_THROWS_WITH_AS(make_strategy<3>(Role::evader, "straight:1,2"), doctest::Contains("use straight:X,Y,Z"), Error);
    CHECK_THROWS_WITH_AS(make_strategy(Role::evader, "straight:1,2,3"), doctest::Contains("use straight:X,Y"), Error);
  }
}
