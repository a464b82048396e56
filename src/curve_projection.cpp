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
  // A block's key orders the blocks by how low their samples may lie; may_reach says whether a
  // sample of the block (key, radius) could lie at a level <= `level`.
  double block_key(const BoundaryCurve::SampleBlock& b) const { return (b.centre - c).squaredNorm(); }
  static bool may_reach(double key, double radius, double level) { return key <= (level + radius) * (level + radius); }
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
  double block_key(const BoundaryCurve::SampleBlock& b) const { return level_at(b.centre); }
  static bool may_reach(double key, double radius, double level) { return key - radius <= level; }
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

// The point at tau in [-1, 1] on the parabola through a, b, c (at -1, 0, 1).
Vec2 parabola_point(const Vec2& a, const Vec2& b, const Vec2& c, double tau) {
  return b + 0.5 * tau * (c - a) + 0.5 * tau * tau * (a - 2.0 * b + c);
}

// A start for Newton at the sampled local minimum i: the lowest reference point between the
// samples on either side, and the root of the parabola through the objective's slopes along the
// curve (from the stored normals) there and at its two neighbours, the point interpolated the
// same way. Third order in the reference spacing (about 5e-8 on the paper's quartic, against
// 4e-4 from the parabola through three samples' values), so Newton takes one step fewer.
template <class Objective>
Vec2 reference_seed(const BoundaryCurve& curve, const Objective& objective, int i) {
  constexpr int n = BoundaryCurve::k_seed_samples;
  const auto& ref = curve.reference();
  const int m = static_cast<int>(ref.size());
  const auto wrap = [m](int j) { return j < 0 ? j + m : (j >= m ? j - m : j); };
  const int j0 = curve.sample_reference()[(i + n - 1) % n];
  int j1 = curve.sample_reference()[(i + 1) % n];
  if (j1 <= j0) j1 += m;
  int jb = j0;
  double lowest = std::numeric_limits<double>::infinity();
  for (int j = j0; j <= j1; ++j) {
    const Vec2& p = ref[wrap(j)].point;
    const double w = objective.scan(p.x(), p.y());
    if (w < lowest) {
      lowest = w;
      jb = j;
    }
  }
  jb = wrap(jb);
  const BoundarySample& a = ref[wrap(jb - 1)];
  const BoundarySample& b = ref[jb];
  const BoundarySample& c = ref[wrap(jb + 1)];
  const auto slope = [&objective](const BoundarySample& r) {
    return objective.jet(r.point).gradient.dot(Vec2(-r.normal.y(), r.normal.x()));
  };
  const double ga = slope(a), gb = slope(b), gc = slope(c);
  const double d1 = 0.5 * (gc - ga), d2 = 0.5 * (ga - 2.0 * gb + gc);
  // The root of gb + d1 t + d2 t^2 nearest 0: the linear one, then one Newton step.
  double tau = 0.0;
  if (d1 != 0.0) {
    tau = -gb / d1;
    const double dq = d1 + 2.0 * tau * d2;
    if (dq != 0.0) tau -= tau * tau * d2 / dq;
  }
  tau = std::isfinite(tau) ? std::clamp(tau, -1.0, 1.0) : 0.0;  // beyond the neighbours: a corner
  return parabola_point(a.point, b.point, c.point, tau);
}

// The minimum of the objective along one curve: seeded from the curve's samples, refined by
// Newton's method on the optimality system and, where Newton cannot certify its answer (near a
// singular boundary point), by golden section on the curve parameter (slow, but needs no
// derivatives, so it also finds a minimiser at a corner).
// Every refined local minimum is also appended to `minima` when given.
//
// The scan reads only the blocks of samples whose disk comes within two spacings of the lowest
// sampled level (SeedScan::blocks): the block tried first bounds that level from above, and every
// other sample lies beyond the reach below, so the lowest sample, the seeds and their neighbours'
// values are those of the scan of every sample, and so is the answer, bit for bit.
template <class Objective>
CurveProjection minimise_on_curve(const Target& target, const BoundaryCurve& curve, const Objective& objective,
                                  SeedScan seed_scan, std::vector<CurveProjection>* minima = nullptr) {
  const auto& samples = curve.samples();
  constexpr int n = BoundaryCurve::k_seed_samples, block = BoundaryCurve::k_seed_block;
  constexpr int block_count = n / block;
  const auto& blocks = curve.sample_blocks();
  const double* xs = curve.sample_xs().data();
  const double* ys = curve.sample_ys().data();
  const double spacing = curve.length() / n;
  const double scale = curve.bounding_disk().second + objective.reach(curve);
  const double tolerance = 1e-11 * scale;  // a Newton step this short leaves ~1e-22 (quadratic)

  std::array<double, n> v;  // read only in visited blocks
  std::array<bool, block_count> visited{};
  double lowest = std::numeric_limits<double>::infinity();
  const auto visit = [&](int b) {
    static_assert(block == 8);
    double* w = v.data() + b * block;
    for (int i = 0; i < block; ++i) w[i] = objective.scan(xs[b * block + i], ys[b * block + i]);
    // A tree of minima, not a chain: the same value, in a third of the latency.
    const double m = std::min(std::min(std::min(w[0], w[1]), std::min(w[2], w[3])),
                              std::min(std::min(w[4], w[5]), std::min(w[6], w[7])));
    lowest = std::min(lowest, m);
    visited[b] = true;
  };
  std::array<double, block_count> key;
  for (int b = 0; b < block_count; ++b) key[b] = objective.block_key(blocks[b]);
  int first = 0;
  for (int b = 1; b < block_count; ++b) first = key[b] < key[first] ? b : first;
  visit(first);
  // Widened past rounding: a block visited needlessly changes nothing.
  const double reach_above = Objective::level(lowest) + 2.0 * spacing;
  const double cut = reach_above + 1e-12 * (std::abs(reach_above) + scale);
  for (int b = 0; b < block_count; ++b) {
    if (!visited[b] && (seed_scan == SeedScan::every_sample || Objective::may_reach(key[b], blocks[b].radius, cut))) visit(b);
  }
  const auto value = [&](int i) { return visited[i / block] ? v[i] : objective.scan(xs[i], ys[i]); };
  const double level_min = Objective::level(lowest);

  // Every sampled local minimum that could hide the minimiser is refined (one for a convex
  // part, more for a curve that bends inward).
  CurveProjection best{samples[0].point, std::numeric_limits<double>::infinity()};
  const double reach = Objective::scanned(level_min + 2.0 * spacing);
  for (int i = 0; i < n; ++i) {
    if (!visited[i / block]) {  // every sample of it lies beyond the reach
      i += block - 1;
      continue;
    }
    if (v[i] > reach) continue;  // most samples: too far to hide the minimiser
    const double prev = value((i + n - 1) % n), next = value((i + 1) % n);
    if (!(v[i] <= prev && v[i] <= next)) continue;
    const double li = Objective::level(v[i]);
    // Near a corner the reference normals turn too fast for their slopes to interpolate: there
    // Newton starts from the vertex of the parabola through the three samples' values, the
    // points interpolated the same way.
    const bool near_corner = std::any_of(curve.corners().begin(), curve.corners().end(), [&](const Corner& k) {
      return (k.point - samples[i].point).norm() <= 3.0 * spacing;
    });
    Vec2 z;
    if (near_corner) {
      const Vec2& pa = samples[(i + n - 1) % n].point;
      const Vec2& pb = samples[i].point;
      const Vec2& pc = samples[(i + 1) % n].point;
      const double curvature = prev - 2.0 * v[i] + next;
      const double tau = curvature > 0.0 ? std::clamp(0.5 * (prev - next) / curvature, -1.0, 1.0) : 0.0;
      z = parabola_point(pa, pb, pc, tau);
    } else {
      z = reference_seed(curve, objective, i);
    }
    // Near a singular point Newton's local model is poor: keep its steps short of the corner.
    double max_step = 2.0 * spacing;
    for (const Corner& k : curve.corners()) max_step = std::min(max_step, 0.5 * (k.point - z).norm());
    std::optional<Vec2> refined = newton_on_boundary(target, objective, z, max_step, tolerance);
    if (refined && objective.level_at(*refined) > li + tolerance) refined.reset();
    // A corner whose normal cone holds the objective's direction is a local minimiser where
    // Newton, needing a smooth boundary, cannot go.
    for (const Corner& k : curve.corners()) {
      if ((k.point - samples[i].point).norm() > 3.0 * spacing || !in_normal_cone(k, objective.outward(k.point))) continue;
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

CurveProjection project_onto_curve(const Target& target, const BoundaryCurve& curve, const Vec2& c,
                                   SeedScan seed_scan) {
  return minimise_on_curve(target, curve, NearestPoint{c}, seed_scan);
}

Support support_of_curve(const Target& target, const BoundaryCurve& curve, const Vec2& n, SeedScan seed_scan) {
  const CurveProjection m = minimise_on_curve(target, curve, SupportPoint{n}, seed_scan);
  return {m.point, -m.distance};
}

Projection project_onto_boundary(const Target& target, const Vec2& c, SeedScan seed_scan) {
  if (target.h(c) <= 0.0) return {c, 0.0, true};
  Projection best{c, std::numeric_limits<double>::infinity(), false};
  for (const auto& curve : target.boundary()) {
    const auto& [centre, radius] = curve->bounding_disk();
    if ((c - centre).norm() - radius >= best.distance) continue;  // this part cannot be nearer
    const CurveProjection p = project_onto_curve(target, *curve, c, seed_scan);
    if (p.distance < best.distance) best = {p.point, p.distance, false};
  }
  return best;
}

std::vector<Vec2> nearest_points_of_boundary(const Target& target, const Vec2& c, double tolerance,
                                             SeedScan seed_scan) {
  if (target.h(c) <= 0.0) return {c};
  std::vector<CurveProjection> minima;
  for (const auto& curve : target.boundary()) minimise_on_curve(target, *curve, NearestPoint{c}, seed_scan, &minima);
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

Support support_of_boundary(const Target& target, const Vec2& n, SeedScan seed_scan) {
  Support best{target.interior_point(), -std::numeric_limits<double>::infinity()};
  for (const auto& curve : target.boundary()) {
    const auto& [centre, radius] = curve->bounding_disk();
    if (n.dot(centre) + radius <= best.value) continue;  // this part cannot reach further
    const Support s = support_of_curve(target, *curve, n, seed_scan);
    if (s.value > best.value) best = s;
  }
  return best;
}

}  // namespace tptdg
