#pragma once
// Nearest point of a boundary curve of a smooth target to a point outside it, and the support
// point of a curve in a direction: one search along the curve for both.

#include <vector>

#include "tptdg/boundary.hpp"
#include "tptdg/target.hpp"

namespace tptdg {

/// Which seed samples a search reads: the blocks that can matter (the default), or every one
/// (the reference the tests hold the default to: both give the same answer, bit for bit).
enum class SeedScan { blocks, every_sample };

/// The nearest point of `curve` (a boundary curve of `target`) to c, seeded from the curve's
/// samples, refined by Newton's method on the optimality system
///   h(z) = 0,  grad h(z) x (c - z) = 0
/// and, where Newton cannot certify its answer (near a singular boundary point), by golden
/// section on the curve parameter.
struct CurveProjection {
  Vec2 point;
  double distance = 0.0;
};
CurveProjection project_onto_curve(const Target& target, const BoundaryCurve& curve, const Vec2& c,
                                   SeedScan seed_scan = SeedScan::blocks);

/// The global nearest point of Omega to c, over all boundary curves of `target`.
Projection project_onto_boundary(const Target& target, const Vec2& c, SeedScan seed_scan = SeedScan::blocks);

/// Every point of Omega whose distance from c is within `tolerance` of dist(c, Omega), one per
/// local minimum of the distance along the boundary (c itself when inside): more than one where
/// c has several nearest points.
std::vector<Vec2> nearest_points_of_boundary(const Target& target, const Vec2& c, double tolerance,
                                             SeedScan seed_scan = SeedScan::blocks);

/// The point of `curve` furthest in the unit direction n (the largest n . z), found by the same
/// search as the projection with the objective -n . z.
Support support_of_curve(const Target& target, const BoundaryCurve& curve, const Vec2& n,
                         SeedScan seed_scan = SeedScan::blocks);

/// The support point of Omega in the unit direction n, over all boundary curves of `target`.
Support support_of_boundary(const Target& target, const Vec2& n, SeedScan seed_scan = SeedScan::blocks);

}  // namespace tptdg
