#pragma once
// A team scenario played out for figures and animations: the team solved at the start, its
// winning region for an evader of a given speed, and the team play (src/team), whose rows every
// figure, frame and path is drawn from.

#include <memory>
#include <optional>
#include <vector>

#include "tptdg/scenario.hpp"
#include "tptdg/team/lens.hpp"
#include "tptdg/team/team_simulate.hpp"
#include "tptdg/team/winning_region.hpp"

namespace tptdg::figures {

/// What a team figure needs beyond the scenario: the assignment's largest group and the speed of
/// the evader whose winning region is drawn (unset: the fastest evader's).
struct TeamFigureOptions {
  int max_group = 2;
  std::optional<double> region_speed;
};

struct TeamGamePlay {
  std::shared_ptr<const Target> target;
  team::TeamGame game;
  int max_group = 2;
  std::vector<std::string> evader_strategies;  ///< one per evader
  double dt = 0.0;                             ///< the play's time step
  team::TeamSolution solution;  ///< at t = 0
  team::TeamPlay result;        ///< the play's outcome per evader
  double region_speed = 0.0;    ///< the evader speed of the winning region drawn
  /// The positions, pursuers then evaders, at the recorded times (thinned: a row is kept when
  /// some player moved k_team_path_spacing of the scene's size since the last kept row; the
  /// first and last rows always). A captured evader stays at its final point.
  std::vector<double> times;
  std::vector<std::vector<Vec2>> rows;
  std::string title;
};

/// Fraction of the scene's size (the target's size or the players' spread, the larger) between
/// the points kept of the team's paths: 0.5 px on a 500-px-wide figure of a scene its size.
inline constexpr double k_team_path_spacing = 1e-3;

/// Nodes of the winning region's grid along its longer side (docs/math.md, "The winning region").
inline constexpr int k_region_nodes = 129;

/// Validates (tptdg::Error: the team game, the options, a region speed not below every pursuer's),
/// solves at the start and plays the game (team pursuers play parallel navigation, evaders their
/// scenario strategies, reassignment after captures).
TeamGamePlay play_team(const Scenario& scenario, std::shared_ptr<const Target> target, const TeamFigureOptions& options);

/// The players' positions at time t (interpolated between rows; clamped to the play).
std::vector<Vec2> team_positions_at(const TeamGamePlay& play, double t);

/// Player k's path (pursuers 0..np-1, then evaders) over [from, to]: the rows inside and the
/// interpolated ends; an evader's path stops at its final point.
std::vector<Vec2> team_path(const TeamGamePlay& play, std::size_t k, double from, double to);

/// Evader j's lens at the given positions against the pursuers `group` (indices; empty: all).
team::Lens evader_lens(const team::TeamGame& game, const std::vector<Vec2>& positions, int j,
                       const std::vector<int>& group);

/// Points round a non-empty lens, counter-clockwise, at most `step` radians apart on each arc.
std::vector<Vec2> lens_outline(const team::Lens& lens, double step = 0.02);

}  // namespace tptdg::figures
