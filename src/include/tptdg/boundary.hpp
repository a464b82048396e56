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
  /// Not a corner of the set but a smooth point of infinite curvature (the axis points of
  /// |x|^1.1 + |y|^1.1 = 1), where the normal still turns by more than k_max_turn between
  /// boundary points 2^-k_max_depth of a sampling step apart: treated as a corner whose cone is
  /// that turn, and not reported as one.
  bool sharp_bend = false;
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
  /// A disk holding the seed samples k_seed_block * b to k_seed_block * (b + 1) - 1, for each
  /// block b: a scan skips the blocks whose disk lies too far to hold a sample that matters.
  struct SampleBlock {
    Vec2 centre;
    double radius = 0.0;
  };
  const std::vector<SampleBlock>& sample_blocks() const { return blocks_; }
  /// For each seed sample, the index of the first reference point at or after it.
  const std::vector<int>& sample_reference() const { return sample_reference_; }
  /// Points where the normal jumps (or turns faster than sampling can follow), ascending in s.
  const std::vector<Corner>& corners() const { return corners_; }
  /// Length of the curve (from the samples), in length units.
  double length() const { return length_; }

  /// Points ascending in s: k_reference_samples at equal steps of s, and more in between where
  /// the curve bends sharply, so that between neighbours the outward normal turns by at most
  /// k_max_turn and the chord is at most 4 / k_reference_samples of the length (docs/math.md,
  /// "Boundary sampling"); an interval holding a corner is left to the corner's cone, and one
  /// still turning more after k_max_depth halvings becomes a sharp-bend corner. With the arc
  /// length from s = 0 to each.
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
  static constexpr int k_seed_block = 8;
  static constexpr int k_reference_samples = 1024;
  static constexpr double k_max_turn = 0.05;  // radians, about 3 degrees
  static constexpr int k_max_depth = 24;      // halvings of one 1 / k_reference_samples step
  static constexpr int k_max_reference_samples = 16 * k_reference_samples;  // memory bound

 protected:
  /// Fills the tables from at(); called once, at the end of a subclass constructor.
  void build(std::vector<Corner> corners);

  bool convex_ = true;

 private:
  // Appends to reference_ the points strictly between a and b (b.s may be 1: s = 0 again).
  void refine(const BoundarySample& a, const BoundarySample& b, double max_chord, int depth, int& budget);
  bool corner_between(double s0, double s1) const;

  std::vector<BoundarySample> reference_;
  std::vector<double> arc_;  // reference_.size() + 1 entries, the last is length()
  std::vector<BoundarySample> samples_;
  std::vector<double> sample_xs_, sample_ys_;
  std::vector<SampleBlock> blocks_;
  std::vector<int> sample_reference_;
  std::vector<Corner> corners_;
  std::pair<Vec2, double> disk_;
  double length_ = 0.0;
};

/// s taken into [0, 1).
inline double wrap_parameter(double s) {
  s -= std::floor(s);
  return s >= 1.0 ? 0.0 : s;
}

/// The angle between two directions, in [0, pi].
inline double turn_angle(const Vec2& a, const Vec2& b) { return std::atan2(std::abs(cross(a, b)), a.dot(b)); }

}  // namespace tptdg
