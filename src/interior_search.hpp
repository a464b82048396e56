#pragma once
// A point well inside an expression target {h <= 0}, in the plane or in space: the best point of
// nested grids around the origin, then moved towards a minimum of h.

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include <algorithm>
#include <array>
#include <limits>
#include <optional>
#include <string>

#include "tptdg/error.hpp"
#include "tptdg/expression.hpp"
#include "tptdg/format.hpp"
#include "tptdg/limits.hpp"

namespace tptdg {

/// Moves from a point with h < 0 towards a minimum of h (damped Newton, gradient steps where the
/// Hessian is not positive definite), so that the interior point sits well inside. h only falls.
template <int D>
Vec<D> deepen(const ExpressionOf<D>& e, Vec<D> z, double max_step) {
  for (int iteration = 0; iteration < 30; ++iteration) {
    const JetOf<D> j = e.jet(z);
    Vec<D> step = -j.gradient;
    bool definite = false;
    if constexpr (D == 2) definite = j.hessian.determinant() > 0.0 && j.hessian(0, 0) > 0.0;
    else definite = Eigen::LLT<Mat<D>>(j.hessian).info() == Eigen::Success;
    if (definite) step = -j.hessian.inverse() * j.gradient;
    if (!is_finite<D>(step) || step.norm() == 0.0) break;
    if (step.norm() > max_step) step *= max_step / step.norm();
    bool moved = false;
    for (int k = 0; k < 30 && !moved; ++k, step *= 0.5) {
      const double v = e.value(z + step);
      if (v < j.value) {
        z += step;
        moved = true;
      }
    }
    if (!moved || step.norm() < 1e-12 * max_step) break;
  }
  return z;
}

template <int D>
struct InteriorSearch {
  Vec<D> point;
  double scale;  // half-width of the search box where it was found
};

/// A point with h < 0: the best of nested grids (41 points a side) of half-widths 1, 4, ... 1024
/// around the origin, then deepened. Throws tptdg::Error (the target is empty) if none is found.
template <int D>
InteriorSearch<D> find_interior_point(const ExpressionOf<D>& e) {
  constexpr int k_grid = 40;
  double best_value = std::numeric_limits<double>::infinity();
  Vec<D> best = Vec<D>::Zero();
  double half_width = 1.0;
  for (; half_width <= 1024.0; half_width *= 4.0) {
    std::array<int, D> index{};  // the last coordinate runs fastest
    for (bool more = true; more;) {
      Vec<D> z;
      for (int k = 0; k < D; ++k) z[k] = half_width * (2.0 * index[k] / k_grid - 1.0);
      const double v = e.value(z);
      if (v < best_value) {
        best_value = v;
        best = z;
      }
      more = false;
      for (int k = D - 1; k >= 0 && !more; --k) {
        if (++index[k] <= k_grid) more = true;
        else index[k] = 0;
      }
    }
    if (best_value < 0.0) break;
  }
  half_width = std::min(half_width, 1024.0);
  const Vec<D> deepest = deepen<D>(e, best, half_width / 4.0);
  const double v = e.value(deepest);
  if (!(v < 0.0)) {
    const bool space = D == 3;
    throw Error(std::string("target is empty: ") + (space ? "h(x, y, z) = " : "h(x, y) = ") + quote_input(e.text()) +
                " is >= 0 at every point searched " + (space ? "(|x|, |y|, |z| <= 1024)" : "(|x|, |y| <= 1024)") +
                "; its smallest value found is " + format_number(std::min(v, best_value)) + " at " +
                format_point(v <= best_value ? deepest : best, 4) +
                "; h must be negative inside the target (if it lies farther out, give a point inside it with " +
                (space ? "--interior-point X,Y,Z" : "--interior-point X,Y") + " or interior_point in the scenario)");
  }
  return {deepest, half_width};
}

/// The interior point given (checked: finite, within the limits, h < 0 there; the scale then
/// max(1, |point|)), or else the one find_interior_point() finds.
template <int D>
InteriorSearch<D> interior_point_of(const ExpressionOf<D>& e, const std::optional<Vec<D>>& given) {
  if (!given) return find_interior_point<D>(e);
  limits::check_point(*given, "target.interior_point");
  const double v = e.value(*given);
  if (!(v < 0.0)) {
    throw Error("target.interior_point " + format_point(*given) + " is not inside the target (h = " +
                format_number(v) + "); give a point where h < 0, or leave it out to search");
  }
  return {*given, std::max(1.0, given->norm())};
}

}  // namespace tptdg
