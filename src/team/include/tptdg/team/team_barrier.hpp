#pragma once
/// \file
/// The team barrier B_S,j = min over Omega of sd_L, L the lens of evader j against the pursuers
/// of S (docs/math.md, "Teams"): S stops j iff B_S,j > 0. For one pursuer it is the paper's B.

#include <optional>
#include <span>
#include <string>

#include "tptdg/target.hpp"
#include "tptdg/team/lens.hpp"

namespace tptdg::team {

/// A player of a team game: a name for messages and output, a start and a top speed.
struct Player {
  std::string name;
  Vec2 position = Vec2::Zero();
  double speed = 0.0;
};

/// The Apollonius disk of `evader` against `pursuer`: the points the evader reaches first
/// (needs the evader strictly slower and the players apart).
Disk apollonius_disk(const Player& pursuer, const Player& evader);

/// How the team barrier was found.
enum class TeamBarrierMethod {
  pairwise,    ///< the largest pairwise B already attains it (one pursuer, or one disk decides)
  separation,  ///< L and Omega are apart: the distance between them, certified by nearest points
  bisection,   ///< L meets Omega: bisection on the depth t, testing whether L shrunk by t meets Omega
};

struct TeamBarrier {
  double value = 0.0;             ///< B_S,j
  Vec2 point = Vec2::Zero();      ///< a point of Omega where sd_L attains it (to the bisection's tolerance)
  TeamBarrierMethod method = TeamBarrierMethod::pairwise;
};

/// B_S,j for the pursuers `group` against `evader`. Exact (to rounding) for a convex target;
/// for a non-convex one the separation certificate uses the global projection but the lens may
/// meet a far part of Omega it does not see (docs/math.md).
TeamBarrier team_barrier(const Target& target, std::span<const Player> group, const Player& evader);

/// The same when only a positive value matters (the assignment's candidate groups): nullopt when
/// B_S,j <= 0, without the bisection.
std::optional<TeamBarrier> positive_team_barrier(const Target& target, std::span<const Player> group,
                                                 const Player& evader);

}  // namespace tptdg::team
