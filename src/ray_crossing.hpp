#pragma once
// Where a ray o + t u from a point inside a target (h(o) < 0) first leaves it: the boundary
// along rays, in the plane (RadialCurve) and in space (the 3-D expression target's table).

#include <algorithm>
#include <cmath>
#include <optional>

#include "tptdg/error.hpp"
#include "tptdg/format.hpp"
#include "tptdg/target_set.hpp"

namespace tptdg {

/// The march steps that ray searches may still take, shared by the searches of one task (one
/// boundary curve's rays, one table's, one query). Where h is undefined or not smooth along a
/// ray, or a part of the set is too thin to leave, the march crawls at its shortest step
/// (5^(x^y) - 2 + x is defined for x < 0 only on the lines y = n, found by fuzzing: hours of
/// steps); past the budget the search stops with an error instead.
struct RayStepBudget {
  long total;
  long left = total;
};

/// `steps` for an h of up to 100 characters, proportionally fewer for a longer one, whose every
/// step costs more: the budget bounds the time, about a second, not only the steps.
inline RayStepBudget ray_step_budget(long steps, std::size_t expression_length) {
  return {static_cast<long>(static_cast<double>(steps) * 100.0 / std::max(100.0, static_cast<double>(expression_length)))};
}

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
/// and does not jump over a thin sliver of the outside. Each step spends one of `budget`;
/// throws tptdg::Error, naming the ray, when none is left.
template <int D>
std::optional<double> first_ray_crossing(const TargetSet<D>& target, const Vec<D>& o, const Vec<D>& u, double step,
                                         double max_radius, RayStepBudget& budget) {
  const double min_step = 1e-4 * step * 32.0;
  double lo = 0.0;
  double t = 0.0;
  int undefined = 0;  // steps in a row where grad h is undefined
  for (int k = 0;; ++k) {
    if (--budget.left < 0) {
      throw Error("target boundary not traced: its search along rays took over " + std::to_string(budget.total) +
                  " steps, the last ray from " + format_point(o, 3) + " in direction " + format_point(u, 3) +
                  " (h is undefined or not smooth along it, or a part of {h <= 0} is too thin to follow); "
                  "check the expression, or give a target whose h is defined and smooth near its boundary");
    }
    const FirstOrderJetOf<D> j = target.first_order_jet(o + t * u);
    // Where h is undefined (NaN: log or sqrt of a negative number) the point is not in the set.
    if (!(j.value < 0.0)) return refine_ray_crossing<D>(target, o, u, lo, t, 0.5 * (lo + t), nullptr);
    lo = t;
    double distance = -j.value / j.gradient.norm();
    // grad h undefined here: no distance to go by, so the shortest step, and half as long again
    // each time in a row (h may be defined only along a line, as 5^(x^y) for x < 0). grad h = 0
    // (h flat: no boundary in sight, or an unbounded set along the ray) leaves distance
    // infinite: the longest step.
    if (std::isnan(distance)) {
      distance = 2.0 * min_step * std::pow(1.5, std::min(undefined++, 100));
    } else {
      undefined = 0;
    }
    const double max_step = k < 64 ? step : step * std::pow(1.25, k - 64);  // far out: speed up
    // At least 1e-5 of the way travelled: no change near the target (min_step is 1e-4 of the last
    // radius), but a ray along which h never rises (an unbounded set) still reaches max_radius.
    t += std::clamp(0.5 * distance, std::max(min_step, 1e-5 * t), std::max(max_step, 1e-5 * t));
    if (!(t <= max_radius)) return std::nullopt;
  }
}

}  // namespace tptdg
