#pragma once
/// \file
/// A scalar function of R^D with its first and second derivatives at one point.

#include "tptdg/vec2.hpp"

namespace tptdg {

/// Value, gradient and Hessian of a function R^D -> R at one point.
template <int D>
struct JetOf {
  double value = 0.0;
  Vec<D> gradient = Vec<D>::Zero();
  Mat<D> hessian = Mat<D>::Zero();
};
using Jet = JetOf<2>;

/// Value and gradient only: what root finding along a ray needs, at about half the cost of a Jet.
template <int D>
struct FirstOrderJetOf {
  double value = 0.0;
  Vec<D> gradient = Vec<D>::Zero();
};
using FirstOrderJet = FirstOrderJetOf<2>;

}  // namespace tptdg
