#pragma once
/// \file
/// Points and directions in D dimensions (Eigen fixed-size vectors), and the dimension-free
/// helpers every module uses. The solver core is written once over D (2 and 3 are instantiated).

#include <Eigen/Core>
#include <cmath>

namespace tptdg {

/// A point or a direction in R^D, in scenario length units.
template <int D>
using Vec = Eigen::Matrix<double, D, 1>;
/// A D x D matrix (Hessians, rotations).
template <int D>
using Mat = Eigen::Matrix<double, D, D>;

/// Unit vector along v; the zero vector stays zero (callers decide what a zero direction means).
template <int D>
inline Vec<D> unit_or_zero(const Vec<D>& v) {
  const double n = v.norm();
  return n > 0.0 ? Vec<D>(v / n) : Vec<D>::Zero();
}

/// True when every coordinate is finite.
template <int D>
inline bool is_finite(const Vec<D>& v) {
  for (int k = 0; k < D; ++k) {
    if (!std::isfinite(v[k])) return false;
  }
  return true;
}

// Non-template overloads for the plane, so that an Eigen expression (a + b, which deduces no D)
// converts; in other dimensions name D (unit_or_zero<3>(a + b)).
inline Vec<2> unit_or_zero(const Vec<2>& v) { return unit_or_zero<2>(v); }
inline bool is_finite(const Vec<2>& v) { return is_finite<2>(v); }

}  // namespace tptdg
