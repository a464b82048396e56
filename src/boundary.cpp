#include "tptdg/boundary.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tptdg {

void BoundaryCurve::build(std::vector<Corner> corners) {
  corners_ = std::move(corners);
  constexpr int m = k_reference_samples;
  reference_.resize(m);
  for (int j = 0; j < m; ++j) {
    const double s = static_cast<double>(j) / m;
    const BoundaryPoint b = at(s);
    reference_[j] = {s, b.point, b.normal};
  }
  arc_.assign(m + 1, 0.0);
  double max_chord = 0.0;
  for (int j = 0; j < m; ++j) {
    const double chord = (reference_[(j + 1) % m].point - reference_[j].point).norm();
    max_chord = std::max(max_chord, chord);
    arc_[j + 1] = arc_[j] + chord;
  }
  length_ = arc_[m];

  Vec2 lo = reference_[0].point, hi = lo;
  for (const auto& r : reference_) {
    lo = lo.cwiseMin(r.point);
    hi = hi.cwiseMax(r.point);
  }
  const Vec2 centre = 0.5 * (lo + hi);
  double radius = 0.0;
  for (const auto& r : reference_) radius = std::max(radius, (r.point - centre).norm());
  // Between reference points the curve strays at most about a chord from them.
  disk_ = {centre, radius + max_chord};

  samples_ = sample(k_seed_samples);
  for (const auto& sample : samples_) {
    sample_xs_.push_back(sample.point.x());
    sample_ys_.push_back(sample.point.y());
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

double BoundaryCurve::parameter_at_length(double length) const {
  constexpr int m = k_reference_samples;
  length -= std::floor(length / length_) * length_;
  const auto it = std::upper_bound(arc_.begin(), arc_.end(), length);
  const int j = std::clamp(static_cast<int>(it - arc_.begin()) - 1, 0, m - 1);
  const double span = arc_[j + 1] - arc_[j];
  const double f = span > 0.0 ? (length - arc_[j]) / span : 0.0;
  return (j + f) / m;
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
