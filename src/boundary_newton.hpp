#pragma once
// Newton's method for a stationary point of a smooth function phi restricted to the boundary
// {h = 0}: the optimality system h(z) = 0, grad phi(z) x n(z) = 0 with n = grad h / |grad h|
// (the two gradients are parallel), in the two unknowns z. The unit normal matters: with grad h
// itself, every singular boundary point (grad h = 0) would solve the system. Shared by the
// projection (phi = |z - c|^2 / 2) and the attack point (phi = f).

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
/// within 40 iterations. `phi(z)` returns a Jet. Convergence is quadratic, so the step that
/// falls below `tolerance` leaves an error far below it: it is taken and the loop stops there.
template <class Phi>
std::optional<BoundaryNewtonResult> boundary_newton(const Target& target, Phi&& phi, Vec2 z,
                                                    double max_step, double tolerance) {
  for (int iteration = 1; iteration <= 40; ++iteration) {
    const Jet h = target.jet(z);
    const Jet f = phi(z);
    const double gn = h.gradient.norm();
    if (!(gn > 0.0)) return std::nullopt;
    const Vec2 n = h.gradient / gn;
    const Vec2& gf = f.gradient;
    const Mat2& Hf = f.hessian;
    // d n / d z = (I - n n^T) H_h / |grad h|
    const Mat2 dn = (Mat2::Identity() - n * n.transpose()) * h.hessian / gn;
    Mat2 J;
    J.row(0) = h.gradient.transpose();
    J.row(1) = n.y() * Hf.row(0) - n.x() * Hf.row(1) + gf.x() * dn.row(1) - gf.y() * dn.row(0);
    const Vec2 F(h.value, gf.x() * n.y() - gf.y() * n.x());
    if (!(std::abs(J.determinant()) > 0.0)) return std::nullopt;
    Vec2 step = -J.inverse() * F;
    const double length = step.norm();
    if (!std::isfinite(length)) return std::nullopt;
    if (length > max_step) step *= max_step / length;
    z += step;
    if (length <= tolerance) return BoundaryNewtonResult{z, h.gradient, iteration};
  }
  return std::nullopt;
}

}  // namespace tptdg
