#pragma once
/// \file
/// The Apollonius circle of a pursuer and a slower evader (docs/math.md, "Apollonius circle").

#include "tptdg/vec2.hpp"

namespace tptdg {

/// The points both players reach at the same time, |z - xE| = gamma |z - xP|; the closed disk
/// inside is the evader's dominance region (ties go to the evader).
struct ApolloniusCircle {
  Vec2 center;
  double radius = 0.0;
};

/// C = (xE - gamma^2 xP) / (1 - gamma^2), R = gamma |xE - xP| / (1 - gamma^2), for 0 < gamma < 1.
inline ApolloniusCircle apollonius_circle(const Vec2& pursuer, const Vec2& evader, double gamma) {
  const double g2 = gamma * gamma;
  return {(evader - g2 * pursuer) / (1.0 - g2), gamma * (evader - pursuer).norm() / (1.0 - g2)};
}

}  // namespace tptdg
