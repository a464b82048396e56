#pragma once
/// \file
/// The dispersal curve for a fixed pursuer: the evader positions whose Apollonius centre has two or
/// more nearest points on the target (docs/math.md, "Dispersal curve for a fixed pursuer"). There
/// B and the value are exact but the capture point and the optimal headings are not unique.

#include <vector>

#include "tptdg/target.hpp"

namespace tptdg {

/// Open polylines, each along one branch. Empty for a convex target.
struct DispersalCurve {
  std::vector<std::vector<Vec2>> branches;
};

/// The part of the dispersal curve with evader positions in the box [lo, hi], from `points`
/// boundary samples in all (>= 16): each sample p with outward normal n stays the nearest point of
/// the centres p + t n up to a t* found by bisection (the exterior medial axis of the target),
/// and the evader with that centre is xE = (1 - gamma^2)(p + t* n) + gamma^2 xP. Needs
/// 0 < gamma < 1 and lo < hi; throws tptdg::Error otherwise. Each point is then set exactly
/// equidistant from p and the other nearest point; only near a branch's end at a focal point of
/// the boundary, where the two nearest points merge, is it less precise.
DispersalCurve dispersal_curve(const Target& target, const Vec2& pursuer, double gamma, const Vec2& lo,
                               const Vec2& hi, int points);

}  // namespace tptdg
