#include "tptdg/render/polyline.hpp"

#include <algorithm>
#include <utility>

namespace tptdg::render {
namespace {

double segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double len2 = d.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + d * t)).norm();
}

}  // namespace

std::vector<Vec2> thin_polyline(const std::vector<Vec2>& points, double tolerance) {
  if (points.size() <= 2) return points;
  std::vector<bool> keep(points.size(), false);
  keep.front() = keep.back() = true;
  // Iterative, so a 20,000-point curve cannot exhaust the stack.
  std::vector<std::pair<std::size_t, std::size_t>> ranges{{0, points.size() - 1}};
  while (!ranges.empty()) {
    const auto [a, b] = ranges.back();
    ranges.pop_back();
    double worst = -1.0;
    std::size_t at = a;
    for (std::size_t i = a + 1; i < b; ++i) {
      const double d = segment_distance(points[i], points[a], points[b]);
      if (d > worst) {
        worst = d;
        at = i;
      }
    }
    if (worst > tolerance) {
      keep[at] = true;
      ranges.push_back({a, at});
      ranges.push_back({at, b});
    }
  }
  std::vector<Vec2> out;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (keep[i]) out.push_back(points[i]);
  }
  return out;
}

}  // namespace tptdg::render
