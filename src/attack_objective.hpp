#pragma once
// The attack-game objective f(z) = -|z - xP| + |z - xE| / gamma with its derivatives, in R^D.

#include "tptdg/jet.hpp"

namespace tptdg {

template <int D>
struct AttackObjectiveOf {
  Vec<D> pursuer, evader;
  double gamma;

  double value(const Vec<D>& z) const { return -(z - pursuer).norm() + (z - evader).norm() / gamma; }

  /// grad f = -a + b / gamma, Hessian -(I - a a^T) / |z - xP| + (I - b b^T) / (gamma |z - xE|),
  /// with a, b the unit vectors from xP and xE to z.
  JetOf<D> jet(const Vec<D>& z) const {
    const Vec<D> dp = z - pursuer, de = z - evader;
    const double np = dp.norm(), ne = de.norm();
    const Vec<D> a = dp / np, b = de / ne;
    JetOf<D> j;
    j.value = -np + ne / gamma;
    j.gradient = -a + b / gamma;
    j.hessian = -(Mat<D>::Identity() - a * a.transpose()) / np +
                (Mat<D>::Identity() - b * b.transpose()) / (gamma * ne);
    return j;
  }
};
using AttackObjective = AttackObjectiveOf<2>;

}  // namespace tptdg
