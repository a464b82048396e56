#pragma once
/// \file
/// Where the evader's dominance region comes nearest the target, and the barrier B there
/// (docs/math.md, "Game of kind" and "Equal speeds").

#include "tptdg/apollonius.hpp"
#include "tptdg/target_set.hpp"

namespace tptdg {

template <int D>
struct DominanceContactOf {
  /// The point of Omega nearest the Apollonius centre C (gamma < 1), or the support point of
  /// Omega in the direction xE - xP (gamma = 1: C is at infinity that way).
  Vec<D> point;
  /// B = dist(C, Omega) - R (gamma < 1); B1 = c - sigma(n) (gamma = 1), the limit of B.
  double barrier = 0.0;
  /// C lies in Omega (gamma < 1 only): then point = C and B = -R.
  bool centre_inside = false;
};
using DominanceContact = DominanceContactOf<2>;

/// For 0 < gamma <= 1 and xP != xE. B is evaluated without C and R (apollonius_power), so it
/// keeps its digits as gamma -> 1. Inline: B is the solver's innermost loop.
template <int D>
inline DominanceContactOf<D> dominance_contact(const TargetSet<D>& target, const Vec<D>& pursuer,
                                               const Vec<D>& evader, double gamma) {
  if (gamma == 1.0) {
    const SupportOf<D> s = target.support(perpendicular_bisector<D>(pursuer, evader).normal);
    return {s.point, apollonius_margin<D>(s.point, pursuer, evader, 1.0), false};
  }
  const double span = (evader - pursuer).norm();
  const double g2 = gamma * gamma;
  const Vec<D> centre = (evader - g2 * pursuer) / (1.0 - g2);  // apollonius_sphere, R only if needed
  const ProjectionOf<D> p = target.project(centre);
  if (p.inside) return {centre, -gamma * span / (1.0 - g2), true};
  // |P - C| - R = e (|P - C|^2 - R^2) / (e |P - C| + e R) with e R = gamma |xE - xP|: the large
  // parts cancel in the numerator analytically; the denominator is a sum of positive terms. (As
  // many divisions as dist(C, Omega) - R: R itself is not needed.)
  const double e = (1.0 - gamma) * (1.0 + gamma);
  return {p.point, apollonius_power<D>(p.point, pursuer, evader, gamma) / (e * p.distance + gamma * span), false};
}

}  // namespace tptdg
