#include "tptdg/boundary.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tptdg {

void BoundaryCurve::build(std::vector<Corner> corners) {
  corners_ = std::move(corners);
  constexpr int m = k_reference_samples;
  std::vector<BoundarySample> even(m + 1);
  for (int j = 0; j < m; ++j) {
    const double s = static_cast<double>(j) / m;
    const BoundaryPoint b = at(s);
    even[j] = {s, b.point, b.normal};
  }
  even[m] = {1.0, even[0].point, even[0].normal};
  double even_length = 0.0;
  for (int j = 0; j < m; ++j) even_length += (even[j + 1].point - even[j].point).norm();
  // Equal steps of s are fine where the curve is gently curved; where it bends sharply between
  // two of them (the tip of a thin ellipse between two rays) each step is halved until the
  // normal's turn and the chord are bounded.
  const double max_chord = 4.0 * even_length / m;
  int budget = k_max_reference_samples - m;
  reference_.clear();
  reference_.reserve(m);
  for (int j = 0; j < m; ++j) {
    reference_.push_back(even[j]);
    refine(even[j], even[j + 1], max_chord, 0, budget);
  }
  std::sort(corners_.begin(), corners_.end(), [](const Corner& x, const Corner& y) { return x.s < y.s; });
  const int n = static_cast<int>(reference_.size());
  arc_.assign(n + 1, 0.0);
  double longest_chord = 0.0;
  for (int j = 0; j < n; ++j) {
    const double chord = (reference_[(j + 1) % n].point - reference_[j].point).norm();
    longest_chord = std::max(longest_chord, chord);
    arc_[j + 1] = arc_[j] + chord;
  }
  length_ = arc_[n];

  Vec2 lo = reference_[0].point, hi = lo;
  for (const auto& r : reference_) {
    lo = lo.cwiseMin(r.point);
    hi = hi.cwiseMax(r.point);
  }
  const Vec2 centre = 0.5 * (lo + hi);
  double radius = 0.0;
  for (const auto& r : reference_) radius = std::max(radius, (r.point - centre).norm());
  // Between reference points the curve strays at most about a chord from them.
  disk_ = {centre, radius + longest_chord};

  samples_ = sample(k_seed_samples);
  for (const auto& sample : samples_) {
    sample_xs_.push_back(sample.point.x());
    sample_ys_.push_back(sample.point.y());
  }
  for (const auto& sample : samples_) {
    const auto at = std::lower_bound(reference_.begin(), reference_.end(), sample.s,
                                     [](const BoundarySample& r, double s) { return r.s < s; });
    sample_reference_.push_back(static_cast<int>(at - reference_.begin()) % static_cast<int>(reference_.size()));
  }
  static_assert(k_seed_samples % k_seed_block == 0);
  for (int b = 0; b < k_seed_samples / k_seed_block; ++b) {
    const auto first = samples_.begin() + b * k_seed_block;
    Vec2 low = first->point, high = low;
    for (auto p = first; p != first + k_seed_block; ++p) {
      low = low.cwiseMin(p->point);
      high = high.cwiseMax(p->point);
    }
    const Vec2 middle = 0.5 * (low + high);
    double r = 0.0;
    for (auto p = first; p != first + k_seed_block; ++p) r = std::max(r, (p->point - middle).norm());
    // Widened past the rounding of r and of the distances a scan compares it with.
    blocks_.push_back({middle, r * (1.0 + 1e-12) + 1e-14 * disk_.second});
  }
}

double BoundaryCurve::distance_lower_bound(const Vec2& c) const {
  double d2 = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < sample_xs_.size(); ++i) {
    const double dx = sample_xs_[i] - c.x(), dy = sample_ys_[i] - c.y();
    d2 = std::min(d2, dx * dx + dy * dy);
  }
  // Samples are spaced evenly along the curve; the largest gap is a little over length / n.
  return std::sqrt(d2) - 1.05 * length_ / static_cast<double>(sample_xs_.size());
}

void BoundaryCurve::refine(const BoundarySample& a, const BoundarySample& b, double max_chord, int depth,
                           int& budget) {
  if (budget == 0 || corner_between(a.s, b.s)) return;
  const double turn = turn_angle(a.normal, b.normal);
  if (turn <= k_max_turn && (b.point - a.point).norm() <= max_chord) return;
  if (depth == k_max_depth) {
    // The points are ~1e-10 of the size apart: the turn between them is a cone at one point. (A
    // clockwise turn bends inward, where a cone would not be the set's normals: left as it is.)
    if (turn > k_max_turn && cross(a.normal, b.normal) > 0.0) corners_.push_back({a.s, a.point, a.normal, b.normal, true});
    return;
  }
  const double s = 0.5 * (a.s + b.s);
  const BoundaryPoint p = at(s);
  const BoundarySample mid{s, p.point, p.normal};
  --budget;
  refine(a, mid, max_chord, depth + 1, budget);
  reference_.push_back(mid);
  refine(mid, b, max_chord, depth + 1, budget);
}

// A corner turns the normal however short the step: its cone, not more points, covers the turn.
bool BoundaryCurve::corner_between(double s0, double s1) const {
  return std::any_of(corners_.begin(), corners_.end(), [&](const Corner& c) {
    return (c.s >= s0 && c.s <= s1) || (c.s + 1.0 >= s0 && c.s + 1.0 <= s1);
  });
}

double BoundaryCurve::parameter_at_length(double length) const {
  const int n = static_cast<int>(reference_.size());
  length -= std::floor(length / length_) * length_;
  const auto it = std::upper_bound(arc_.begin(), arc_.end(), length);
  const int j = std::clamp(static_cast<int>(it - arc_.begin()) - 1, 0, n - 1);
  const double span = arc_[j + 1] - arc_[j];
  const double f = span > 0.0 ? (length - arc_[j]) / span : 0.0;
  const double s0 = reference_[j].s, s1 = j + 1 < n ? reference_[j + 1].s : 1.0;
  return wrap_parameter(s0 + f * (s1 - s0));
}

std::vector<BoundarySample> BoundaryCurve::sample(int count) const {
  count = std::max(count, 3);
  std::vector<BoundarySample> out;
  out.reserve(count);
  for (int i = 0; i < count; ++i) {
    const double s = parameter_at_length(length_ * i / count);
    const BoundaryPoint b = at(s);
    out.push_back({s, b.point, b.normal});
  }
  return out;
}

}  // namespace tptdg
