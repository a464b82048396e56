// Built-in shapes in space with closed forms: the ball and the rotated ellipsoid.

#include <algorithm>
#include <cmath>
#include <numbers>

#include "tptdg/error.hpp"
#include "tptdg/format.hpp"
#include "tptdg/limits.hpp"
#include "tptdg/target3.hpp"

namespace tptdg {

namespace {

void require_positive(double v, const std::string& what) {
  if (!(std::isfinite(v) && v > 0.0)) {
    throw Error(what + " must be a positive finite number, got " + format_number(v));
  }
  limits::check(limits::coordinate, v, what, "use a smaller target (or scale the whole scenario)");
}

void require_finite(const Vec3& v, const std::string& what) {
  if (!is_finite<3>(v)) throw Error(what + " must have finite coordinates, got " + format_point(v));
  limits::check_point(v, what);
}

// h = |z - c|^2 / r^2 - 1: its gradient has length 2 / r on the boundary, as the ellipsoid's.
class SphereTarget final : public TargetSet<3> {
 public:
  SphereTarget(const Vec3& centre, double radius) : centre_(centre), radius_(radius) {
    interior_ = centre;
    size_ = 2.0 * radius;
  }
  double h(const Vec3& z) const override { return (z - centre_).squaredNorm() / (radius_ * radius_) - 1.0; }
  JetOf<3> jet(const Vec3& z) const override {
    const double k = 1.0 / (radius_ * radius_);
    return {h(z), 2.0 * k * (z - centre_), 2.0 * k * Mat3::Identity()};
  }
  ProjectionOf<3> project(const Vec3& c) const override {
    const Vec3 d = c - centre_;
    const double n = d.norm();
    if (n <= radius_) return {c, 0.0, true};
    return {centre_ + (radius_ / n) * d, n - radius_, false};
  }
  SupportOf<3> support(const Vec3& n) const override { return {centre_ + radius_ * n, n.dot(centre_) + radius_}; }
  std::string description() const override {
    return "sphere centre " + format_point(centre_) + " radius " + format_number(radius_);
  }

 private:
  Vec3 centre_;
  double radius_;
};

// In its own frame y = R^T (z - c) the ellipsoid is sum (y_k / a_k)^2 <= 1, and
// h = y^T A^-2 y - 1 with A = diag(a): h(z) = (z - c)^T M (z - c) - 1, M = R A^-2 R^T.
class EllipsoidTarget final : public TargetSet<3> {
 public:
  EllipsoidTarget(const Vec3& centre, const Vec3& axes, const Vec3& rotation_deg)
      : centre_(centre), axes_(axes), rotation_deg_(rotation_deg), rotation_(rotation_from_euler_zyx_deg(rotation_deg)) {
    shape_ = rotation_ * axes.cwiseInverse().cwiseAbs2().asDiagonal() * rotation_.transpose();
    interior_ = centre;
    size_ = 2.0 * axes.maxCoeff();
  }
  double h(const Vec3& z) const override {
    const Vec3 d = z - centre_;
    return d.dot(shape_ * d) - 1.0;
  }
  JetOf<3> jet(const Vec3& z) const override {
    const Vec3 d = z - centre_;
    const Vec3 md = shape_ * d;
    return {d.dot(md) - 1.0, 2.0 * md, 2.0 * shape_};
  }
  // The nearest point x of the ellipsoid to y (own frame, y outside) is x_k = a_k^2 y_k / (a_k^2 + t)
  // for the root t > 0 of the secular function F(t) = sum (a_k y_k / (a_k^2 + t))^2 - 1, which
  // is decreasing and convex on t >= 0 with F(0) > 0: Newton's method from t = 0 climbs to the
  // root monotonically; bisection on [0, |A y|] (where F <= 0) guards each step against rounding.
  ProjectionOf<3> project(const Vec3& c) const override {
    const Vec3 y = rotation_.transpose() * (c - centre_);
    const Vec3 ay = axes_.cwiseProduct(y);
    const Vec3 a2 = axes_.cwiseAbs2();
    if (y.cwiseQuotient(axes_).squaredNorm() <= 1.0) return {c, 0.0, true};
    double lo = 0.0, hi = ay.norm(), t = 0.0;
    for (int i = 0; i < 100; ++i) {
      double f = -1.0, slope = 0.0;
      for (int k = 0; k < 3; ++k) {
        const double q = ay[k] / (a2[k] + t);
        f += q * q;
        slope -= 2.0 * q * q / (a2[k] + t);
      }
      if (f > 0.0) lo = t;
      else if (f < 0.0) hi = t;
      else break;
      double next = t - f / slope;
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      const bool done = std::abs(next - t) <= 1e-16 * std::max(t, a2.minCoeff()) || hi - lo <= 1e-16 * hi;
      t = next;
      if (done) break;
    }
    Vec3 x;
    for (int k = 0; k < 3; ++k) x[k] = a2[k] * y[k] / (a2[k] + t);
    const Vec3 p = centre_ + rotation_ * x;
    return {p, (p - c).norm(), false};
  }
  // The support point in direction n (own frame m = R^T n) is A^2 m / |A m|, sigma = n.c + |A m|.
  SupportOf<3> support(const Vec3& n) const override {
    const Vec3 am = axes_.cwiseProduct(rotation_.transpose() * n);
    const double s = am.norm();
    return {centre_ + rotation_ * (axes_.cwiseProduct(am) / s), n.dot(centre_) + s};
  }
  std::string description() const override {
    return "ellipsoid centre " + format_point(centre_) + " semi-axes " + format_point(axes_) + " rotation " +
           format_point(rotation_deg_) + " degrees (ZYX)";
  }

 private:
  Vec3 centre_, axes_, rotation_deg_;
  Mat3 rotation_, shape_;
};

}  // namespace

Mat3 rotation_from_euler_zyx_deg(const Vec3& angles_deg) {
  const Vec3 r = angles_deg * (std::numbers::pi / 180.0);
  const auto about = [](int axis, double angle) {
    Mat3 m = Mat3::Identity();
    const int i = (axis + 1) % 3, j = (axis + 2) % 3;
    const double c = std::cos(angle), s = std::sin(angle);
    m(i, i) = c;
    m(i, j) = -s;
    m(j, i) = s;
    m(j, j) = c;
    return m;
  };
  return about(2, r[0]) * about(1, r[1]) * about(0, r[2]);
}

std::shared_ptr<const TargetSet<3>> make_sphere_target(const Vec3& center, double radius) {
  require_finite(center, "sphere centre");
  require_positive(radius, "sphere radius");
  return std::make_shared<SphereTarget>(center, radius);
}

std::shared_ptr<const TargetSet<3>> make_ellipsoid_target(const Vec3& center, const Vec3& semi_axes,
                                                          const Vec3& rotation_deg) {
  require_finite(center, "ellipsoid centre");
  for (int k = 0; k < 3; ++k) require_positive(semi_axes[k], "ellipsoid semi-axis " + std::to_string(k + 1));
  if (!is_finite<3>(rotation_deg)) {
    throw Error("ellipsoid rotation must be three finite angles in degrees, got " + format_point(rotation_deg));
  }
  return std::make_shared<EllipsoidTarget>(center, semi_axes, rotation_deg);
}

}  // namespace tptdg
