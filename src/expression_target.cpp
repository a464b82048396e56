// A target given by h(x, y) as text, with the load-time checks: non-empty, bounded (errors),
// convex with a smooth boundary (warnings), and the extra parts of a non-convex set.

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "interior_search.hpp"
#include "radial_curve.hpp"
#include "target_checks.hpp"
#include "tptdg/error.hpp"
#include "tptdg/limits.hpp"
#include "tptdg/expression.hpp"
#include "tptdg/format.hpp"
#include <Eigen/LU>

#include "tptdg/target.hpp"

namespace tptdg {
namespace {

// Area centroid of a closed polygon.
Vec2 centroid(const std::vector<BoundarySample>& ring) {
  double area = 0.0;
  Vec2 c = Vec2::Zero();
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Vec2& a = ring[i].point;
    const Vec2& b = ring[(i + 1) % ring.size()].point;
    const double w = cross(a, b);
    area += w;
    c += w * (a + b);
  }
  return std::abs(area) > 0.0 ? Vec2(c / (3.0 * area)) : ring.front().point;
}

class ExpressionTarget final : public Target {
 public:
  ExpressionTarget(Expression e, const TargetOptions& options) : e_(std::move(e)) {
    const InteriorSearch<2> start = interior_point_of<2>(e_, options.interior_point);
    const Vec2 origin = start.point;
    const double scale = start.scale;
    auto main = std::make_unique<RadialCurve>(*this, origin, scale, trace_budget_);
    // Rays from the centroid sample the part more evenly than rays from wherever h is smallest.
    const Vec2 c = centroid(main->reference());
    if (!options.interior_point && e_.value(c) < 0.0 && main->contains(c, -1e-3)) {
      main = std::make_unique<RadialCurve>(*this, c, main->length() / 6.0, trace_budget_);
    }
    interior_ = main->origin();
    boundary_.push_back(std::move(main));
    find_other_parts();
    check_curvature();
    finish_construction();
    apply_target_options(options, warnings_, accepted_warnings_);
  }

  double h(const Vec2& z) const override { return e_.value(z); }
  Jet jet(const Vec2& z) const override { return e_.jet(z); }
  FirstOrderJet first_order_jet(const Vec2& z) const override { return e_.first_order_jet(z); }
  std::string description() const override { return "h(x, y) = " + e_.text(); }

 private:
  const RadialCurve& curve(std::size_t i) const { return static_cast<const RadialCurve&>(*boundary_[i]); }

  // Parts of {h <= 0} outside the main one, from grids over the main part's neighbourhood: a fine
  // one reaching one target size beyond it, then a coarser one reaching eight (two discs of radius
  // 1 four apart touch the first box only at a point where h = 0). Each part found becomes one more
  // boundary curve and a warning.
  void find_other_parts() {
    const RadialCurve& main = curve(0);
    Vec2 lo = main.reference().front().point, hi = lo;
    for (const auto& r : main.reference()) {
      lo = lo.cwiseMin(r.point);
      hi = hi.cwiseMax(r.point);
    }
    const double extent = (hi - lo).maxCoeff();
    scan_for_parts(lo - Vec2::Constant(extent), hi + Vec2::Constant(extent), true);
    scan_for_parts(lo - Vec2::Constant(8.0 * extent), hi + Vec2::Constant(8.0 * extent), false);
  }

  // One grid over [lo, hi]: clusters of points with h < 0 outside every part found so far seed new
  // parts; with look_for_hole, also a point with h > 0 inside the main part.
  void scan_for_parts(const Vec2& lo, const Vec2& hi, bool look_for_hole) {
    const RadialCurve& main = curve(0);
    constexpr int n = 384;
    const Vec2 step = (hi - lo) / n;
    auto point = [&](int i, int j) { return Vec2(lo.x() + i * step.x(), lo.y() + j * step.y()); };
    auto in_a_part = [&](const Vec2& q) {
      return std::any_of(boundary_.begin(), boundary_.end(),
                         [&](const auto& c) { return static_cast<const RadialCurve&>(*c).contains(q, 1e-4); });
    };

    // 1 = h < 0 outside every part found so far.
    std::vector<char> outside((n + 1) * (n + 1), 0);
    Vec2 hole(0, 0);
    bool has_hole = false;
    for (int i = 0; i <= n; ++i) {
      for (int j = 0; j <= n; ++j) {
        const Vec2 q = point(i, j);
        const double v = e_.value(q);
        if (v < 0.0 && !in_a_part(q)) outside[i * (n + 1) + j] = 1;
        if (look_for_hole && v > 0.0 && !has_hole && main.contains(q, -1e-3)) {
          hole = q;
          has_hole = true;
        }
      }
    }
    if (has_hole) {
      warnings_.push_back(k_not_convex + "h > 0 at " + format_point(hole, 3) +
                          ", inside the main part of {h <= 0} (a hole or a dent)");
    }
    // Flood fill each cluster of outside points; the cluster's lowest point seeds a new part.
    std::vector<char> seen(outside.size(), 0);
    for (int start = 0; start < static_cast<int>(outside.size()); ++start) {
      if (!outside[start] || seen[start]) continue;
      std::queue<int> queue;
      queue.push(start);
      seen[start] = 1;
      Vec2 lowest = point(start / (n + 1), start % (n + 1));
      double lowest_value = e_.value(lowest);
      while (!queue.empty()) {
        const int k = queue.front();
        queue.pop();
        const int i = k / (n + 1), j = k % (n + 1);
        const double v = e_.value(point(i, j));
        if (v < lowest_value) {
          lowest_value = v;
          lowest = point(i, j);
        }
        for (int di = -1; di <= 1; ++di) {
          for (int dj = -1; dj <= 1; ++dj) {
            const int a = i + di, b = j + dj;
            if (a < 0 || b < 0 || a > n || b > n) continue;
            const int m = a * (n + 1) + b;
            if (outside[m] && !seen[m]) {
              seen[m] = 1;
              queue.push(m);
            }
          }
        }
      }
      if (in_a_part(lowest)) continue;
      add_part(deepen<2>(e_, lowest, step.norm()), step.norm());
    }
  }

  void add_part(const Vec2& seed, double grid_step) {
    auto part = std::make_unique<RadialCurve>(*this, seed, grid_step, trace_budget_);
    const Vec2 c = centroid(part->reference());
    if (e_.value(c) < 0.0 && part->contains(c, -1e-3)) {
      part = std::make_unique<RadialCurve>(*this, c, part->length() / 6.0, trace_budget_);
    }
    // Where the two parts come closest: a shared point means they touch.
    double gap = std::numeric_limits<double>::infinity();
    Vec2 touch = Vec2::Zero();
    for (const auto& a : part->reference()) {
      for (const auto& b : boundary_.front()->reference()) {
        const double d = (a.point - b.point).norm();
        if (d < gap) {
          gap = d;
          touch = 0.5 * (a.point + b.point);
        }
      }
    }
    const Vec2 where = centroid(part->reference());
    std::string message = k_not_convex + "a second lobe of {h <= 0} near " + format_point(where, 2);
    const double size = boundary_.front()->length() / std::numbers::pi;
    if (gap < 1e-2 * size) {
      // Snap to the singular point where the parts meet, if one was found.
      for (const auto& corner : boundary_.front()->corners()) {
        if ((corner.point - touch).norm() < 2e-2 * size) touch = corner.point;
      }
      message += " touches the main one at " + format_point(touch, 2, 1e-9 * size);
      if (e_.jet(touch).gradient.norm() < 1e-6 * mean_gradient(*boundary_.front())) {
        message += ", where grad h = 0";
      }
    } else {
      message += ", apart from the main one";
    }
    warnings_.push_back(message);
    touching_points_.push_back(touch);
    boundary_.push_back(std::move(part));
  }

  double mean_gradient(const BoundaryCurve& c) const {
    double sum = 0.0;
    for (const auto& r : c.reference()) sum += e_.jet(r.point).gradient.norm();
    return sum / static_cast<double>(c.reference().size());
  }

  // Curvature of the level set, (hy^2 hxx - 2 hx hy hxy + hx^2 hyy) / |grad h|^3, must not be
  // negative, nor may the normal turn clockwise at a corner; other corners are reported unless a
  // touching lobe explained them.
  void check_curvature() {
    const double size = boundary_.front()->length() / std::numbers::pi;
    for (std::size_t k = 0; k < boundary_.size(); ++k) {
      const BoundaryCurve& c = *boundary_[k];
      double worst = 0.0;
      Vec2 worst_at = Vec2::Zero();
      for (const auto& r : c.reference()) {
        bool near_corner = false;
        for (const auto& corner : c.corners()) near_corner |= (corner.point - r.point).norm() < 0.02 * size;
        if (near_corner) continue;
        const Jet j = e_.jet(r.point);
        const double hx = j.gradient.x(), hy = j.gradient.y();
        const double g = j.gradient.norm();
        const double kappa = (hy * hy * j.hessian(0, 0) - 2.0 * hx * hy * j.hessian(0, 1) +
                              hx * hx * j.hessian(1, 1)) / (g * g * g);
        if (kappa * size < worst) {
          worst = kappa * size;
          worst_at = r.point;
        }
      }
      if (worst < -1e-6) {
        static_cast<RadialCurve&>(*boundary_[k]).set_convex(false);
        warnings_.push_back(k_not_convex + "its boundary curves inward near " +
                            format_point(worst_at, 3));
      }
      for (const auto& corner : c.corners()) {
        if (corner.sharp_bend) continue;  // smooth, just beyond what sampling resolves
        const bool explained = std::any_of(touching_points_.begin(), touching_points_.end(),
                                           [&](const Vec2& t) { return (t - corner.point).norm() < 1e-6 * size; });
        if (explained) continue;
        // Going round counter-clockwise, the normal turns clockwise at a reflex corner (where
        // two parts of a union min(h1, h2) meet): the set is not convex there.
        if (cross(corner.normal_before, corner.normal_after) < 0.0) {
          static_cast<RadialCurve&>(*boundary_[k]).set_convex(false);
          warnings_.push_back(k_not_convex + "its boundary turns inward at a corner at " +
                              format_point(corner.point, 3, 1e-9 * size));
        } else {
          const bool singular = e_.first_order_jet(corner.point).gradient.norm() < 1e-6 * mean_gradient(c);
          const double degrees = std::atan2(std::abs(cross(corner.normal_before, corner.normal_after)),
                                            corner.normal_before.dot(corner.normal_after)) * 180.0 / M_PI;
          warnings_.push_back(k_not_smooth + " at " + format_point(corner.point, 3, 1e-9 * size) +
                              (singular ? ": grad h = 0 there"
                                        : ": a corner, where the normal turns by " +
                                              format_number(std::round(degrees)) + " degrees"));
        }
      }
    }
  }

  Expression e_;
  // The march steps of every curve this target traces (ray_step_budget: for an h of up to 100
  // characters): 50 times what the paper's quartic takes (190,000 for its curves together), 3
  // times a thin banana's (3.4 million for 10000 (y - 2 x^2)^2 + x^2 - 1, whose 52 parts the grid
  // sees apart). It also bounds the parts found: each is traced.
  RayStepBudget trace_budget_ = ray_step_budget(10'000'000, e_.text().size());
  std::vector<Vec2> touching_points_;
};

}  // namespace

std::shared_ptr<const Target> make_expression_target(const std::string& expression,
                                                     const TargetOptions& options) {
  return std::make_shared<ExpressionTarget>(Expression::parse(expression), options);
}

}  // namespace tptdg
