// A target in space given by h(x, y, z) as text (docs/math.md, "Expression targets in space"):
// its surface traced along the rays from an interior point to the vertices of a geodesic sphere
// (the table), the load-time checks on it, and the projection and support points, seeded from
// the table and refined by Newton's method on the optimality (KKT) system.

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>

#include "interior_search.hpp"
#include "ray_crossing.hpp"
#include "target_checks.hpp"
#include "tptdg/error.hpp"
#include "tptdg/expression.hpp"
#include "tptdg/format.hpp"
#include "tptdg/limits.hpp"
#include "tptdg/surface_mesh.hpp"
#include "tptdg/target3.hpp"

namespace tptdg {
namespace {

constexpr double k_max_radius = 1e7;  // as in the plane (RadialCurve)
// The march steps of the table's rays (ray_step_budget: for an h of up to 100 characters), and of
// one query's ray: 25 times what the superellipsoid example's table takes (450,000), 3 times a
// cube's (4.2 million, its edges).
constexpr long k_table_steps = 12'000'000;
constexpr long k_query_steps = 200'000;
constexpr int k_table_frequency = 32;  // 10242 rays, about 1.1 degrees apart
constexpr int k_block_frequency = 4;   // the table is read in 162 blocks
// An edge of the table across which the normal turns by more than this is searched for a crease.
constexpr double k_crease_turn = 0.25;
constexpr int k_max_crease_searches = 32;

// The directions of the table and of its blocks, shared by every target.
struct Directions {
  TriangleMesh table = geodesic_sphere(k_table_frequency);
  TriangleMesh blocks = geodesic_sphere(k_block_frequency);
  std::vector<std::vector<int>> neighbours = vertex_neighbours(table);
  std::vector<int> order;  // the table's vertices block by block
  std::vector<int> block_start;  // block b holds order[block_start[b] .. block_start[b + 1])
  std::vector<int> coarse;  // the table's vertex at each block direction (a finer geodesic sphere holds the coarser's)
  Directions() {
    const int n = static_cast<int>(table.vertices.size()), m = static_cast<int>(blocks.vertices.size());
    std::vector<std::vector<int>> members(m);
    for (int i = 0; i < n; ++i) {
      int nearest = 0;
      for (int b = 1; b < m; ++b) {
        if (table.vertices[i].dot(blocks.vertices[b]) > table.vertices[i].dot(blocks.vertices[nearest])) nearest = b;
      }
      members[nearest].push_back(i);
    }
    for (const auto& list : members) {
      block_start.push_back(static_cast<int>(order.size()));
      order.insert(order.end(), list.begin(), list.end());
    }
    block_start.push_back(n);
    for (const Vec3& b : blocks.vertices) {
      int nearest = 0;
      for (int i = 1; i < n; ++i) nearest = table.vertices[i].dot(b) > table.vertices[nearest].dot(b) ? i : nearest;
      coarse.push_back(nearest);
    }
  }
};

const Directions& directions() {
  static const Directions d;
  return d;
}

// Two unit vectors orthogonal to the unit n and to each other.
std::pair<Vec3, Vec3> tangent_basis(const Vec3& n) {
  const Vec3 a = std::abs(n.x()) < 0.6 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 t1 = (a - a.dot(n) * n).normalized();
  return {t1, n.cross(t1)};
}

double angle_between(const Vec3& a, const Vec3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

// What the table search minimises over the surface, as in the plane (curve_projection.cpp):
// `scan` at a table point, a 1-Lipschitz `level` of it, the smooth objective's gradient and
// Hessian for Newton, and the direction a minimiser's outward normal takes.
struct NearestPoint {  // |z - c|: the projection of c
  Vec3 c;
  double scan(const Vec3& z) const { return (z - c).squaredNorm(); }
  static double level(double scanned) { return std::sqrt(scanned); }
  double level_at(const Vec3& z) const { return (z - c).norm(); }
  Vec3 gradient(const Vec3& z) const { return z - c; }
  static Mat3 hessian() { return Mat3::Identity(); }
  Vec3 outward(const Vec3& z) const { return c - z; }
  // Whether a block of centre m and radius r may hold a point at a level <= `level`.
  bool may_reach(const Vec3& m, double r, double level) const { return (m - c).norm() - r <= level; }
  double block_key(const Vec3& m) const { return (m - c).squaredNorm(); }
};

struct SupportPoint {  // -n . z: the support point in the unit direction n
  Vec3 n;
  double scan(const Vec3& z) const { return -n.dot(z); }
  static double level(double scanned) { return scanned; }
  double level_at(const Vec3& z) const { return -n.dot(z); }
  Vec3 gradient(const Vec3& /*z*/) const { return -n; }
  static Mat3 hessian() { return Mat3::Zero(); }
  Vec3 outward(const Vec3& /*z*/) const { return n; }
  bool may_reach(const Vec3& m, double r, double level) const { return -n.dot(m) - r <= level; }
  double block_key(const Vec3& m) const { return -n.dot(m); }
};

class ExpressionTarget3 final : public TargetSet<3> {
 public:
  ExpressionTarget3(ExpressionOf<3> e, const TargetOptionsOf<3>& options) : e_(std::move(e)) {
    const InteriorSearch<3> start = interior_point_of<3>(e_, options.interior_point);
    const Vec3 origin = start.point;
    const double scale = start.scale;
    trace(origin, scale);
    if (!options.interior_point) {
      // Rays from the centroid sample the body more evenly than rays from wherever h is smallest.
      const Vec3 c = centroid();
      if (e_.value(c) < 0.0 && in_main_part(c)) trace(c, mean_radius());
    }
    interior_ = origin_;
    measure();
    check();
    apply_target_options(options, warnings_, accepted_warnings_);
  }

  double h(const Vec3& z) const override { return e_.value(z); }
  JetOf<3> jet(const Vec3& z) const override { return e_.jet(z); }
  FirstOrderJetOf<3> first_order_jet(const Vec3& z) const override { return e_.first_order_jet(z); }
  std::string description() const override { return "h(x, y, z) = " + e_.text(); }

  ProjectionOf<3> project(const Vec3& c) const override {
    if (e_.value(c) <= 0.0) return {c, 0.0, true};
    const Vec3 p = minimise(NearestPoint{c}, size_ + (c - origin_).norm());
    return {p, (p - c).norm(), false};
  }

  SupportOf<3> support(const Vec3& n) const override {
    const Vec3 p = minimise(SupportPoint{n}, size_);
    return {p, n.dot(p)};
  }

 private:
  // The table: the first crossing of each ray from `origin`, in block order.
  void trace(const Vec3& origin, double typical_radius) {
    const Directions& d = directions();
    const int n = static_cast<int>(d.order.size());
    origin_ = origin;
    rays_.resize(n);
    points_.resize(n);
    normals_.resize(n);
    gradient_norms_.resize(n);
    radii_.resize(n);
    double step = typical_radius / 32.0;
    RayStepBudget budget = ray_step_budget(k_table_steps, e_.text().size());
    for (int k = 0; k < n; ++k) {
      const Vec3& u = d.table.vertices[d.order[k]];
      const std::optional<double> r = first_ray_crossing<3>(*this, origin, u, step, k_max_radius, budget);
      if (!r) {
        throw Error("target is unbounded: h stays <= 0 along the ray from " + format_point(origin, 3) +
                    " in direction " + format_point(u, 3) + " beyond distance " + format_number(k_max_radius) +
                    "; the target set {h <= 0} must be bounded");
      }
      rays_[k] = u;
      radii_[k] = *r;
      points_[k] = origin + *r * u;
      const Vec3 g = e_.first_order_jet(points_[k]).gradient;
      gradient_norms_[k] = g.norm();
      normals_[k] = gradient_norms_[k] > 0.0 ? Vec3(g / gradient_norms_[k]) : u;
      step = *r / 32.0;
    }
    // The neighbours in block order.
    std::vector<int> place(n);
    for (int k = 0; k < n; ++k) place[d.order[k]] = k;
    neighbours_.assign(n, {});
    for (int k = 0; k < n; ++k) {
      for (const int j : d.neighbours[d.order[k]]) neighbours_[k].push_back(place[j]);
    }
    coarse_.clear();
    for (const int c : d.coarse) coarse_.push_back(place[c]);
    triangles_.clear();
    for (const auto& t : d.table.triangles) triangles_.push_back({place[t[0]], place[t[1]], place[t[2]]});
  }

  double mean_radius() const { return std::accumulate(radii_.begin(), radii_.end(), 0.0) / static_cast<double>(radii_.size()); }

  // The volume centroid of the star-shaped polyhedron of the table (tetrahedra from the origin).
  Vec3 centroid() const {
    double volume = 0.0;
    Vec3 sum = Vec3::Zero();
    for (const auto& t : triangles_) {
      const Vec3 &a = points_[t[0]], &b = points_[t[1]], &c = points_[t[2]];
      const double v = (a - origin_).dot((b - origin_).cross(c - origin_));
      volume += v;
      sum += v * (origin_ + a + b + c);
    }
    return volume > 0.0 ? Vec3(sum / (4.0 * volume)) : origin_;
  }

  // True when the segment from the origin to q stays in {h <= 0} (q in the part the table
  // traces, for a part that is star-shaped about the origin).
  bool in_main_part(const Vec3& q) const {
    const double d = (q - origin_).norm();
    if (d == 0.0) return true;
    RayStepBudget budget{k_query_steps};
    const std::optional<double> r = first_ray_crossing<3>(*this, origin_, Vec3((q - origin_) / d), d / 32.0, d, budget);
    return !r || *r >= d * (1.0 - 1e-9);
  }

  // The size (a diameter), the table's spacing and its blocks.
  void measure() {
    const Directions& d = directions();
    const int n = static_cast<int>(points_.size());
    // Widest along the blocks' directions, then two rounds of "the point farthest from it".
    int a = 0, b = 0;
    double widest = -1.0;
    for (const Vec3& u : d.blocks.vertices) {
      int lo = 0, hi = 0;
      for (int k = 1; k < n; ++k) {
        if (u.dot(points_[k]) < u.dot(points_[lo])) lo = k;
        if (u.dot(points_[k]) > u.dot(points_[hi])) hi = k;
      }
      if (u.dot(points_[hi] - points_[lo]) > widest) widest = u.dot(points_[hi] - points_[lo]), a = lo, b = hi;
    }
    const auto farthest = [&](int from) {
      int best = 0;
      for (int k = 1; k < n; ++k) best = (points_[k] - points_[from]).squaredNorm() > (points_[best] - points_[from]).squaredNorm() ? k : best;
      return best;
    };
    size_ = (points_[a] - points_[b]).norm();
    for (int round = 0; round < 2; ++round) {
      a = farthest(b);
      size_ = std::max(size_, (points_[a] - points_[b]).norm());
      b = farthest(a);
      size_ = std::max(size_, (points_[a] - points_[b]).norm());
    }
    spacing_ = 0.0;
    for (int k = 0; k < n; ++k) {
      for (const int j : neighbours_[k]) spacing_ = std::max(spacing_, (points_[k] - points_[j]).norm());
    }
    blocks_.clear();
    for (std::size_t i = 0; i + 1 < d.block_start.size(); ++i) {
      Block block{Vec3::Zero(), 0.0, d.block_start[i], d.block_start[i + 1]};
      for (int k = block.begin; k < block.end; ++k) block.centre += points_[k];
      block.centre /= static_cast<double>(block.end - block.begin);
      for (int k = block.begin; k < block.end; ++k) block.radius = std::max(block.radius, (points_[k] - block.centre).norm());
      blocks_.push_back(block);
    }
  }

  // ---- The load-time checks (docs/math.md, "Expression targets in space"). ----

  void check() {
    const int n = static_cast<int>(points_.size());
    const double mean_gradient =
        std::accumulate(gradient_norms_.begin(), gradient_norms_.end(), 0.0) / static_cast<double>(n);
    std::vector<char> near_crease(n, 0);
    // grad h = 0 on the surface.
    const int flattest = static_cast<int>(std::min_element(gradient_norms_.begin(), gradient_norms_.end()) - gradient_norms_.begin());
    const bool singular = !(gradient_norms_[flattest] >= 1e-6 * mean_gradient);
    if (singular) {
      smooth_failure_ = true;
      warnings_.push_back(k_not_smooth + " at " + format_point(points_[flattest], 3, 1e-9 * size_) + ": grad h = 0 there");
    }
    for (int k = 0; k < n; ++k) near_crease[k] = !(gradient_norms_[k] >= 1e-6 * mean_gradient);
    find_creases(near_crease, singular);
    check_curvature(near_crease);
    check_star_shaped(near_crease);
    find_other_parts();
  }

  // Edges of the table across which the normal turns fast: bisected along the arc of directions,
  // always into the half that turns more; a turn that stays over a vanishing arc is a crease (an
  // edge or a corner, where grad h jumps), one that fades is a smooth bend.
  void find_creases(std::vector<char>& near_crease, bool singular) {
    std::vector<std::pair<double, std::pair<int, int>>> fast;
    for (int k = 0; k < static_cast<int>(points_.size()); ++k) {
      for (const int j : neighbours_[k]) {
        const double turn = angle_between(normals_[k], normals_[j]);
        if (k < j && turn > k_crease_turn) fast.push_back({turn, {k, j}});
        if (turn > k_crease_turn) near_crease[k] = 1;
      }
    }
    std::stable_sort(fast.begin(), fast.end(), [](const auto& p, const auto& q) { return p.first > q.first; });
    if (fast.size() > k_max_crease_searches) fast.resize(k_max_crease_searches);
    for (const auto& [turn, edge] : fast) {
      Vec3 lo = rays_[edge.first], hi = rays_[edge.second];
      Vec3 n_lo = normals_[edge.first], n_hi = normals_[edge.second];
      double hint = radii_[edge.first];
      Vec3 at = points_[edge.first];
      for (int halving = 0; halving < 40; ++halving) {
        const Vec3 mid = (lo + hi).normalized();
        const Vec3 p = point_along(mid, hint);
        const Vec3 g = e_.first_order_jet(p).gradient;
        const Vec3 n_mid = g.norm() > 0.0 ? Vec3(g.normalized()) : mid;
        if (angle_between(n_lo, n_mid) >= angle_between(n_mid, n_hi)) hi = mid, n_hi = n_mid;
        else lo = mid, n_lo = n_mid;
        hint = (p - origin_).norm();
        at = p;
      }
      const double left = angle_between(n_lo, n_hi);
      if (left > 0.1 && !singular) {
        smooth_failure_ = true;
        warnings_.push_back(k_not_smooth + " at " + format_point(at, 3, 1e-9 * size_) +
                            ": an edge or a corner, where the normal turns by " +
                            format_number(std::round(left * 180.0 / std::numbers::pi)) + " degrees");
        return;
      }
    }
  }

  // The surface's second fundamental form, the Hessian of h on the tangent plane over |grad h|,
  // must be positive semi-definite (its eigenvalues are the principal curvatures).
  void check_curvature(const std::vector<char>& near_crease) {
    double worst = 0.0;
    Vec3 worst_at = Vec3::Zero();
    for (int k = 0; k < static_cast<int>(points_.size()); ++k) {
      if (near_crease[k]) continue;
      const JetOf<3> j = e_.jet(points_[k]);
      const double g = j.gradient.norm();
      const auto [t1, t2] = tangent_basis(j.gradient / g);
      const double a = t1.dot(j.hessian * t1) / g, b = t1.dot(j.hessian * t2) / g, c = t2.dot(j.hessian * t2) / g;
      const double smallest = 0.5 * (a + c) - std::hypot(0.5 * (a - c), b);
      if (smallest * size_ < worst) {
        worst = smallest * size_;
        worst_at = points_[k];
      }
    }
    if (worst < -1e-6) {
      convex_ = false;
      warnings_.push_back(k_not_convex + "its surface curves inward near " + format_point(worst_at, 3));
    }
  }

  // A convex body is star-shaped about an interior point o, and each tangent plane keeps o at a
  // distance n . (p - o) >= dist(o, boundary) >= about the smallest radius of the table. A
  // surface seen edge-on from o hides part of the set behind it.
  void check_star_shaped(const std::vector<char>& near_crease) {
    const double inner = *std::min_element(radii_.begin(), radii_.end());
    for (int k = 0; k < static_cast<int>(points_.size()); ++k) {
      if (near_crease[k] || normals_[k].dot(points_[k] - origin_) >= 0.5 * inner) continue;
      convex_ = false;
      warnings_.push_back(k_not_convex + "its surface near " + format_point(points_[k], 3) +
                          " is seen edge-on from the interior point " + format_point(origin_, 3, 1e-9 * size_) +
                          " ({h <= 0} is not star-shaped about it)");
      return;
    }
  }

  // Points with h < 0 that the table's part does not hold, from grids over its neighbourhood: a
  // fine one reaching one target size beyond it, then a coarse one reaching eight. The lowest
  // such point is reported (a second part, or one hidden behind the surface); the projection
  // and the support points are those of the table's part.
  void find_other_parts() {
    Vec3 lo = points_.front(), hi = lo;
    for (const Vec3& p : points_) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    const double extent = (hi - lo).maxCoeff();
    double lowest = 0.0;
    Vec3 where = Vec3::Zero();
    for (const auto& [reach, cells] : {std::pair{1.0, 48}, std::pair{8.0, 32}}) {
      const Vec3 a = lo - Vec3::Constant(reach * extent), b = hi + Vec3::Constant(reach * extent);
      const Vec3 step = (b - a) / cells;
      for (int i = 0; i <= cells; ++i) {
        for (int j = 0; j <= cells; ++j) {
          for (int k = 0; k <= cells; ++k) {
            const Vec3 q = a + Vec3(i * step.x(), j * step.y(), k * step.z());
            const double v = e_.value(q);
            if (v < lowest && !in_main_part(q)) lowest = v, where = q;
          }
        }
      }
      if (lowest < 0.0) break;
    }
    if (lowest < 0.0) {
      convex_ = false;
      warnings_.push_back(k_not_convex + "h < 0 at " + format_point(where, 3) +
                          ", outside the part of {h <= 0} around the interior point " + format_point(origin_, 3, 1e-9 * size_) +
                          " (a second part, or one hidden behind its surface)");
    }
  }

  // ---- Projection and support. ----

  // The surface point on the ray from the origin in the unit direction u, bracketed around the
  // radius `hint` where it can be (one crossing near it), else the ray's first crossing.
  Vec3 point_along(const Vec3& u, double hint) const {
    const auto g = [&](double t) { return e_.value(origin_ + t * u); };
    for (double eps = 1e-6; eps < 0.1; eps *= 16.0) {
      const double lo = hint * (1.0 - eps), hi = hint * (1.0 + eps);
      if (g(lo) < 0.0 && g(hi) >= 0.0) {
        if (convex_) return origin_ + refine_ray_crossing<3>(*this, origin_, u, lo, hi, hint, nullptr) * u;
        break;
      }
    }
    RayStepBudget budget{k_query_steps};
    const std::optional<double> r = first_ray_crossing<3>(*this, origin_, u, hint / 32.0, k_max_radius, budget);
    return origin_ + r.value_or(hint) * u;
  }

  // Newton's method on the optimality system of min phi on {h = 0}: grad phi + mu grad h = 0,
  // h = 0, in (z, mu); steps clipped to max_step. The point, if it settles within 100 iterations
  // (quadratic convergence takes about 4; where the surface is flat to higher order, as at the
  // face centres of |x|^4 + ..., it is linear) with grad h along the objective's outward direction.
  template <class Objective>
  std::optional<Vec3> kkt_newton(const Objective& f, Vec3 z, double max_step, double tolerance) const {
    JetOf<3> h = e_.jet(z);
    double mu = -f.gradient(z).dot(h.gradient) / h.gradient.squaredNorm();
    for (int iteration = 0; iteration < 100; ++iteration) {
      if (iteration > 0) h = e_.jet(z);
      Eigen::Matrix4d J = Eigen::Matrix4d::Zero();
      J.topLeftCorner<3, 3>() = Objective::hessian() + mu * h.hessian;
      J.topRightCorner<3, 1>() = h.gradient;
      J.bottomLeftCorner<1, 3>() = h.gradient.transpose();
      Eigen::Vector4d F;
      F.head<3>() = f.gradient(z) + mu * h.gradient;
      F(3) = h.value;
      const Eigen::Vector4d step = J.partialPivLu().solve(-F);
      Vec3 dz = step.head<3>();
      double dmu = step(3);
      const double length = dz.norm();
      if (!std::isfinite(length) || !std::isfinite(dmu)) return std::nullopt;
      if (length > max_step) dz *= max_step / length, dmu *= max_step / length;
      z += dz;
      mu += dmu;
      if (length <= tolerance) {
        if (!(h.gradient.dot(f.outward(z)) > 0.0)) return std::nullopt;
        return z;
      }
    }
    return std::nullopt;
  }

  // Derivative-free descent over the directions from the origin (where Newton cannot go: at a
  // crease, or where grad h = 0): a pattern search (Hooke and Jeeves) from table point k. Each
  // round first repeats the last move, then tries 8 directions (turned by the golden angle from
  // round to round, so that a valley along a crease is followed), and halves the angle when
  // none descends; at most 300 rounds.
  template <class Objective>
  Vec3 compass_search(const Objective& f, int k) const {
    Vec3 u = rays_[k], previous = u, best = points_[k];
    double level = f.level_at(best);
    double angle = spacing_ / std::max(radii_[k], 1e-300);
    const auto try_direction = [&](const Vec3& v) {
      const Vec3 p = point_along(v, (best - origin_).norm());
      if (!(f.level_at(p) < level)) return false;
      level = f.level_at(p);
      best = p;
      previous = u;
      u = v;
      return true;
    };
    for (int round = 0; round < 300 && angle > 1e-13; ++round) {
      if (previous != u && try_direction((2.0 * u - previous).normalized())) continue;
      const auto [t1, t2] = tangent_basis(u);
      bool moved = false;
      for (int d = 0; d < 8 && !moved; ++d) {
        const double turn = d * std::numbers::pi / 4.0 + round * 2.399963229728653;
        moved = try_direction((u + std::tan(angle) * (std::cos(turn) * t1 + std::sin(turn) * t2)).normalized());
      }
      if (!moved) {
        angle *= 0.5;
        previous = u;
      }
    }
    return best;
  }

  // The global minimum of the objective over the table's surface: the lowest table point, from
  // the blocks that can hold a point within 2 spacings of it (each surface point lies within a
  // spacing of a table point, and the level is 1-Lipschitz); every table point that is a local
  // minimum within that reach seeds Newton (a compass search where Newton fails).
  template <class Objective>
  Vec3 minimise(const Objective& f, double scale) const {
    const int block_count = static_cast<int>(blocks_.size());
    int first = 0;
    for (int b = 1; b < block_count; ++b) first = f.block_key(blocks_[b].centre) < f.block_key(blocks_[first].centre) ? b : first;
    double lowest = std::numeric_limits<double>::infinity();
    int lowest_at = blocks_[first].begin;
    const auto visit = [&](int b) {
      for (int k = blocks_[b].begin; k < blocks_[b].end; ++k) {
        const double v = f.scan(points_[k]);
        if (v < lowest) lowest = v, lowest_at = k;
      }
    };
    const double tolerance = 1e-11 * scale;
    if (convex_ && !smooth_failure_) {
      // A smooth convex body: a KKT point whose normal is the objective's outward direction is
      // the global minimiser, whatever the seed. The seed: the lowest of the table points at the
      // blocks' directions (a coarser geodesic sphere), then steps to the lowest neighbour while
      // one is lower. The full search below if Newton fails.
      int k = coarse_.front();
      double v = f.scan(points_[k]);
      for (const int c : coarse_) {
        const double w = f.scan(points_[c]);
        if (w < v) v = w, k = c;
      }
      for (bool descended = true; descended;) {
        descended = false;
        for (const int j : neighbours_[k]) {
          const double w = f.scan(points_[j]);
          if (w < v) v = w, k = j, descended = true;
        }
      }
      if (const std::optional<Vec3> z = kkt_newton(f, points_[k], 2.0 * spacing_, tolerance);
          z && f.level_at(*z) <= Objective::level(v) + tolerance) {
        return *z;
      }
    }
    visit(first);
    const double reach = Objective::level(lowest) + 2.0 * spacing_ + 1e-12 * scale;
    // Seeds: table points within reach that are no higher than any neighbour (ties by index).
    std::vector<std::pair<double, int>> seeds;
    for (int b = 0; b < block_count; ++b) {
      if (b != first && !f.may_reach(blocks_[b].centre, blocks_[b].radius, reach)) continue;
      for (int k = blocks_[b].begin; k < blocks_[b].end; ++k) {
        const double v = f.scan(points_[k]);
        if (Objective::level(v) > reach) continue;
        bool minimum = true;
        for (const int j : neighbours_[k]) {
          const double w = f.scan(points_[j]);
          minimum = minimum && (v < w || (v == w && k < j));
        }
        if (minimum) seeds.emplace_back(v, k);
      }
    }
    std::sort(seeds.begin(), seeds.end());
    Vec3 best = points_[seeds.empty() ? 0 : seeds.front().second];
    double best_level = std::numeric_limits<double>::infinity();
    for (const auto& [v, k] : seeds) {
      if (Objective::level(v) > best_level + 2.0 * spacing_) break;
      std::optional<Vec3> z = kkt_newton(f, points_[k], 2.0 * spacing_, tolerance);
      if (z && f.level_at(*z) > Objective::level(v) + tolerance) z.reset();  // climbed: not this seed's minimum
      const Vec3 p = z ? *z : compass_search(f, k);
      if (f.level_at(p) < best_level) best_level = f.level_at(p), best = p;
    }
    return best;
  }

  struct Block {
    Vec3 centre;
    double radius;
    int begin, end;
  };

  ExpressionOf<3> e_;
  Vec3 origin_ = Vec3::Zero();
  std::vector<Vec3> rays_, points_, normals_;
  std::vector<double> radii_, gradient_norms_;
  std::vector<std::vector<int>> neighbours_;
  std::vector<std::array<int, 3>> triangles_;
  std::vector<int> coarse_;  // the table points at the blocks' directions
  std::vector<Block> blocks_;
  double spacing_ = 0.0;  // the longest edge between neighbouring table points
  bool convex_ = true;
  bool smooth_failure_ = false;  // a crease or grad h = 0 found on the surface
};

}  // namespace

std::shared_ptr<const TargetSet<3>> make_expression_target3(const std::string& expression,
                                                            const TargetOptionsOf<3>& options) {
  return std::make_shared<ExpressionTarget3>(ExpressionOf<3>::parse(expression), options);
}

}  // namespace tptdg
