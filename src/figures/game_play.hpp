#pragma once
// A scenario played out: the game solved at the start, the barrier curve for the pursuer's start,
// and the simulated trajectories. What every figure, frame and report of a scenario shows.

#include <memory>

#include "tptdg/barrier_curve.hpp"
#include "tptdg/scenario.hpp"

namespace tptdg::figures {

struct GamePlay {
  std::shared_ptr<const Target> target;
  GameState start;
  Speeds speeds;
  std::string pursuer_strategy, evader_strategy;
  GameSolution solution;        ///< at t = 0
  BarrierCurve barrier;         ///< for the pursuer fixed at its start
  SimulationResult simulation;  ///< under the scenario's strategies; the trajectory thinned
  double dt = 0.0;              ///< the simulation's time step
  std::string title;            ///< the scenario's title, may be empty
};

/// Points on the barrier curve drawn in figures.
inline constexpr int k_figure_barrier_points = 800;
/// Boundary samples whose medial points make the dispersal curve drawn in figures.
inline constexpr int k_figure_dispersal_points = 1600;

/// The trajectory figures keep is thinned (ThinnedTrajectory) to within this fraction of the
/// scene's size (the larger of the target's size and the players' distance): 0.02 px on a
/// 2000-px-wide figure of a scene four sizes across, so a 10^6-step game draws as it would whole.
inline constexpr double k_trajectory_tolerance = 1e-5;

/// Builds the target, solves at the start, traces the barrier curve and simulates. The attack
/// point at the start comes from Ipopt (the solver of record) unless the scenario asks for
/// another solver; the simulation's per-step feedback uses the Newton path. Throws tptdg::Error,
/// also at equal speeds (gamma = 1: there is no Apollonius circle to draw).
GamePlay play(const Scenario& scenario);

/// The same with a target already built (so several panels can share one).
GamePlay play(const Scenario& scenario, std::shared_ptr<const Target> target);

/// The boundary of the evader's region with the solution's capture radius l > 0, the oval
/// |z - xE| <= gamma (|z - xP| - l) at `state` (docs/math.md, "Capture radius"): 720 points at
/// equal angles about the evader, drawn in place of the Apollonius circle.
std::vector<Vec2> dominance_oval_points(const GameSolution& solution, const GameState& state);

/// How to solve at a later state of the play (frames): the newton attack path, no dispersal
/// search, the game's capture radius while the players are farther apart than it (the captured
/// end is drawn as point capture).
SolveOptions later_solve_options(const GamePlay& g, const GameState& now);

/// The state at time t of the simulation (interpolated between recorded steps; clamped), in
/// the plane or in space.
template <int D>
GameStateOf<D> state_at(const SimulationResultOf<D>& simulation, double t);
extern template GameStateOf<2> state_at<2>(const SimulationResultOf<2>&, double);
extern template GameStateOf<3> state_at<3>(const SimulationResultOf<3>&, double);

}  // namespace tptdg::figures
