#pragma once
/// \file
/// The game of kind of a team of pursuers against a team of evaders (docs/math.md, "Teams"):
/// pairwise and team barriers, and the assignment of pursuer groups that stops the most evaders.

#include <string>
#include <vector>

#include "tptdg/scenario.hpp"
#include "tptdg/target.hpp"
#include "tptdg/team/assignment.hpp"
#include "tptdg/team/team_barrier.hpp"

namespace tptdg::team {

struct TeamGame {
  std::vector<Player> pursuers, evaders;
};

/// The players of a team scenario (Scenario::pursuers and evaders, each with its position and
/// speed: Scenario::require_complete_team() first).
TeamGame team_game_of(const Scenario& scenario);

/// Throws tptdg::Error naming the problem: an empty side, a non-finite or non-positive speed, a
/// non-finite position, two players at the same point, an evader not strictly slower than some
/// pursuer (naming the pair), two players with the same name.
void validate_team_game(const TeamGame& game);

/// Groups of at most `max_group` pursuers (>= 1, else tptdg::Error).
struct TeamOptions {
  int max_group = 2;
};

struct TeamSolution {
  /// [i][j]: pursuer i alone against evader j, the paper's B.
  std::vector<std::vector<double>> pairwise_barrier;
  /// [j]: evader j against all the pursuers, B_all,j.
  std::vector<double> team_barrier;
  /// Disjoint groups, at most one per evader, by evader (assign()).
  std::vector<Group> assignment;
  /// The evaders no group stops, ascending.
  std::vector<int> free_evaders;
  std::vector<std::string> warnings;
  int guaranteed_captures() const { return static_cast<int>(assignment.size()); }
};

/// validate_team_game, and a max_group that is at least 1 and leaves at most
/// k_max_candidate_groups sets to examine (tptdg::Error otherwise).
void validate_team_options(const TeamGame& game, const TeamOptions& options);

/// Validates the game and the options, then solves it. The candidate groups are every set of at most max_group
/// pursuers (in lexicographic order of their indices) with B_S,j > 0; more than
/// k_max_candidate_groups sets to examine is a tptdg::Error (use a smaller max_group).
TeamSolution solve_team(const Target& target, const TeamGame& game, const TeamOptions& options = {});

inline constexpr long k_max_candidate_groups = 2'000'000;

}  // namespace tptdg::team
