#pragma once
/// \file
/// A scalar function of the plane with its first and second derivatives at one point.

#include "tptdg/vec2.hpp"

namespace tptdg {

/// Value, gradient and Hessian of a function R^2 -> R at one point.
struct Jet {
  double value = 0.0;
  Vec2 gradient = Vec2::Zero();
  Mat2 hessian = Mat2::Zero();
};

/// Value and gradient only: what root finding along a ray needs, at about half the cost of a Jet.
struct FirstOrderJet {
  double value = 0.0;
  Vec2 gradient = Vec2::Zero();
};

}  // namespace tptdg
