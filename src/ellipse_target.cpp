// Built-in shapes with closed forms: the disk and the rotated ellipse.

#include <cmath>
#include <numbers>

#include "tptdg/error.hpp"
#include "tptdg/format.hpp"
#include "tptdg/limits.hpp"
#include "tptdg/target.hpp"

namespace tptdg {
namespace {

constexpr double k_two_pi = 2.0 * std::numbers::pi;

void require_positive(double v, const std::string& what) {
  if (!(std::isfinite(v) && v > 0.0)) {
    throw Error(what + " must be a positive finite number, got " + format_number(v));
  }
  limits::check(limits::coordinate, v, what, "use a smaller target (or scale the whole scenario)");
}

void require_finite(const Vec2& v, const std::string& what) {
  if (!is_finite(v)) throw Error(what + " must have finite coordinates, got " + format_point(v));
  limits::check_point(v, what);
}

// p(s) = c + Q (a cos t, b sin t), t = 2 pi s; the normal is Q (b cos t, a sin t), normalised.
class EllipseCurve final : public BoundaryCurve {
 public:
  EllipseCurve(const Vec2& centre, const Vec2& axes, const Mat2& rotation)
      : centre_(centre), axes_(axes), rotation_(rotation) {
    build({});
  }
  BoundaryPoint at(double s) const override {
    const double t = k_two_pi * s;
    const double c = std::cos(t), sn = std::sin(t);
    const Vec2 p = centre_ + rotation_ * Vec2(axes_.x() * c, axes_.y() * sn);
    return {p, (rotation_ * Vec2(axes_.y() * c, axes_.x() * sn)).normalized()};
  }

 private:
  Vec2 centre_, axes_;
  Mat2 rotation_;
};

// Nearest point of the ellipse (x/e0)^2 + (y/e1)^2 = 1, e0 >= e1, to a point outside it in the
// first quadrant: D. Eberly, "Distance from a Point to an Ellipse" (2013). The secular function
// G(s) = (r0 z0 / (s + r0))^2 + (z1 / (s + 1))^2 - 1 is convex and decreasing on its bracket, so
// Newton's method from the left end converges monotonically; bisection guards every step.
Vec2 nearest_on_ellipse_first_quadrant(double e0, double e1, double y0, double y1) {
  if (y1 > 0.0) {
    if (y0 > 0.0) {
      const double z0 = y0 / e0, z1 = y1 / e1;
      const double r0 = (e0 / e1) * (e0 / e1);
      const double n0 = r0 * z0;
      double lo = z1 - 1.0, hi = std::hypot(n0, z1) - 1.0;  // G(lo) >= 0 >= G(hi)
      double s = lo;
      for (int i = 0; i < 100; ++i) {
        const double a = n0 / (s + r0), b = z1 / (s + 1.0);
        const double g = a * a + b * b - 1.0;
        if (g > 0.0) lo = s; else if (g < 0.0) hi = s; else break;
        const double slope = -2.0 * (a * a / (s + r0) + b * b / (s + 1.0));
        double next = s - g / slope;
        if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
        if (std::abs(next - s) <= 1e-16 * std::max(1.0, std::abs(s)) || hi - lo <= 1e-16 * std::max(1.0, std::abs(hi))) {
          s = next;
          break;
        }
        s = next;
      }
      return {r0 * y0 / (s + r0), y1 / (s + 1.0)};
    }
    return {0.0, e1};
  }
  const double numer0 = e0 * y0, denom0 = e0 * e0 - e1 * e1;
  if (numer0 < denom0) {
    const double xde0 = numer0 / denom0;
    return {e0 * xde0, e1 * std::sqrt(1.0 - xde0 * xde0)};
  }
  return {e0, 0.0};
}

class EllipseTarget final : public Target {
 public:
  EllipseTarget(const Vec2& centre, const Vec2& axes, double rotation_deg)
      : centre_(centre), axes_(axes), rotation_deg_(rotation_deg) {
    const double a = rotation_deg * std::numbers::pi / 180.0;
    rotation_ << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
    scale_ = Vec2(1.0 / (axes.x() * axes.x()), 1.0 / (axes.y() * axes.y()));
    hessian_ = rotation_ * (2.0 * scale_).asDiagonal() * rotation_.transpose();
    boundary_.push_back(std::make_unique<EllipseCurve>(centre, axes, rotation_));
    interior_ = centre;
    finish_construction();
  }

  // h = (x'/a)^2 + (y'/b)^2 - 1 in the ellipse's own frame x' = Q^T (z - c).
  double h(const Vec2& z) const override {
    const Vec2 q = rotation_.transpose() * (z - centre_);
    return q.cwiseProduct(q).dot(scale_) - 1.0;
  }
  Jet jet(const Vec2& z) const override {
    const Vec2 q = rotation_.transpose() * (z - centre_);
    Jet j;
    j.value = q.cwiseProduct(q).dot(scale_) - 1.0;
    j.gradient = rotation_ * (2.0 * q.cwiseProduct(scale_));
    j.hessian = hessian_;
    return j;
  }

  Projection project(const Vec2& c) const override {
    const Vec2 q = rotation_.transpose() * (c - centre_);
    if (q.cwiseProduct(q).dot(scale_) <= 1.0) return {c, 0.0, true};
    Vec2 local;
    if (axes_.x() == axes_.y()) {
      local = axes_.x() * q / q.norm();
    } else {
      // Reflect into the first quadrant with the major axis first, solve, and map back.
      const bool swap = axes_.x() < axes_.y();
      const double e0 = swap ? axes_.y() : axes_.x(), e1 = swap ? axes_.x() : axes_.y();
      const double y0 = std::abs(swap ? q.y() : q.x()), y1 = std::abs(swap ? q.x() : q.y());
      const Vec2 n = nearest_on_ellipse_first_quadrant(e0, e1, y0, y1);
      local = swap ? Vec2(std::copysign(n.y(), q.x()), std::copysign(n.x(), q.y()))
                   : Vec2(std::copysign(n.x(), q.x()), std::copysign(n.y(), q.y()));
    }
    const Vec2 p = centre_ + rotation_ * local;
    return {p, (p - c).norm(), false};
  }

  // sigma(n) = n . c + |diag(a, b) Q^T n|, attained at c + Q diag(a, b)^2 Q^T n / that norm.
  Support support(const Vec2& n) const override {
    const Vec2 local = rotation_.transpose() * n;
    const Vec2 w = axes_.cwiseProduct(local);
    const double r = w.norm();
    return {centre_ + rotation_ * (axes_.cwiseProduct(w) / r), n.dot(centre_) + r};
  }

  std::string description() const override {
    if (axes_.x() == axes_.y()) {
      return "circle centre " + format_point(centre_) + " radius " + format_number(axes_.x());
    }
    return "ellipse centre " + format_point(centre_) + " semi-axes " + format_point(axes_) +
           " rotated " + format_number(rotation_deg_) + " deg";
  }

 private:
  Vec2 centre_, axes_, scale_;
  double rotation_deg_;
  Mat2 rotation_, hessian_;
};

}  // namespace

std::shared_ptr<const Target> make_circle_target(const Vec2& center, double radius) {
  require_finite(center, "target.circle.center");
  require_positive(radius, "target.circle.radius");
  return std::make_shared<EllipseTarget>(center, Vec2(radius, radius), 0.0);
}

std::shared_ptr<const Target> make_ellipse_target(const Vec2& center, const Vec2& semi_axes,
                                                  double rotation_deg) {
  require_finite(center, "target.ellipse.center");
  require_positive(semi_axes.x(), "target.ellipse.semi_axes[0]");
  require_positive(semi_axes.y(), "target.ellipse.semi_axes[1]");
  if (!std::isfinite(rotation_deg)) {
    throw Error("target.ellipse.rotation_deg must be finite, got " + format_number(rotation_deg));
  }
  return std::make_shared<EllipseTarget>(center, semi_axes, rotation_deg);
}

}  // namespace tptdg
