#pragma once
/// \file
/// The boundary of a target as closed parametrised curves with outward normals.

#include <vector>

#include "tptdg/vec2.hpp"

namespace tptdg {

/// A point on the boundary with its outward unit normal.
struct BoundaryPoint {
  Vec2 point;
  Vec2 normal;
};

/// A boundary point at a known curve parameter.
struct BoundarySample {
  double s = 0.0;
  Vec2 point;
  Vec2 normal;
};

/// A point where the boundary is not smooth (grad h = 0 there): the outward normal jumps from
/// `normal_before` to `normal_after` as s increases, and every direction between them (turning
/// counter-clockwise) is an outward normal of the set at `point`.
struct Corner {
  double s = 0.0;
  Vec2 point;
  Vec2 normal_before;
  Vec2 normal_after;
};

/// One closed boundary curve, counter-clockwise, parametrised by s in [0, 1) (periodic).
/// Immutable once built and safe to share between threads.
class BoundaryCurve {
 public:
  virtual ~BoundaryCurve() = default;

  /// The boundary point at parameter s (any real; taken modulo 1), exact to rounding.
  virtual BoundaryPoint at(double s) const = 0;

  /// About k_seed_samples points at nearly equal arc length, ascending in s.
  const std::vector<BoundarySample>& samples() const { return samples_; }
  /// The coordinates of samples() as two arrays, for fast nearest-sample scans.
  const std::vector<double>& sample_xs() const { return sample_xs_; }
  const std::vector<double>& sample_ys() const { return sample_ys_; }
  /// Points where the normal jumps, ascending in s.
  const std::vector<Corner>& corners() const { return corners_; }
  /// Length of the curve (from the samples), in length units.
  double length() const { return length_; }

  /// k_reference_samples points at equal steps of s, with the arc length from s = 0 to each.
  const std::vector<BoundarySample>& reference() const { return reference_; }
  const std::vector<double>& reference_arc_length() const { return arc_; }
  /// False if the curve bends inward somewhere (then the part it bounds is not convex).
  bool convex() const { return convex_; }
  /// A disk holding the whole curve: {centre, radius}.
  const std::pair<Vec2, double>& bounding_disk() const { return disk_; }

  /// A lower bound on the distance from c to the curve: the nearest seed sample's distance less
  /// the arc length between samples (every curve point is that close to some sample).
  double distance_lower_bound(const Vec2& c) const;

  /// `count` points at nearly equal arc length (count >= 3), ascending in s.
  std::vector<BoundarySample> sample(int count) const;
  /// The parameter at arc length `length` from s = 0 (interpolated in the reference table).
  double parameter_at_length(double length) const;

  static constexpr int k_seed_samples = 128;
  static constexpr int k_reference_samples = 1024;

 protected:
  /// Fills the tables from at(); called once, at the end of a subclass constructor.
  void build(std::vector<Corner> corners);

  bool convex_ = true;

 private:
  std::vector<BoundarySample> reference_;
  std::vector<double> arc_;  // k_reference_samples + 1 entries, the last is length()
  std::vector<BoundarySample> samples_;
  std::vector<double> sample_xs_, sample_ys_;
  std::vector<Corner> corners_;
  std::pair<Vec2, double> disk_;
  double length_ = 0.0;
};

/// s taken into [0, 1).
inline double wrap_parameter(double s) {
  s -= std::floor(s);
  return s >= 1.0 ? 0.0 : s;
}

}  // namespace tptdg
