#pragma once
// The attack-game objective f(z) = -|z - xP| + |z - xE| / gamma with its derivatives.

#include "tptdg/jet.hpp"

namespace tptdg {

struct AttackObjective {
  Vec2 pursuer, evader;
  double gamma;

  double value(const Vec2& z) const { return -(z - pursuer).norm() + (z - evader).norm() / gamma; }

  /// grad f = -a + b / gamma, Hessian -(I - a a^T) / |z - xP| + (I - b b^T) / (gamma |z - xE|),
  /// with a, b the unit vectors from xP and xE to z.
  Jet jet(const Vec2& z) const {
    const Vec2 dp = z - pursuer, de = z - evader;
    const double np = dp.norm(), ne = de.norm();
    const Vec2 a = dp / np, b = de / ne;
    Jet j;
    j.value = -np + ne / gamma;
    j.gradient = -a + b / gamma;
    j.hessian = -(Mat2::Identity() - a * a.transpose()) / np +
                (Mat2::Identity() - b * b.transpose()) / (gamma * ne);
    return j;
  }
};

}  // namespace tptdg
