#include "radial_curve.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "tptdg/error.hpp"
#include "tptdg/target.hpp"

namespace tptdg {
namespace {

constexpr double k_two_pi = 2.0 * std::numbers::pi;

Vec2 direction(double theta) { return {std::cos(theta), std::sin(theta)}; }

}  // namespace

RadialCurve::RadialCurve(const Target& target, const Vec2& origin, double typical_radius, RayStepBudget& budget)
    : target_(target), origin_(origin), typical_radius_(typical_radius) {
  constexpr int m = k_reference_samples;
  radii_.resize(m);
  double step = typical_radius / 32.0;
  for (int j = 0; j < m; ++j) {
    const double theta = k_two_pi * j / m;
    const std::optional<double> r = first_ray_crossing<2>(target_, origin_, direction(theta), step, k_max_radius, budget);
    if (!r) {
      std::ostringstream msg;
      const Vec2 u = direction(theta);
      msg.precision(3);
      msg << "target is unbounded: h stays <= 0 along the ray from (" << origin.x() << ", "
          << origin.y() << ") in direction (" << u.x() << ", " << u.y() << ") beyond distance "
          << k_max_radius << "; the target set {h <= 0} must be bounded";
      throw Error(msg.str());
    }
    radii_[j] = *r;
    step = *r / 32.0;
  }
  build(find_corners());
  // The reference holds the even steps j / m, refined in between: where each step starts.
  step_start_.resize(m);
  for (std::size_t i = 0; i < reference().size(); ++i) {
    const double x = reference()[i].s * m;
    if (x == std::floor(x)) step_start_[static_cast<int>(x)] = i;
  }
}

double RadialCurve::refine(const Vec2& u, double lo, double hi, double guess, Vec2* gradient) const {
  return refine_ray_crossing<2>(target_, origin_, u, lo, hi, guess, gradient);
}

double RadialCurve::interpolated_radius(double s) const {
  constexpr int m = k_reference_samples;
  const double x = wrap_parameter(s) * m;
  const int j = std::min(static_cast<int>(x), m - 1);
  const double f = x - j;
  return (1.0 - f) * radii_[j] + f * radii_[(j + 1) % m];
}

// The crossing of the ray at s, bracketed from the reference rays on either side: start just
// inside the nearer of their crossings and march out in steps finer than their difference, so
// the first crossing is found even where the set is not star-shaped beyond it.
double RadialCurve::crossing_near(double s, Vec2* gradient) const {
  constexpr int m = k_reference_samples;
  const double x = wrap_parameter(s) * m;
  const int j = std::min(static_cast<int>(x), m - 1);
  const double r0 = radii_[j], r1 = radii_[(j + 1) % m];
  const Vec2 u = direction(k_two_pi * wrap_parameter(s));
  auto g = [&](double t) { return target_.h(origin_ + t * u); };
  const double guess = interpolated_radius(s);
  if (convex_) {
    // A convex part is crossed once by every ray: any bracket will do, so grow one around the
    // interpolated radius (usually two evaluations) instead of marching out to it.
    for (double eps = 1e-6; eps < 5e-3; eps *= 16.0) {  // wider: march (below), as near a corner
      const double lo = guess * (1.0 - eps), hi = guess * (1.0 + eps);
      if (g(lo) < 0.0 && g(hi) >= 0.0) return refine(u, lo, hi, guess, gradient);
    }
  }
  double lo = std::min(r0, r1) * (1.0 - 1e-4);
  while (g(lo) >= 0.0) lo *= 0.5;  // only where the part bends inward between the rays
  double stride = (std::abs(r1 - r0) + 1e-4 * std::max(r0, r1)) / 4.0;
  double hi = lo + stride;
  for (int k = 0; g(hi) < 0.0; ++k) {
    // Construction proved the part bounded; the cap only guards against a NaN-valued h.
    if (hi > k_max_radius) return guess;
    lo = hi;
    if (k > 64) stride *= 2.0;
    hi += stride;
  }
  return refine(u, lo, hi, guess, gradient);
}

BoundaryPoint RadialCurve::at(double s) const {
  s = wrap_parameter(s);
  const double theta = k_two_pi * s;
  Vec2 g = Vec2::Zero();
  const Vec2 p = origin_ + crossing_near(s, &g) * direction(theta);
  const double gn = g.norm();
  // At a singular point (grad h = 0) the radial direction stands in for the normal.
  return {p, gn > 0.0 ? Vec2(g / gn) : direction(theta)};
}

// For a convex part the two reference points around q's direction bound the crossing of its ray:
// it lies beyond their chord and within both tangent lines. Only between the two bounds is the
// crossing found by root finding (near the boundary, and near a tip or corner between the points).
bool RadialCurve::contains(const Vec2& q, double tolerance) const {
  const Vec2 d = q - origin_;
  const double r = d.norm();
  if (r == 0.0) return true;
  // Farther than tolerance * r outside the bounding disk: farther than that from every point.
  if ((q - bounding_disk().first).norm() > bounding_disk().second + std::abs(tolerance) * r) return false;
  const Vec2 u = d / r;
  double theta = std::atan2(d.y(), d.x());
  if (theta < 0.0) theta += k_two_pi;
  const double s = wrap_parameter(theta / k_two_pi);
  const auto& ref = reference();
  std::size_t i = step_start_[std::min(static_cast<int>(s * k_reference_samples), k_reference_samples - 1)];
  while (i + 1 < ref.size() && ref[i + 1].s <= s) ++i;
  const BoundarySample& a = ref[i];
  const BoundarySample& b = ref[(i + 1) % ref.size()];
  const Vec2 chord = b.point - a.point;
  const double across = cross(u, chord);
  const double lower = across != 0.0 ? cross(a.point - origin_, chord) / across : 0.0;
  if (r <= lower * (1.0 + tolerance)) return true;
  double upper = std::numeric_limits<double>::infinity();
  for (const BoundarySample* p : {&a, &b}) {
    const double facing = p->normal.dot(u);
    if (facing > 0.0) upper = std::min(upper, p->normal.dot(p->point - origin_) / facing);
  }
  if (r > upper * (1.0 + tolerance)) return false;
  return r <= crossing_near(s, nullptr) * (1.0 + tolerance);
}

// Singular points: where |grad h| along the boundary drops to (near) zero. The sampled minimum
// is refined by Newton's method on grad h = 0 (linear convergence at a degenerate point is fine),
// and the normals two reference rays away on either side bound the normal cone: any outward
// normal between them is checked against the global projection where it matters.
std::vector<Corner> RadialCurve::find_corners() const {
  constexpr int m = k_reference_samples;
  std::vector<Vec2> points(m);
  std::vector<double> grad(m);
  for (int j = 0; j < m; ++j) {
    points[j] = origin_ + radii_[j] * direction(k_two_pi * j / m);
    grad[j] = target_.first_order_jet(points[j]).gradient.norm();
  }
  std::vector<double> sorted = grad;
  std::nth_element(sorted.begin(), sorted.begin() + m / 2, sorted.end());
  const double median = sorted[m / 2];
  const double spacing = k_two_pi * typical_radius_ / m;

  std::vector<Corner> corners;
  for (int j = 0; j < m; ++j) {
    const double prev = grad[(j + m - 1) % m], next = grad[(j + 1) % m];
    if (!(grad[j] <= prev && grad[j] < next && grad[j] < 0.05 * median)) continue;
    Vec2 z = points[j];
    for (int iteration = 0; iteration < 100; ++iteration) {
      const Jet jz = target_.jet(z);
      if (jz.gradient.norm() == 0.0 || !(std::abs(jz.hessian.determinant()) > 0.0)) break;
      const Vec2 step = -jz.hessian.inverse() * jz.gradient;
      if (!is_finite(step)) break;
      z += step;
      if (step.norm() <= 1e-16 * typical_radius_) break;
    }
    const Jet jz = target_.jet(z);
    if (!(jz.gradient.norm() <= 1e-9 * median) || (z - points[j]).norm() > 4.0 * spacing ||
        std::abs(jz.value) > 1e-9 * median * typical_radius_) {
      continue;
    }
    const Vec2 d = z - origin_;
    double theta = std::atan2(d.y(), d.x());
    if (theta < 0.0) theta += k_two_pi;
    corners.push_back({wrap_parameter(theta / k_two_pi), z, at((j - 2.0) / m).normal,
                       at((j + 2.0) / m).normal});
  }
  const std::vector<Corner> kinks = find_kinks(corners);
  corners.insert(corners.end(), kinks.begin(), kinks.end());
  std::sort(corners.begin(), corners.end(), [](const Corner& x, const Corner& y) { return x.s < y.s; });
  // One corner can be found from two neighbouring rays: keep it once, with the whole cone.
  std::vector<Corner> distinct;
  for (const Corner& c : corners) {
    if (!distinct.empty() && (distinct.back().point - c.point).norm() <= 1e-9 * typical_radius_) {
      distinct.back().normal_after = c.normal_after;
    } else {
      distinct.push_back(c);
    }
  }
  if (distinct.size() > 1 && (distinct.back().point - distinct.front().point).norm() <= 1e-9 * typical_radius_) {
    distinct.front().normal_before = distinct.back().normal_before;
    distinct.pop_back();
  }
  return distinct;
}

// Kinks: where grad h jumps without vanishing (the vertices of abs(x) + abs(y) - 1). Between
// neighbouring rays a smooth curve's normal turns by its curvature times the spacing, so halving
// the interval halves the turn; at a kink the whole turn stays in whichever half holds it. An
// interval turning by more than a few degrees is bisected towards the larger turn, and is a kink
// if, 2^-40 of a ray spacing wide, it still holds most of its turn.
std::vector<Corner> RadialCurve::find_kinks(const std::vector<Corner>& singular) const {
  constexpr int m = k_reference_samples;
  constexpr double k_min_turn = 0.05;  // radians; a smooth part turns by ~2 pi / m between rays
  std::vector<Vec2> normals(m);
  for (int j = 0; j < m; ++j) normals[j] = at(static_cast<double>(j) / m).normal;
  std::vector<Corner> kinks;
  for (int j = 0; j < m; ++j) {
    const double whole = turn_angle(normals[j], normals[(j + 1) % m]);
    if (!(whole > k_min_turn)) continue;
    const double s0 = static_cast<double>(j) / m;
    // A singular point (grad h = 0) turns the normal too, and is a corner already.
    const bool known = std::any_of(singular.begin(), singular.end(), [&](const Corner& c) {
      const double d = std::abs(wrap_parameter(c.s - s0 + 0.5) - 0.5);
      return d < 3.0 / m;
    });
    if (known) continue;
    double a = s0, b = s0 + 1.0 / m;
    Vec2 na = normals[j], nb = normals[(j + 1) % m];
    for (int i = 0; i < 40; ++i) {
      const double mid = 0.5 * (a + b);
      const Vec2 nm = at(mid).normal;
      if (turn_angle(na, nm) >= turn_angle(nm, nb)) {
        b = mid;
        nb = nm;
      } else {
        a = mid;
        na = nm;
      }
    }
    if (!(turn_angle(na, nb) > 0.5 * whole)) continue;  // the turn spread out: smooth, just curved
    const double s = wrap_parameter(b);
    kinks.push_back({s, at(s).point, at(s - 2.0 / m).normal, at(s + 2.0 / m).normal});
  }
  return kinks;
}

}  // namespace tptdg
