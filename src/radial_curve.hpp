#pragma once
// A boundary curve found along rays from an interior point: p(s) = o + r(theta) (cos, sin) with
// theta = 2 pi s and r(theta) the first root of h(o + r u) = 0. Exact for any star-shaped part,
// so for every convex one.

#include <optional>

#include "ray_crossing.hpp"
#include "tptdg/boundary.hpp"

namespace tptdg {

class Target;

class RadialCurve final : public BoundaryCurve {
 public:
  /// Traces the boundary around `origin` (h(origin) < 0). `typical_radius` sets the first search
  /// step; the rays' march spends `budget`. Throws tptdg::Error if some ray never leaves the set
  /// within k_max_radius, or the budget runs out.
  RadialCurve(const Target& target, const Vec2& origin, double typical_radius, RayStepBudget& budget);

  BoundaryPoint at(double s) const override;
  const Vec2& origin() const { return origin_; }
  /// Records what the target's curvature check found.
  void set_convex(bool convex) { convex_ = convex; }
  /// True when q lies inside this part, within `tolerance` (relative) of its boundary: exact
  /// for a convex part (reference bounds, then the crossing of q's ray where they do not decide).
  bool contains(const Vec2& q, double tolerance) const;

  static constexpr double k_max_radius = 1e7;

 private:
  // The crossing of the ray at s; *gradient receives grad h at the last Newton iterate.
  double crossing_near(double s, Vec2* gradient) const;
  double refine(const Vec2& u, double lo, double hi, double guess, Vec2* gradient) const;
  double interpolated_radius(double s) const;
  std::vector<Corner> find_corners() const;
  std::vector<Corner> find_kinks(const std::vector<Corner>& singular) const;

  const Target& target_;
  Vec2 origin_;
  double typical_radius_;
  std::vector<double> radii_;  // at theta = 2 pi j / k_reference_samples, for hints
  std::vector<std::size_t> step_start_;  // index in reference() of s = j / k_reference_samples
};

}  // namespace tptdg
