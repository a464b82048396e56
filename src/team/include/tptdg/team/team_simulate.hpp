#pragma once
/// \file
/// The team game played (docs/math.md, "Teams", "Team play"): pursuers in a group keep their
/// evader inside the group's lens by parallel navigation, free pursuers chase the nearest evader;
/// evaders play `optimal` or `straight:X,Y`; a captured evader leaves the game.

#include <functional>
#include <span>
#include <string>
#include <vector>

#include "tptdg/simulate.hpp"
#include "tptdg/team/team_game.hpp"

namespace tptdg::team {

/// When the assignment is recomputed: after every capture (over the evaders still in the game,
/// which keeps the guarantee: the groups before still stop theirs), or only at the start.
enum class Reassign { events, never };
/// Parses "events" or "never"; throws tptdg::Error naming the choices otherwise.
Reassign parse_reassign(const std::string& name);

struct TeamSimulationOptions {
  SimulationOptions simulation;  ///< dt, t_max, capture radius (unset: 1e-3 x the smallest start distance)
  TeamOptions team;              ///< the assignment's max group
  Reassign reassign = Reassign::events;
  /// One per evader (empty: all optimal): "optimal" runs straight to the deepest point of
  /// L_all ∩ Omega when that is non-empty (and keeps to it), else plays the two-player optimal
  /// strategy against its strongest threat (the pursuer with the largest pairwise B);
  /// "straight:X,Y" runs to a fixed point.
  std::vector<std::string> evader_strategies;
};

enum class TeamOutcome { captured, attack, timeout };
const char* to_string(TeamOutcome o);

struct TeamEvaderResult {
  TeamOutcome outcome = TeamOutcome::timeout;
  double t = 0.0;
  std::vector<int> by;  ///< the capturing pursuer (captured only)
  Vec2 final = Vec2::Zero();
};

struct TeamPlay {
  std::vector<TeamEvaderResult> evaders;
  std::vector<Vec2> pursuers_final;
  double t_final = 0.0;
  double capture_radius = 0.0;
  std::vector<Group> initial_assignment;
};

/// The state at each step, before the move: time, positions, which evaders are in the game and
/// the assignment in force (indices into the game's players).
struct TeamStep {
  double t = 0.0;
  std::span<const Vec2> pursuers, evaders;
  const std::vector<bool>& active;
  const std::vector<Group>& assignment;
};

/// The options a team scenario plays with: its simulation settings and evader strategies (max group
/// 2, reassignment after events). Throws tptdg::Error for a pursuer whose strategy is not
/// `optimal` (team pursuers play parallel navigation in their group).
TeamSimulationOptions team_simulation_options_of(const Scenario& scenario);

/// Throws tptdg::Error for a bad game or options (validate_team_options, the simulation options,
/// the evader strategies): everything simulate_team checks before its first step.
void validate_team_simulation(const TeamGame& game, const TeamSimulationOptions& options);

/// Plays the game from its start with Euler steps of dt (each step: evaders choose headings,
/// pursuers in a group match their evader's velocity across the line of sight, so the line of
/// sight keeps its direction; capture is detected within the step). Calls `on_step` at every
/// step and at the end. Validates the game and the options (tptdg::Error).
TeamPlay simulate_team(const Target& target, const TeamGame& game, const TeamSimulationOptions& options,
                       const std::function<void(const TeamStep&)>& on_step = {});

}  // namespace tptdg::team
