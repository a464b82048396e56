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

// What a search along a boundary curve minimises. `scan(x, y)` is the value at a sample, whose
// `level` (a function of it) is 1-Lipschitz in the point, so a sample more than two spacings above
// the lowest level cannot hide the minimum; `jet` is the smooth objective for Newton, and a local
// minimiser's outward normal points along `outward(z)` (so a corner is one when that direction
// lies in its normal cone).
struct NearestPoint {  // |z - c|: the projection of c
  Vec2 c;
  double scan(double x, double y) const { return (x - c.x()) * (x - c.x()) + (y - c.y()) * (y - c.y()); }
  static double level(double scanned) { return std::sqrt(scanned); }
  static double scanned(double level) { return level * level; }
  double level_at(const Vec2& z) const { return (z - c).norm(); }
  Jet jet(const Vec2& z) const { return {0.5 * (z - c).squaredNorm(), z - c, Mat2::Identity()}; }
  Vec2 outward(const Vec2& z) const { return c - z; }
  double reach(const BoundaryCurve& curve) const { return (c - curve.bounding_disk().first).norm(); }
};

struct SupportPoint {  // -n . z: the support point in the unit direction n
  Vec2 n;
  double scan(double x, double y) const { return -(n.x() * x + n.y() * y); }
  static double level(double scanned) { return scanned; }
  static double scanned(double level) { return level; }
  double level_at(const Vec2& z) const { return -n.dot(z); }
  Jet jet(const Vec2& /*z*/) const { return {0.0, -n, Mat2::Zero()}; }
  Vec2 outward(const Vec2& /*z*/) const { return n; }
  double reach(const BoundaryCurve& /*curve*/) const { return 0.0; }
};

// Newton's method for a stationary point of the objective on the boundary whose outward normal
// points along objective.outward.
template <class Objective>
std::optional<Vec2> newton_on_boundary(const Target& target, const Objective& objective, const Vec2& z,
                                       double max_step, double tolerance) {
  const auto phi = [&objective](const Vec2& p) { return objective.jet(p); };
  const auto result = boundary_newton(target, phi, z, max_step, tolerance);
  // The step was tiny, so the last gradient still tells the side of the normal.
  if (!result || result->target_gradient.dot(objective.outward(result->point)) <= 0.0) return std::nullopt;
  return result->point;
}

// True when direction d lies in the corner's cone, turning counter-clockwise from
// normal_before to normal_after.
bool in_normal_cone(const Corner& k, const Vec2& d) {
  const double span = std::atan2(cross(k.normal_before, k.normal_after), k.normal_before.dot(k.normal_after));
  const double at = std::atan2(cross(k.normal_before, d), k.normal_before.dot(d));
  const auto wrap = [](double a) { return a < 0.0 ? a + 2.0 * std::numbers::pi : a; };
  return wrap(at) <= wrap(span);
}

// The minimum of the objective along one curve: seeded from the curve's samples, refined by
// Newton's method on the optimality system and, where Newton cannot certify its answer (near a
// singular boundary point), by golden section on the curve parameter (slow, but needs no
// derivatives, so it also finds a minimiser at a corner).
// Every refined local minimum is also appended to `minima` when given.
template <class Objective>
CurveProjection minimise_on_curve(const Target& target, const BoundaryCurve& curve, const Objective& objective,
                                  std::vector<CurveProjection>* minima = nullptr) {
  const auto& samples = curve.samples();
  constexpr int n = BoundaryCurve::k_seed_samples;
  std::array<double, n> v;
  const double* xs = curve.sample_xs().data();
  const double* ys = curve.sample_ys().data();
  for (int i = 0; i < n; ++i) v[i] = objective.scan(xs[i], ys[i]);
  const double spacing = curve.length() / n;
  const double scale = curve.bounding_disk().second + objective.reach(curve);
  const double tolerance = 1e-11 * scale;  // a Newton step this short leaves ~1e-22 (quadratic)
  const double level_min = Objective::level(*std::min_element(v.begin(), v.end()));

  // Every sampled local minimum that could hide the minimiser is refined (one for a convex
  // part, more for a curve that bends inward).
  CurveProjection best{samples[0].point, std::numeric_limits<double>::infinity()};
  const double reach = Objective::scanned(level_min + 2.0 * spacing);
  for (int i = 0; i < n; ++i) {
    if (v[i] > reach) continue;  // most samples: too far to hide the minimiser
    const double prev = v[(i + n - 1) % n], next = v[(i + 1) % n];
    if (!(v[i] <= prev && v[i] <= next)) continue;
    const double li = Objective::level(v[i]);
    // Start from the vertex of the parabola through the three values around the sampled
    // minimum, interpolating the points the same way: much closer than the sample.
    const Vec2& pa = samples[(i + n - 1) % n].point;
    const Vec2& pb = samples[i].point;
    const Vec2& pc = samples[(i + 1) % n].point;
    const double curvature = prev - 2.0 * v[i] + next;
    const double tau = curvature > 0.0 ? std::clamp(0.5 * (prev - next) / curvature, -1.0, 1.0) : 0.0;
    const Vec2 z = pb + 0.5 * tau * (pc - pa) + 0.5 * tau * tau * (pa - 2.0 * pb + pc);
    // Near a singular point Newton's local model is poor: keep its steps short of the corner.
    double max_step = 2.0 * spacing;
    for (const Corner& k : curve.corners()) max_step = std::min(max_step, 0.5 * (k.point - z).norm());
    std::optional<Vec2> refined = newton_on_boundary(target, objective, z, max_step, tolerance);
    if (refined && objective.level_at(*refined) > li + tolerance) refined.reset();
    // A corner whose normal cone holds the objective's direction is a local minimiser where
    // Newton, needing a smooth boundary, cannot go.
    for (const Corner& k : curve.corners()) {
      if ((k.point - pb).norm() > 3.0 * spacing || !in_normal_cone(k, objective.outward(k.point))) continue;
      if (!refined || objective.level_at(k.point) < objective.level_at(*refined)) refined = k.point;
    }
    if (!refined) {
      const double s0 = samples[(i + n - 1) % n].s, s1 = samples[(i + 1) % n].s;
      const auto along = [&](double s) {
        const Vec2 p = curve.at(s).point;
        return objective.scan(p.x(), p.y());
      };
      refined = curve.at(golden_section_minimum(along, s0, s1 < s0 ? s1 + 1.0 : s1)).point;
    }
    const double level = objective.level_at(*refined);
    if (minima) minima->push_back({*refined, level});
    if (level < best.distance) best = {*refined, level};
  }
  return best;
}

}  // namespace

CurveProjection project_onto_curve(const Target& target, const BoundaryCurve& curve, const Vec2& c) {
  return minimise_on_curve(target, curve, NearestPoint{c});
}

Support support_of_curve(const Target& target, const BoundaryCurve& curve, const Vec2& n) {
  const CurveProjection m = minimise_on_curve(target, curve, SupportPoint{n});
  return {m.point, -m.distance};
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

std::vector<Vec2> nearest_points_of_boundary(const Target& target, const Vec2& c, double tolerance) {
  if (target.h(c) <= 0.0) return {c};
  std::vector<CurveProjection> minima;
  for (const auto& curve : target.boundary()) minimise_on_curve(target, *curve, NearestPoint{c}, &minima);
  double nearest = std::numeric_limits<double>::infinity();
  for (const auto& m : minima) nearest = std::min(nearest, m.distance);
  // Two seeds can refine to the same point: points closer than this are one.
  const double same = 1e-6 * target.size();
  std::vector<Vec2> out;
  for (const auto& m : minima) {
    if (m.distance > nearest + tolerance) continue;
    if (std::none_of(out.begin(), out.end(), [&](const Vec2& q) { return (q - m.point).norm() <= same; })) out.push_back(m.point);
  }
  return out;
}

Support support_of_boundary(const Target& target, const Vec2& n) {
  Support best{target.interior_point(), -std::numeric_limits<double>::infinity()};
  for (const auto& curve : target.boundary()) {
    const auto& [centre, radius] = curve->bounding_disk();
    if (n.dot(centre) + radius <= best.value) continue;  // this part cannot reach further
    const Support s = support_of_curve(target, *curve, n);
    if (s.value > best.value) best = s;
  }
  return best;
}

}  // namespace tptdg
