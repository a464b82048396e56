#pragma once
/// \file
/// The lens: the intersection of finitely many closed disks (an evader's dominance region against
/// a group of pursuers, docs/math.md "Teams"), with its boundary of arcs and corners and its exact
/// signed distance.

#include <optional>
#include <span>
#include <vector>

#include "tptdg/vec2.hpp"

namespace tptdg::team {

struct Disk {
  Vec2 center;
  double radius = 0.0;
};

/// One arc of the lens boundary: the points center + radius (cos a, sin a) of disk `disk` for a
/// from `from` to `to` (counter-clockwise, to - from <= 2 pi; a whole circle when equal to 2 pi).
/// `from_cut` is the disk whose circle meets this one at the arc's start (the corner there), or
/// -1 for a whole circle.
struct LensArc {
  int disk = 0;
  double from = 0.0, to = 0.0;
  int from_cut = -1, to_cut = -1;
};

/// A corner of the lens, where the arc of `before` ends and the arc of `after` begins
/// (counter-clockwise): the outward normals there span the cone from normal_before to
/// normal_after.
struct LensCorner {
  Vec2 point;
  int before = 0, after = 0;
  Vec2 normal_before, normal_after;
};

/// The intersection of the disks. Built in O(n k) for n disks of which k bound it: each disk is
/// cut against the arcs found so far. Disks that contain the others' intersection bound nothing
/// and are dropped; identical disks count once (the first).
class Lens {
 public:
  explicit Lens(std::span<const Disk> disks);

  /// No point (or a single point, disks only touching): then arcs() is empty.
  bool empty() const { return arcs_.empty(); }
  const std::vector<Disk>& disks() const { return disks_; }
  /// The boundary, in disk order (not along the boundary); disk indices into disks().
  const std::vector<LensArc>& arcs() const { return arcs_; }
  /// One entry per corner (the start of each arc that is not a whole circle).
  std::vector<LensCorner> corners() const;
  /// The indices (into disks()) of the disks that bound the lens, ascending.
  std::vector<int> bounding_disks() const;

  /// max over the disks of |x - c| - r: <= 0 exactly on the lens, and there equal to the signed
  /// distance; outside it is only a lower bound of the distance (the nearest point may be a corner).
  double disk_margin(const Vec2& x) const;
  /// The signed distance: the distance to the lens outside it, minus the distance to its
  /// boundary inside. Exact: outside, the nearest point of the nearest arc (radial projection or
  /// an end). Needs a lens that is not empty().
  double signed_distance(const Vec2& x) const;
  /// The nearest point of the lens to x (x itself inside).
  Vec2 nearest_point(const Vec2& x) const;

 private:
  std::vector<Disk> disks_;
  std::vector<LensArc> arcs_;
};

/// The angle a taken into [from, from + 2 pi).
double angle_from(double a, double from);

}  // namespace tptdg::team
