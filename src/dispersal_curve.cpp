#include "tptdg/dispersal_curve.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "tptdg/error.hpp"
#include "tptdg/format.hpp"

namespace tptdg {
namespace {

// The interval of t >= 0 for which origin + t d lies in [lo, hi] (slab clipping); empty if the
// first exceeds the second.
std::pair<double, double> ray_in_box(const Vec2& origin, const Vec2& d, const Vec2& lo, const Vec2& hi) {
  double enter = 0.0, leave = std::numeric_limits<double>::infinity();
  for (int axis = 0; axis < 2; ++axis) {
    if (d[axis] == 0.0) {
      if (origin[axis] < lo[axis] || origin[axis] > hi[axis]) return {1.0, 0.0};
      continue;
    }
    double a = (lo[axis] - origin[axis]) / d[axis], b = (hi[axis] - origin[axis]) / d[axis];
    if (a > b) std::swap(a, b);
    enter = std::max(enter, a);
    leave = std::min(leave, b);
  }
  return {enter, leave};
}

}  // namespace

DispersalCurve dispersal_curve(const Target& target, const Vec2& pursuer, double gamma, const Vec2& lo,
                               const Vec2& hi, int points) {
  if (!(gamma > 0.0 && gamma < 1.0)) {
    throw Error("dispersal curve: needs a slower evader (0 < gamma < 1), not gamma = " + format_number(gamma));
  }
  if (!(lo.x() < hi.x() && lo.y() < hi.y())) throw Error("dispersal curve: the box is empty; give lo < hi");
  if (points < 16) throw Error("dispersal curve: use at least 16 points, not " + std::to_string(points));
  DispersalCurve out;
  if (target.is_convex()) return out;  // a convex set's projection is unique everywhere

  const double g2 = gamma * gamma;
  const double tolerance = 1e-10 * (target.size() + (hi - lo).norm());
  // A centre c keeps p as a nearest point while c lies outside Omega and no point of Omega is
  // nearer than |c - p| (then every nearer centre on the ray keeps it too: t* is well defined).
  const auto keeps = [&](const Vec2& p, const Vec2& c) {
    return target.h(c) > 0.0 && target.project(c).distance >= (c - p).norm() - tolerance;
  };
  // Consecutive medial points farther apart than this belong to different branches.
  const double max_jump = 0.05 * (hi - lo).norm();

  double total_length = 0.0;
  for (const auto& curve : target.boundary()) total_length += curve->length();
  for (const auto& curve : target.boundary()) {
    const int count = std::max(16, static_cast<int>(points * curve->length() / total_length));
    // The medial point of each sample in the order of s, or none outside the box.
    std::vector<std::optional<Vec2>> medial;
    for (const BoundarySample& b : curve->sample(count)) {
      // Along the ray of centres p + t n the evader moves by (1 - gamma^2) n per unit of t.
      const Vec2 evader0 = (1.0 - g2) * b.point + g2 * pursuer;
      const auto [enter, leave] = ray_in_box(evader0, (1.0 - g2) * b.normal, lo, hi);
      medial.emplace_back();
      if (enter > leave || keeps(b.point, b.point + leave * b.normal)) continue;
      double kept = 0.0, lost = leave;
      for (int k = 0; k < 60 && lost - kept > 1e-13 * leave; ++k) {
        const double t = 0.5 * (kept + lost);
        (keeps(b.point, b.point + t * b.normal) ? kept : lost) = t;
      }
      // The bisection is as sharp as the tolerance allows, which is blunt where the two nearest
      // points are seen at a small angle; the centre equidistant from p and the other nearest
      // point q, on the ray, is exact (q's error moves the distance to it only to second order).
      const Vec2 q = target.project(b.point + lost * b.normal).point;
      const double along = b.normal.dot(q - b.point);
      if (along > 0.0) {
        const double t = (q - b.point).squaredNorm() / (2.0 * along);
        if (std::abs(t - kept) <= 1e-3 * leave) kept = t;
      }
      if (kept >= enter && kept > 0.0) medial.back() = evader0 + kept * (1.0 - g2) * b.normal;
    }
    const auto joined = [&](std::size_t i, std::size_t j) {
      return medial[i] && medial[j] && (*medial[i] - *medial[j]).norm() <= max_jump;
    };
    // Start where a branch starts, so that one running through s = 0 is not cut there.
    const std::size_t n = medial.size();
    std::size_t start = 0;
    while (start < n && joined((start + n - 1) % n, start)) ++start;
    if (start == n) start = 0;  // one closed branch round the whole curve
    std::vector<Vec2> branch;
    for (std::size_t k = 0; k <= n; ++k) {
      const std::size_t i = (start + k) % n;
      if (k == n || !medial[i] || (!branch.empty() && !joined((i + n - 1) % n, i))) {
        if (branch.size() >= 2) out.branches.push_back(branch);
        branch.clear();
      }
      if (k < n && medial[i]) branch.push_back(*medial[i]);
    }
  }
  return out;
}

}  // namespace tptdg
