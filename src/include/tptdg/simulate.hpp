#pragma once
/// \file
/// Simulation of the game under feedback strategies: fixed steps with controls held constant over
/// each step (so the motion is integrated exactly), terminal events located inside a step: capture
/// from the closest approach, arrival by the target's projection on a convex target (exact for a
/// part of any thinness), by sampling h with golden-section refinement otherwise
/// (docs/math.md, "Simulation").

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

/// One row of the trajectory.
struct TrajectorySample {
  double t = 0.0;
  GameState state;
  double barrier = 0.0;  ///< B at this state
  /// The controls (|u| <= 1, fractions of top speed) held from this sample to the next; zero at
  /// the last sample.
  Vec2 u_pursuer = Vec2::Zero(), u_evader = Vec2::Zero();
};

struct SimulationResult {
  Outcome outcome = Outcome::timeout;
  double t_final = 0.0;
  std::optional<double> t_switch;  ///< first time B changes sign, if it does
  GameState final_state;
  double capture_radius = 0.0;     ///< the radius used
  std::int64_t steps = 0;          ///< steps taken; the trajectory has steps + 1 samples
  std::vector<TrajectorySample> trajectory;  ///< every step, and the terminal event
};

/// Receives each trajectory sample as soon as it is computed, in time order.
using TrajectorySink = std::function<void(const TrajectorySample&)>;

/// Runs the game from `start` until capture (|xP - xE| <= capture radius, with xE outside the
/// target), attack (h(xE) <= 0) or t_max. An evader starting inside the target is an attack at
/// t = 0. Validates speeds, state and options (tptdg::Error; a set capture radius must not cover
/// the evader at the start). A set capture radius is the game's: B is B_l and the optimal
/// strategies play the game with it (docs/math.md, "Capture radius").
SimulationResult simulate(const Target& target, const GameState& start, const Speeds& speeds,
                          const Strategy& pursuer, const Strategy& evader,
                          const SimulationOptions& options);

/// The same game, each sample handed to `sink` instead of kept (result.trajectory stays empty):
/// memory that does not grow with the number of steps.
SimulationResult simulate(const Target& target, const GameState& start, const Speeds& speeds,
                          const Strategy& pursuer, const Strategy& evader,
                          const SimulationOptions& options, const TrajectorySink& sink);

}  // namespace tptdg
