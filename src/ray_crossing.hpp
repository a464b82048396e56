#pragma once
// Where a ray o + t u from a point inside a target (h(o) < 0) first leaves it: the boundary
// along rays, in the plane (RadialCurve) and in space (the 3-D expression target's table).

#include <algorithm>
#include <cmath>
#include <optional>

#include "tptdg/target_set.hpp"

namespace tptdg {

/// Safeguarded Newton on g(t) = h(o + t u) in a bracket g(lo) < 0 <= g(hi): a Newton step when
/// it stays inside the bracket, bisection otherwise. *gradient (when given) receives grad h at
/// the last iterate, within a step of the root.
template <int D>
double refine_ray_crossing(const TargetSet<D>& target, const Vec<D>& o, const Vec<D>& u, double lo, double hi,
                           double guess, Vec<D>* gradient) {
  double t = (guess > lo && guess < hi) ? guess : 0.5 * (lo + hi);
  for (int iteration = 0; iteration < 200; ++iteration) {
    const FirstOrderJetOf<D> j = target.first_order_jet(o + t * u);
    if (gradient != nullptr) *gradient = j.gradient;
    if (j.value == 0.0) return t;
    if (j.value < 0.0) lo = t; else hi = t;
    const double slope = j.gradient.dot(u);
    const double newton = slope > 0.0 ? t - j.value / slope : lo - 1.0;
    const double next = (newton > lo && newton < hi) ? newton : 0.5 * (lo + hi);
    if (std::abs(next - t) <= 2e-16 * t || hi - lo <= 4e-16 * hi) return next;
    t = next;
  }
  return t;
}

/// The first root of g(t) = h(o + t u), or nothing when the ray stays inside up to max_radius.
/// The march steps by half the first-order distance to the zero set, -h / |grad h| (sphere
/// tracing), between 1e-4 and 1 times `step`, so it slows down near any part of the boundary
/// and does not jump over a thin sliver of the outside.
template <int D>
std::optional<double> first_ray_crossing(const TargetSet<D>& target, const Vec<D>& o, const Vec<D>& u, double step,
                                         double max_radius) {
  const double min_step = 1e-4 * step * 32.0;
  double lo = 0.0;
  double t = 0.0;
  for (int k = 0;; ++k) {
    const FirstOrderJetOf<D> j = target.first_order_jet(o + t * u);
    // Where h is undefined (NaN: log or sqrt of a negative number) the point is not in the set.
    if (!(j.value < 0.0)) return refine_ray_crossing<D>(target, o, u, lo, t, 0.5 * (lo + t), nullptr);
    lo = t;
    double distance = -j.value / j.gradient.norm();
    if (!std::isfinite(distance)) distance = 0.0;  // grad h is 0 or undefined here: a short step
    const double max_step = k < 64 ? step : step * std::pow(1.25, k - 64);  // far out: speed up
    // At least 1e-5 of the way travelled: no change near the target (min_step is 1e-4 of the last
    // radius), but a ray along which h never rises (an unbounded set, h constant along the ray)
    // still reaches max_radius, in under a million steps.
    t += std::clamp(0.5 * distance, std::max(min_step, 1e-5 * t), std::max(max_step, 1e-5 * t));
    if (!(t <= max_radius)) return std::nullopt;
  }
}

}  // namespace tptdg
