#pragma once
/// \file
/// Planar vectors and small matrices (Eigen); the dimension-free helpers are in tptdg/vec.hpp.

#include "tptdg/vec.hpp"

namespace tptdg {

/// A point or a direction in the plane, in scenario length units.
using Vec2 = Vec<2>;
/// A symmetric 2x2 matrix (Hessians).
using Mat2 = Mat<2>;
/// A point or a direction in space (3-D scenarios).
using Vec3 = Vec<3>;
using Mat3 = Mat<3>;

/// z-component of the planar cross product a x b.
inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

}  // namespace tptdg
