#include "game_play.hpp"

#include <algorithm>

#include "tptdg/capture_radius.hpp"
#include "tptdg/error.hpp"
#include "tptdg/thinned_trajectory.hpp"

namespace tptdg::figures {

GamePlay play(const Scenario& scenario) { return play(scenario, scenario.target->build()); }

GamePlay play(const Scenario& scenario, std::shared_ptr<const Target> target) {
  scenario.require_complete();
  GamePlay g;
  g.target = std::move(target);
  g.start = scenario.state();
  g.speeds = scenario.speeds();
  // The figures draw the Apollonius circle, the dominance disk and the capture value, none of
  // which exists at equal speeds (docs/math.md, "Equal speeds").
  if (g.speeds.gamma() == 1.0) {
    throw Error("equal speeds (gamma = vE/vP = 1): figures, animations and reports draw the Apollonius circle, "
                "which is then the perpendicular bisector; use solve, barrier or simulate, or a slower evader");
  }
  g.title = scenario.title;
  g.pursuer_strategy = scenario.pursuer.strategy;
  g.evader_strategy = scenario.evader.strategy;
  const auto pursuer = make_strategy(Role::pursuer, g.pursuer_strategy);
  const auto evader = make_strategy(Role::evader, g.evader_strategy);
  // A capture radius that is set is the game's (docs/math.md, "Capture radius"): the solution,
  // the barrier B_l = 0 and the oval use it; unset, the game is point capture.
  const double radius = scenario.simulation.capture_radius.value_or(0.0);
  g.solution = solve_game(*g.target, g.start, g.speeds,
                          {scenario.attack_solver.value_or(AttackSolver::ipopt), true, radius});
  g.barrier = barrier_curve(*g.target, g.start.pursuer, g.speeds.gamma(), k_figure_barrier_points, radius);
  SimulationOptions options = scenario.simulation;
  options.attack_solver = AttackSolver::newton;
  g.dt = options.dt;
  ThinnedTrajectory thinned(k_trajectory_tolerance *
                            std::max(g.target->size(), (g.start.evader - g.start.pursuer).norm()));
  g.simulation = simulate(*g.target, g.start, g.speeds, *pursuer, *evader, options,
                          [&](const TrajectorySample& s) { thinned.add(s); });
  g.simulation.trajectory = thinned.take();
  return g;
}

std::vector<Vec2> dominance_oval_points(const GameSolution& solution, const GameState& state) {
  return dominance_oval(state.pursuer, state.evader, solution.gamma, solution.capture_radius, 720);
}

SolveOptions later_solve_options(const GamePlay& g, const GameState& now) {
  const double l = g.solution.capture_radius;
  return {AttackSolver::newton, false, (now.evader - now.pursuer).norm() > l ? l : 0.0};
}

template <int D>
GameStateOf<D> state_at(const SimulationResultOf<D>& simulation, double t) {
  const auto& rows = simulation.trajectory;
  if (t <= rows.front().t) return rows.front().state;
  if (t >= rows.back().t) return rows.back().state;
  const auto it = std::upper_bound(rows.begin(), rows.end(), t,
                                   [](double v, const TrajectorySampleOf<D>& s) { return v < s.t; });
  const TrajectorySampleOf<D>& b = *it;
  const TrajectorySampleOf<D>& a = *(it - 1);
  const double f = (t - a.t) / (b.t - a.t);
  return {a.state.pursuer + f * (b.state.pursuer - a.state.pursuer),
          a.state.evader + f * (b.state.evader - a.state.evader)};
}

template GameStateOf<2> state_at<2>(const SimulationResultOf<2>&, double);
template GameStateOf<3> state_at<3>(const SimulationResultOf<3>&, double);

}  // namespace tptdg::figures
