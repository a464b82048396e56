#pragma once
// Golden-section search for a minimum of a function of one variable on a bracket: slow (linear
// convergence) but needs no derivatives, so it also works at corners and at points of infinite
// curvature, where Newton's local model fails. The attack point and the projection's last resort
// both use it.

#include <cmath>

namespace tptdg {

/// A local minimiser of phi in [a, b] (the minimiser when phi is unimodal there), to about 1e-16
/// in the variable.
template <class Phi>
double golden_section_minimum(Phi&& phi, double a, double b) {
  const double ratio = (std::sqrt(5.0) - 1.0) / 2.0;
  double x1 = b - ratio * (b - a), x2 = a + ratio * (b - a);
  double f1 = phi(x1), f2 = phi(x2);
  for (int k = 0; k < 100 && b - a > 1e-16; ++k) {
    if (f1 < f2) { b = x2; x2 = x1; f2 = f1; x1 = b - ratio * (b - a); f1 = phi(x1); }
    else { a = x1; x1 = x2; f1 = f2; x2 = a + ratio * (b - a); f2 = phi(x2); }
  }
  return 0.5 * (a + b);
}

}  // namespace tptdg
