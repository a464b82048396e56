#pragma once
/// \file
/// The game with a capture radius l > 0 (docs/math.md, "Capture radius"): the evader's dominance
/// region bounded by a Cartesian oval, the barrier B_l, and the oval's closed forms for drawing.

#include <optional>
#include <vector>

#include "tptdg/dominance.hpp"
#include "tptdg/target.hpp"

namespace tptdg {

/// |z - xE| - gamma (|z - xP| - l): <= 0 iff the evader, running straight to z, reaches it before
/// the pursuer comes within l of it (the evader's dominance region with capture radius l).
inline double oval_margin(const Vec2& z, const Vec2& pursuer, const Vec2& evader, double gamma, double l) {
  return (z - evader).norm() - gamma * ((z - pursuer).norm() - l);
}

/// The boundary point of the dominance region in the unit direction u from the evader,
/// xE + s u: the positive root of (1 - g^2) s^2 + 2 g (l - g |D| c) s - g^2 (|D|^2 - l^2) = 0,
/// c = u . D / |D|, D = xE - xP (the region is star-shaped about xE). Needs l < |D|; at gamma = 1
/// the root is infinite where the hyperbola's branch is open (l <= |D| c), returned as +inf.
double oval_radius(const Vec2& u, const Vec2& pursuer, const Vec2& evader, double gamma, double l);

/// The oval as a closed polyline of `points` points at equal angles about the evader (gamma < 1).
std::vector<Vec2> dominance_oval(const Vec2& pursuer, const Vec2& evader, double gamma, double l, int points);

/// B_l = max over the pursuer's capture circle |k - xP| = l of B(k, xE), the barrier of point
/// capture by a pursuer at k (docs/math.md, "Capture radius"). B_l > 0 iff the oval misses the
/// target; then it is the distance between them, the capture value.
struct CaptureContact {
  double barrier = 0.0;      ///< B_l (= B at l = 0)
  Vec2 pursuer_point;        ///< k*, the maximiser on the capture circle
  DominanceContact contact;  ///< dominance_contact at (k*, xE)
  /// The capture point x*_l: the point of the oval nearest the target (capture set), where the
  /// evader is caught as it arrives (the pursuer is then at k* + (x*_l - xP), l from it).
  Vec2 capture_point;
  /// The sign of B_l is proven: B_l > 0 (an Apollonius disk holding the oval misses the target),
  /// or B_l <= 0 with a point of the target inside the oval found. False: decided by the scan.
  bool certified = true;
};

/// For 0 < gamma <= 1, l >= 0, xP != xE. At l = 0 it is dominance_contact itself. A captured
/// state (|xE - xP| <= l, the oval shrunk to xE) gets the limit B_l = dist(xE, Omega).
CaptureContact capture_contact(const Target& target, const Vec2& pursuer, const Vec2& evader, double gamma, double l);

/// Throws tptdg::Error unless l is finite and >= 0.
void validate_capture_radius(double l);
/// Throws tptdg::Error unless l is finite, >= 0 and below |xE - xP| (a radius that covers the
/// evader has captured it before the game starts).
void validate_capture_radius(double l, const Vec2& pursuer, const Vec2& evader);

/// The barrier B_l = 0 for a fixed pursuer with capture radius l > 0, gamma < 1: for a boundary
/// point p with outward normal n the evader position whose oval touches the target at p,
/// xE = p - gamma (|p - xP| - l) e, e = gamma eP - lambda n, eP = (p - xP) / |p - xP|,
/// lambda = gamma eP . n + sqrt(gamma^2 (eP . n)^2 + 1 - gamma^2). Unset when |p - xP| <= l.
std::optional<Vec2> capture_barrier_point(const Vec2& p, const Vec2& n, const Vec2& pursuer, double gamma, double l);


}  // namespace tptdg
