#pragma once
// Independent brute force for the tests: a target's boundary traced by the test's own bisection
// along rays (not the solver's boundary), and the attack objective minimised along it by dense
// sampling and zooming. The shape is a plain C++ function, so not even the expression parser is
// shared with the solver.

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <vector>

#include "tptdg/vec2.hpp"

namespace brute {

using tptdg::Vec2;
using Shape = std::function<double(const Vec2&)>;

/// A star-shaped part {h <= 0} seen from `origin` (h(origin) < 0).
struct RadialShape {
  Shape h;
  Vec2 origin;
  double step;  // march step along a ray, below the part's thinnest width

  /// The boundary point at angle theta: the first sign change of h marching out by `step`,
  /// bisected until the bracket cannot shrink.
  Vec2 at(double theta) const {
    const Vec2 u(std::cos(theta), std::sin(theta));
    double lo = 0.0, hi = step;
    while (h(origin + hi * u) <= 0.0) {
      lo = hi;
      hi += step;
    }
    for (int k = 0; k < 200; ++k) {
      const double mid = 0.5 * (lo + hi);
      if (mid <= lo || mid >= hi) break;
      (h(origin + mid * u) <= 0.0 ? lo : hi) = mid;
    }
    return origin + 0.5 * (lo + hi) * u;
  }
};

/// A global minimum of phi along a boundary.
struct CurveMinimum {
  Vec2 point = Vec2::Zero();
  double value = std::numeric_limits<double>::infinity();
};

/// The global minimum of phi over one part's boundary: `samples` angles, then every sampled
/// local minimum within `keep` of the best is zoomed into (its two neighbouring intervals
/// resampled `zoom` times over, 7 levels), so a minimum is located to about 1e-15 of the turn.
/// A feature of phi narrower than the spacing of some level can still be missed (near a point
/// of infinite curvature a minimum 1e-10 away from it lies only 1e-12 below it).
template <class Phi>
CurveMinimum minimise_along(const RadialShape& shape, Phi&& phi, int samples = 2000, double keep = 1e-3,
                            int zoom = 100) {
  const double turn = 2.0 * std::numbers::pi;
  std::vector<double> v(samples);
  for (int k = 0; k < samples; ++k) v[k] = phi(shape.at(turn * k / samples));
  const double best_sample = *std::min_element(v.begin(), v.end());
  CurveMinimum best;
  for (int k = 0; k < samples; ++k) {
    if (!(v[k] <= v[(k + samples - 1) % samples] && v[k] <= v[(k + 1) % samples])) continue;
    if (v[k] > best_sample + keep) continue;
    double at = turn * k / samples, lo = turn * (k - 1) / samples, hi = turn * (k + 1) / samples;
    CurveMinimum local{shape.at(at), v[k]};
    for (int level = 0; level < 7; ++level) {
      for (int j = 0; j <= zoom; ++j) {
        const double theta = lo + (hi - lo) * j / zoom;
        const Vec2 z = shape.at(theta);
        const double value = phi(z);
        if (value < local.value) {
          local = {z, value};
          at = theta;
        }
      }
      const double width = (hi - lo) / zoom;
      lo = at - width;
      hi = at + width;
    }
    if (local.value < best.value) best = local;
  }
  return best;
}

/// The attack objective f(z) = -|z - xP| + |z - xE| / gamma, written out again.
struct Objective {
  Vec2 pursuer, evader;
  double gamma;
  double operator()(const Vec2& z) const { return -(z - pursuer).norm() + (z - evader).norm() / gamma; }
};

/// The attack point by brute force: the global minimum of f along the boundaries of all parts.
/// The constraint f <= 0 is a sublevel set of f itself, so the unconstrained minimum is the
/// attack point whenever its value is <= 0 (and the state is not in the attack set when it is
/// > 0).
inline CurveMinimum brute_force_attack_point(const std::vector<RadialShape>& parts, const Vec2& pursuer,
                                             const Vec2& evader, double gamma) {
  CurveMinimum best;
  for (const RadialShape& part : parts) {
    const CurveMinimum m = minimise_along(part, Objective{pursuer, evader, gamma});
    if (m.value < best.value) best = m;
  }
  return best;
}

}  // namespace brute
