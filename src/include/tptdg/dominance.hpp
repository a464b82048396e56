#pragma once
/// \file
/// Where the evader's dominance region comes nearest the target, and the barrier B there
/// (docs/math.md, "Game of kind" and "Equal speeds").

#include "tptdg/apollonius.hpp"
#include "tptdg/target.hpp"

namespace tptdg {

struct DominanceContact {
  /// The point of Omega nearest the Apollonius centre C (gamma < 1), or the support point of
  /// Omega in the direction xE - xP (gamma = 1: C is at infinity that way).
  Vec2 point;
  /// B = dist(C, Omega) - R (gamma < 1); B1 = c - sigma(n) (gamma = 1), the limit of B.
  double barrier = 0.0;
  /// C lies in Omega (gamma < 1 only): then point = C and B = -R.
  bool centre_inside = false;
};

/// For 0 < gamma <= 1 and xP != xE. B is evaluated without C and R (apollonius_power), so it
/// keeps its digits as gamma -> 1.
DominanceContact dominance_contact(const Target& target, const Vec2& pursuer, const Vec2& evader, double gamma);

}  // namespace tptdg
