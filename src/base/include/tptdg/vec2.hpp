#pragma once
/// \file
/// Planar vectors and small matrices (Eigen), and the few helpers every module uses.

#include <Eigen/Core>
#include <cmath>

namespace tptdg {

/// A point or a direction in the plane, in scenario length units.
using Vec2 = Eigen::Vector2d;
/// A symmetric 2x2 matrix (Hessians).
using Mat2 = Eigen::Matrix2d;

/// z-component of the planar cross product a x b.
inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// Unit vector along v; the zero vector stays zero (callers decide what a zero direction means).
inline Vec2 unit_or_zero(const Vec2& v) {
  const double n = v.norm();
  return n > 0.0 ? Vec2(v / n) : Vec2::Zero();
}

/// True when both coordinates are finite.
inline bool is_finite(const Vec2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

}  // namespace tptdg
