#pragma once
/// \file
/// The team's winning region for an evader of a given speed with the pursuers fixed
/// (docs/math.md, "Teams", "The winning region"): the evader positions x where the team barrier
/// B_all(x) of a hypothetical evader at x against all the pursuers is <= 0. Its boundary
/// B_all = 0 is traced by marching squares on a grid and every vertex refined on its grid edge.

#include <span>
#include <vector>

#include "tptdg/target.hpp"
#include "tptdg/team/team_barrier.hpp"

namespace tptdg::team {

/// B_all of an evader of `speed` at `x` against all `pursuers` (speed below every pursuer's).
/// At a pursuer's own position, where the lens shrinks to that point, its limit: the distance
/// from the point to Omega.
double team_barrier_at(const Target& target, std::span<const Player> pursuers, const Vec2& x, double speed);

/// A piece of the boundary B_all = 0 inside the box: a closed loop, or an open curve whose ends
/// lie on the box's edges.
struct RegionCurve {
  std::vector<Vec2> points;
  bool closed = false;
};

struct WinningRegion {
  std::vector<RegionCurve> curves;
  double evader_speed = 0.0;
};

/// Vertices are refined until |B_all| <= this (or to the last bit of the grid edge).
inline constexpr double k_region_tolerance = 1e-9;

/// The boundary of {x : B_all(x) <= 0} in the box [lo, hi], from a grid of `nodes` nodes along
/// its longer side (at least 3; the shorter side in proportion): each grid cell whose corners
/// differ in sign contributes segments between its edges (a saddle is decided by the cell's
/// centre), and each segment end, on a grid edge between nodes of opposite signs, is found by
/// the Illinois variant of regula falsi to |B_all| <= k_region_tolerance (B_all is continuous).
/// Deterministic: the curves come in grid order. Throws tptdg::Error for an empty box, fewer
/// than 3 nodes, or a speed that is not below every pursuer's.
WinningRegion team_winning_region(const Target& target, std::span<const Player> pursuers, double evader_speed,
                                  const Vec2& lo, const Vec2& hi, int nodes);

}  // namespace tptdg::team
