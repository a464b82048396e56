#include "curve_projection.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "boundary_newton.hpp"
#include "golden_section.hpp"

namespace tptdg {
namespace {

// Newton's method for the nearest point: a stationary point of |z - c|^2 / 2 on the boundary
// whose outward normal points at c.
std::optional<Vec2> newton_projection(const Target& target, const Vec2& c, const Vec2& z,
                                      double max_step, double tolerance) {
  const auto phi = [&c](const Vec2& p) { return Jet{0.5 * (p - c).squaredNorm(), p - c, Mat2::Identity()}; };
  const auto result = boundary_newton(target, phi, z, max_step, tolerance);
  // The step was tiny, so the last gradient still tells the side of the normal.
  if (!result || result->target_gradient.dot(c - result->point) <= 0.0) return std::nullopt;
  return result->point;
}

// Golden section on the curve parameter: slow, but needs no derivatives, so it also finds a
// nearest point at a corner.
double golden_projection(const BoundaryCurve& curve, const Vec2& c, double a, double b) {
  return golden_section_minimum([&](double s) { return (curve.at(s).point - c).squaredNorm(); }, a, b);
}

// True when direction d lies in the corner's cone, turning counter-clockwise from
// normal_before to normal_after.
bool in_normal_cone(const Corner& k, const Vec2& d) {
  const double span = std::atan2(cross(k.normal_before, k.normal_after), k.normal_before.dot(k.normal_after));
  const double at = std::atan2(cross(k.normal_before, d), k.normal_before.dot(d));
  const auto wrap = [](double a) { return a < 0.0 ? a + 2.0 * std::numbers::pi : a; };
  return wrap(at) <= wrap(span);
}

}  // namespace

CurveProjection project_onto_curve(const Target& target, const BoundaryCurve& curve, const Vec2& c) {
  const auto& samples = curve.samples();
  constexpr int n = BoundaryCurve::k_seed_samples;
  std::array<double, n> d2;
  const double* xs = curve.sample_xs().data();
  const double* ys = curve.sample_ys().data();
  for (int i = 0; i < n; ++i) d2[i] = (xs[i] - c.x()) * (xs[i] - c.x()) + (ys[i] - c.y()) * (ys[i] - c.y());
  const double spacing = curve.length() / n;
  const double scale = curve.bounding_disk().second + (c - curve.bounding_disk().first).norm();
  const double tolerance = 1e-11 * scale;  // a Newton step this short leaves ~1e-22 (quadratic)
  const double d_min = std::sqrt(*std::min_element(d2.begin(), d2.end()));

  // Every sampled local minimum that could hide the nearest point is refined (one for a convex
  // part, more for a curve that bends inward).
  CurveProjection best{samples[0].point, std::numeric_limits<double>::infinity()};
  const double reach = (d_min + 2.0 * spacing) * (d_min + 2.0 * spacing);
  for (int i = 0; i < n; ++i) {
    if (d2[i] > reach) continue;  // most samples: too far to hide the nearest point
    const double prev = d2[(i + n - 1) % n], next = d2[(i + 1) % n];
    if (!(d2[i] <= prev && d2[i] <= next)) continue;
    const double di = std::sqrt(d2[i]);
    // Start from the vertex of the parabola through the three squared distances around the
    // sampled minimum, interpolating the points the same way: much closer than the sample.
    const Vec2& pa = samples[(i + n - 1) % n].point;
    const Vec2& pb = samples[i].point;
    const Vec2& pc = samples[(i + 1) % n].point;
    const double curvature = prev - 2.0 * d2[i] + next;
    const double tau = curvature > 0.0 ? std::clamp(0.5 * (prev - next) / curvature, -1.0, 1.0) : 0.0;
    const Vec2 z = pb + 0.5 * tau * (pc - pa) + 0.5 * tau * tau * (pa - 2.0 * pb + pc);
    // Near a singular point Newton's local model is poor: keep its steps short of the corner.
    double max_step = 2.0 * spacing;
    for (const Corner& k : curve.corners()) max_step = std::min(max_step, 0.5 * (k.point - z).norm());
    std::optional<Vec2> refined = newton_projection(target, c, z, max_step, tolerance);
    if (refined && (*refined - c).norm() > di + tolerance) refined.reset();
    // A corner whose normal cone holds the direction to c is a local nearest point where Newton,
    // needing a smooth boundary, cannot go.
    for (const Corner& k : curve.corners()) {
      const Vec2 d = c - k.point;
      if ((k.point - pb).norm() > 3.0 * spacing || !in_normal_cone(k, d)) continue;
      if (!refined || d.norm() < (*refined - c).norm()) refined = k.point;
    }
    if (!refined) {
      const double s0 = samples[(i + n - 1) % n].s, s1 = samples[(i + 1) % n].s;
      const double s = golden_projection(curve, c, s0, s1 < s0 ? s1 + 1.0 : s1);
      refined = curve.at(s).point;
    }
    const double d = (*refined - c).norm();
    if (d < best.distance) best = {*refined, d};
  }
  return best;
}

Projection project_onto_boundary(const Target& target, const Vec2& c) {
  if (target.h(c) <= 0.0) return {c, 0.0, true};
  Projection best{c, std::numeric_limits<double>::infinity(), false};
  for (const auto& curve : target.boundary()) {
    const auto& [centre, radius] = curve->bounding_disk();
    if ((c - centre).norm() - radius >= best.distance) continue;  // this part cannot be nearer
    const CurveProjection p = project_onto_curve(target, *curve, c);
    if (p.distance < best.distance) best = {p.point, p.distance, false};
  }
  return best;
}

}  // namespace tptdg
