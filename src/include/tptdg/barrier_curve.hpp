#pragma once
/// \file
/// The barrier curve for a fixed pursuer: the evader positions with B = 0, from the closed form of
/// docs/math.md ("Barrier curve for a fixed pursuer: closed form").

#include <cmath>
#include <memory>
#include <vector>

#include "tptdg/target.hpp"

namespace tptdg {

/// The evader position on the barrier whose Apollonius centre projects onto boundary point p with
/// outward unit normal n:  d = (g^2 a + sqrt(g^4 a^2 + g^2 (1 - g^2) |p - xP|^2)) / (1 - g^2),
/// a = n . (p - xP),  xE = (1 - g^2)(p + d n) + g^2 xP,  with g = gamma, evaluated as
/// xP + (1 - g^2)(p - xP) + (1 - g^2) d n without cancellation. At gamma = 1 it is
/// xP + 2 max(a, 0) n: the mirror image of xP in the tangent line at p (docs/math.md, "Equal speeds").
/// The same in any dimension D: the barrier curve in 2-D, the barrier surface in 3-D.
template <int D>
inline Vec<D> barrier_point(const Vec<D>& p, const Vec<D>& n, const Vec<D>& pursuer, double gamma) {
  const double g2 = gamma * gamma, e = (1.0 - gamma) * (1.0 + gamma);
  const Vec<D> r = p - pursuer;
  const double a = n.dot(r), b2 = r.squaredNorm();
  const double q = std::sqrt(g2 * g2 * a * a + g2 * e * b2);
  // e d by the form of the root without cancellation: finite as e -> 0, where it tends to 2a
  // (a > 0) or 0 (a <= 0).
  const double ed = a >= 0.0 ? g2 * a + q : g2 * e * b2 / (q - g2 * a);
  return pursuer + e * r + ed * n;
}

/// The barrier curve as closed polylines (the last point joins the first). One loop for a convex
/// target; a non-convex target can give more.
struct BarrierCurve {
  std::vector<std::vector<Vec2>> loops;
  /// All points of all loops, in order.
  std::vector<Vec2> points() const;
};

/// `points` (>= 8) points in all, spaced at nearly equal arc length along the curve, each exactly
/// on B = 0. Every boundary point p (and every normal of a corner's normal cone) maps to one
/// curve point; for a non-convex target, only those p that are the global nearest point of their
/// Apollonius centre are kept (docs/math.md, "Where the paper is silent or wrong"), and the kept
/// pieces are joined where two parts of the target are equally near.
BarrierCurve barrier_curve(const Target& target, const Vec2& pursuer, double gamma, int points);

/// The curve B_l = 0 with a capture radius l >= 0 (docs/math.md, "Capture radius"): each boundary
/// point p with normal n maps to the evader position whose oval touches the target at p
/// (capture_barrier_point), sampled and resampled as above; l = 0 is the curve above. Boundary
/// points within l of the pursuer give no state. Throws tptdg::Error for a negative or
/// non-finite l.
BarrierCurve barrier_curve(const Target& target, const Vec2& pursuer, double gamma, int points, double capture_radius);

/// What a barrier curve of a target leaves for the next one of the same target (an animation's
/// next frame, the pursuer a little further on). A candidate point is dropped when its Apollonius
/// disk reaches into another part of the target, which a projection onto that part decides; a
/// point of that part found inside the disk decides it too, at the cost of one distance. The
/// points that rejected each candidate last time are tried first, and a projection is made only
/// when none of them lies inside the disk by a margin of the curve's tolerance: the curve is
/// the same, point for point, as without the warm start. Used with another target, it starts
/// afresh. Calls with one warm start are serialised.
class BarrierWarmStart {
 public:
  struct Store;  // private to barrier_curve.cpp
  BarrierWarmStart();
  ~BarrierWarmStart();
  BarrierWarmStart(const BarrierWarmStart&) = delete;
  BarrierWarmStart& operator=(const BarrierWarmStart&) = delete;

  /// Projections the curves with this warm start made, and those their witnesses spared.
  long projections() const;
  long spared() const;

 private:
  friend BarrierCurve barrier_curve(const Target&, const Vec2&, double, int, double, BarrierWarmStart&);
  std::unique_ptr<Store> store_;
};

/// barrier_curve(target, pursuer, gamma, points, capture_radius), the same points, sped up by
/// what the previous call with `warm` found.
BarrierCurve barrier_curve(const Target& target, const Vec2& pursuer, double gamma, int points, double capture_radius,
                           BarrierWarmStart& warm);

}  // namespace tptdg
