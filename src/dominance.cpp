#include "tptdg/dominance.hpp"

namespace tptdg {

DominanceContact dominance_contact(const Target& target, const Vec2& pursuer, const Vec2& evader, double gamma) {
  if (gamma == 1.0) {
    const Support s = target.support(perpendicular_bisector(pursuer, evader).normal);
    return {s.point, apollonius_margin(s.point, pursuer, evader, 1.0), false};
  }
  const ApolloniusCircle a = apollonius_circle(pursuer, evader, gamma);
  const Projection p = target.project(a.center);
  if (p.inside) return {a.center, -a.radius, true};
  // |P - C| - R = e (|P - C|^2 - R^2) / (e (|P - C| + R)): the large parts cancel in the
  // numerator analytically; the denominator is a sum of positive terms.
  const double e = (1.0 - gamma) * (1.0 + gamma);
  return {p.point, apollonius_power(p.point, pursuer, evader, gamma) / (e * (p.distance + a.radius)), false};
}

}  // namespace tptdg
