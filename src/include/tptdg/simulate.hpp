#pragma once
/// \file
/// Simulation of the game in R^D (D = 2 or 3, one code) under feedback strategies: fixed steps
/// with controls held constant over each step (so the motion is integrated exactly), terminal
/// events located inside a step: capture from the closest approach, arrival by the target's
/// projection on a convex target (exact for a part of any thinness), by sampling h with
/// golden-section refinement otherwise (docs/math.md, "Simulation").

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "tptdg/strategy.hpp"

namespace tptdg {

enum class Outcome { capture, attack, timeout };
const char* to_string(Outcome o);

/// Simulation settings; times in the game's time unit.
struct SimulationOptions {
  double dt = 1e-3;                      ///< step; > 0
  double t_max = 100.0;                  ///< give up (outcome timeout) at this time; > 0
  /// Capture when |xP - xE| <= this; unset: 1e-3 times the initial distance, a stand-in for point
  /// capture (the strategies and B are then those of point capture).
  std::optional<double> capture_radius;
  AttackSolver attack_solver = AttackSolver::newton;  ///< for the optimal strategies' attack points
};

/// Throws tptdg::Error unless dt and t_max are finite and positive and the capture radius (if
/// set) is finite and >= 0.
void validate(const SimulationOptions& options);

/// One row of the trajectory, in R^D.
template <int D>
struct TrajectorySampleOf {
  double t = 0.0;
  GameStateOf<D> state;
  double barrier = 0.0;  ///< B at this state
  /// The controls (|u| <= 1, fractions of top speed) held from this sample to the next; zero at
  /// the last sample.
  Vec<D> u_pursuer = Vec<D>::Zero(), u_evader = Vec<D>::Zero();
};
using TrajectorySample = TrajectorySampleOf<2>;
using TrajectorySample3 = TrajectorySampleOf<3>;

template <int D>
struct SimulationResultOf {
  Outcome outcome = Outcome::timeout;
  double t_final = 0.0;
  std::optional<double> t_switch;  ///< first time B changes sign, if it does
  GameStateOf<D> final_state;
  double capture_radius = 0.0;     ///< the radius used
  std::int64_t steps = 0;          ///< steps taken; the trajectory has steps + 1 samples
  std::vector<TrajectorySampleOf<D>> trajectory;  ///< every step, and the terminal event
};
using SimulationResult = SimulationResultOf<2>;
using SimulationResult3 = SimulationResultOf<3>;

/// Receives each trajectory sample as soon as it is computed, in time order.
template <int D>
using TrajectorySinkOf = std::function<void(const TrajectorySampleOf<D>&)>;
using TrajectorySink = TrajectorySinkOf<2>;
using TrajectorySink3 = TrajectorySinkOf<3>;

/// Everything simulate() checks before its first step, so that a caller can fail before it
/// writes anything: speeds, state and options (validate()), and a set capture radius, which must
/// not cover the evader at the start (2-D) and must be 0 in 3-D (the game with a capture radius
/// is 2-D only). Throws tptdg::Error.
template <int D>
void validate_simulation(const GameStateOf<D>& start, const Speeds& speeds, const SimulationOptions& options);
extern template void validate_simulation<2>(const GameStateOf<2>&, const Speeds&, const SimulationOptions&);
extern template void validate_simulation<3>(const GameStateOf<3>&, const Speeds&, const SimulationOptions&);

/// Runs the game from `start` until capture (|xP - xE| <= capture radius, with xE outside the
/// target), attack (h(xE) <= 0) or t_max. An evader starting inside the target is an attack at
/// t = 0. Validates as validate_simulation() (tptdg::Error). A set capture radius is the game's:
/// B is B_l and the optimal strategies play the game with it (docs/math.md, "Capture radius").
SimulationResult simulate(const Target& target, const GameState& start, const Speeds& speeds,
                          const Strategy& pursuer, const Strategy& evader,
                          const SimulationOptions& options);

/// The same game, each sample handed to `sink` instead of kept (result.trajectory stays empty):
/// memory that does not grow with the number of steps.
SimulationResult simulate(const Target& target, const GameState& start, const Speeds& speeds,
                          const Strategy& pursuer, const Strategy& evader,
                          const SimulationOptions& options, const TrajectorySink& sink);

/// The game in 3-D, from the same code (docs/math.md, "The game in R^n"): the same strategies,
/// events and options; point capture only (the default radius stands in for it).
SimulationResult3 simulate(const TargetSet<3>& target, const GameState3& start, const Speeds& speeds,
                           const Strategy3& pursuer, const Strategy3& evader,
                           const SimulationOptions& options);
SimulationResult3 simulate(const TargetSet<3>& target, const GameState3& start, const Speeds& speeds,
                           const Strategy3& pursuer, const Strategy3& evader,
                           const SimulationOptions& options, const TrajectorySink3& sink);

}  // namespace tptdg
