#pragma once
// Newton's method for a stationary point of a smooth function phi restricted to the boundary
// {h = 0}: the optimality system h(z) = 0, grad phi(z) x grad h(z) = 0 (the two gradients are
// parallel), in the two unknowns z. Shared by the projection (phi = |z - c|^2 / 2) and the
// attack point (phi = f).

#include <Eigen/LU>
#include <cmath>
#include <optional>

#include "tptdg/target.hpp"

namespace tptdg {

struct BoundaryNewtonResult {
  Vec2 point;
  Vec2 target_gradient;  // grad h at the last iterate
  int iterations = 0;
};

/// Iterates from z until a step is shorter than `tolerance`; steps are clipped to `max_step` so
/// the iteration stays near the seed. Nothing if the system turns singular or does not settle
/// within 40 iterations. `phi(z)` returns a Jet.
template <class Phi>
std::optional<BoundaryNewtonResult> boundary_newton(const Target& target, Phi&& phi, Vec2 z,
                                                    double max_step, double tolerance) {
  for (int iteration = 1; iteration <= 40; ++iteration) {
    const Jet h = target.jet(z);
    const Jet f = phi(z);
    const Vec2& gh = h.gradient;
    const Vec2& gf = f.gradient;
    const Mat2& Hh = h.hessian;
    const Mat2& Hf = f.hessian;
    Mat2 J;
    J << gh.x(), gh.y(),
        Hf(0, 0) * gh.y() + gf.x() * Hh(0, 1) - Hf(0, 1) * gh.x() - gf.y() * Hh(0, 0),
        Hf(0, 1) * gh.y() + gf.x() * Hh(1, 1) - Hf(1, 1) * gh.x() - gf.y() * Hh(0, 1);
    const Vec2 F(h.value, gf.x() * gh.y() - gf.y() * gh.x());
    if (!(std::abs(J.determinant()) > 0.0)) return std::nullopt;
    Vec2 step = -J.inverse() * F;
    const double length = step.norm();
    if (!std::isfinite(length)) return std::nullopt;
    if (length > max_step) step *= max_step / length;
    z += step;
    if (length <= tolerance) return BoundaryNewtonResult{z, gh, iteration};
  }
  return std::nullopt;
}

}  // namespace tptdg
