#pragma once
/// \file
/// The evader's dominance region: the Apollonius circle (sphere in 3-D) of a pursuer and a slower
/// evader, the perpendicular bisector at equal speeds (docs/math.md, "Apollonius circle", "Equal
/// speeds"). Every formula holds in any dimension D (docs/math.md, "The game in R^n").

#include <cmath>

#include "tptdg/vec2.hpp"

namespace tptdg {

/// The points both players reach at the same time, |z - xE| = gamma |z - xP|; the closed ball
/// inside is the evader's dominance region (ties go to the evader).
template <int D>
struct ApolloniusSphere {
  Vec<D> center;
  double radius = 0.0;
};
using ApolloniusCircle = ApolloniusSphere<2>;

/// C = (xE - gamma^2 xP) / (1 - gamma^2), R = gamma |xE - xP| / (1 - gamma^2), for 0 < gamma < 1.
template <int D>
inline ApolloniusSphere<D> apollonius_sphere(const Vec<D>& pursuer, const Vec<D>& evader, double gamma) {
  const double g2 = gamma * gamma;
  return {(evader - g2 * pursuer) / (1.0 - g2), gamma * (evader - pursuer).norm() / (1.0 - g2)};
}
inline ApolloniusCircle apollonius_circle(const Vec2& pursuer, const Vec2& evader, double gamma) {
  return apollonius_sphere<2>(pursuer, evader, gamma);
}

/// At gamma = 1 the sphere is the perpendicular bisector (hyper)plane of xP xE and the evader's
/// region the closed half-space normal . z >= offset: normal = (xE - xP) / |xE - xP|,
/// offset = normal . (xE + xP) / 2.
template <int D>
struct PerpendicularBisector {
  Vec<D> normal;
  double offset = 0.0;
};
using Bisector = PerpendicularBisector<2>;

template <int D>
inline PerpendicularBisector<D> perpendicular_bisector(const Vec<D>& pursuer, const Vec<D>& evader) {
  const Vec<D> n = (evader - pursuer).normalized();
  return {n, n.dot(0.5 * (evader + pursuer))};
}

/// e (|z - C|^2 - R^2) with e = (1 - gamma)(1 + gamma), written without C and R (which grow like
/// 1 / e): e |z - xP|^2 + D . ((xE - z) + (xP - z)), D = xE - xP. Every term keeps its digits as
/// gamma -> 1; at gamma = 1 it is 2 |D| times the bisector's margin offset - normal . z.
template <int D>
inline double apollonius_power(const Vec<D>& z, const Vec<D>& pursuer, const Vec<D>& evader, double gamma) {
  const double e = (1.0 - gamma) * (1.0 + gamma);
  const Vec<D> from_pursuer = pursuer - z;
  return e * from_pursuer.squaredNorm() + (evader - pursuer).dot((evader - z) + from_pursuer);
}

/// |z - C| - R (0 < gamma < 1: the signed distance of z from the Apollonius sphere) as
/// apollonius_power / (e (|z - C| + R)) with e |z - C| = |D + e (xP - z)| and e R = gamma |D|;
/// at gamma = 1 the bisector's margin offset - normal . z (docs/math.md, "Equal speeds").
template <int D>
inline double apollonius_margin(const Vec<D>& z, const Vec<D>& pursuer, const Vec<D>& evader, double gamma) {
  const double e = (1.0 - gamma) * (1.0 + gamma);
  const Vec<D> d = evader - pursuer;
  return apollonius_power<D>(z, pursuer, evader, gamma) / ((d + e * (pursuer - z)).norm() + gamma * d.norm());
}

/// The unit vector from z towards the Apollonius centre C, (D + e (xP - z)) normalised; the
/// bisector's normal at gamma = 1 (C is then at infinity in that direction).
template <int D>
inline Vec<D> apollonius_direction(const Vec<D>& z, const Vec<D>& pursuer, const Vec<D>& evader, double gamma) {
  const double e = (1.0 - gamma) * (1.0 + gamma);
  return ((evader - pursuer) + e * (pursuer - z)).normalized();
}

}  // namespace tptdg
