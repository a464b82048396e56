// The 3-D targets: sphere and ellipsoid, their projection and support against brute force of the
// surface, and the checks on their parameters.

#include <doctest/doctest.h>

#include <Eigen/LU>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "test_support.hpp"
#include "tptdg/error.hpp"
#include "tptdg/target3.hpp"

using namespace tptdg;

namespace {

// The surface point at angles (u, v) of the ellipsoid c + R diag(a) (sphere point).
Vec3 ellipsoid_point(const Vec3& c, const Vec3& a, const Mat3& r, double u, double v) {
  const Vec3 s(std::sin(v) * std::cos(u), std::sin(v) * std::sin(u), std::cos(v));
  return c + r * a.cwiseProduct(s);
}

// The smallest distance from q to a dense (u, v) grid of the surface, then refined by shrinking
// grids around the best point: an independent nearest point.
double brute_distance(const Vec3& c, const Vec3& a, const Mat3& r, const Vec3& q, Vec3* best_point) {
  double best = std::numeric_limits<double>::infinity(), bu = 0.0, bv = 0.0;
  const int nu = 720, nv = 360;
  for (int i = 0; i < nu; ++i) {
    for (int j = 0; j <= nv; ++j) {
      const double u = 2.0 * std::numbers::pi * i / nu, v = std::numbers::pi * j / nv;
      const double d = (ellipsoid_point(c, a, r, u, v) - q).norm();
      if (d < best) best = d, bu = u, bv = v;
    }
  }
  for (double h = std::numbers::pi / nv; h > 1e-13; h *= 0.5) {  // pattern search
    for (bool moved = true; moved;) {
      moved = false;
      for (const auto& [du, dv] : {std::pair{h, 0.0}, {-h, 0.0}, {0.0, h}, {0.0, -h}}) {
        const double d = (ellipsoid_point(c, a, r, bu + du, bv + dv) - q).norm();
        if (d < best) best = d, bu += du, bv += dv, moved = true;
      }
    }
  }
  if (best_point) *best_point = ellipsoid_point(c, a, r, bu, bv);
  return best;
}

}  // namespace

TEST_SUITE("target3") {
  TEST_CASE("sphere: projection, support and h in closed form") {
    const auto t = make_sphere_target({1, -2, 0.5}, 1.5);
    const ProjectionOf<3> p = t->project({4, 2, 0.5});
    CHECK(!p.inside);
    CHECK(p.distance == doctest::Approx(5.0 - 1.5).epsilon(1e-15));
    CHECK((p.point - Vec3(1 + 1.5 * 0.6, -2 + 1.5 * 0.8, 0.5)).norm() <= 1e-15);
    CHECK(std::abs(t->h(p.point)) <= 1e-15);
    CHECK(t->project({1.2, -2, 0.5}).inside);
    const SupportOf<3> s = t->support(Vec3(0, 0, 1));
    CHECK((s.point - Vec3(1, -2, 2)).norm() <= 1e-15);
    CHECK(s.value == doctest::Approx(2.0));
    CHECK(t->size() == 3.0);
    CHECK(t->h(t->interior_point()) < 0.0);
  }

  TEST_CASE("ellipsoid: projection equals a dense brute force of the surface, and is optimal") {
    const Vec3 c(0.5, -1, 2), a(2, 1, 0.4), angles(30, -50, 70);
    const Mat3 r = rotation_from_euler_zyx_deg(angles);
    const auto t = make_ellipsoid_target(c, a, angles);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-4.0, 4.0);
    int outside = 0;
    for (int k = 0; k < 24 / k_sweep_stride; ++k) {
      const Vec3 q = c + Vec3(u(rng), u(rng), u(rng));
      const ProjectionOf<3> p = t->project(q);
      if (p.inside) {
        CHECK(t->h(q) <= 0.0);
        continue;
      }
      ++outside;
      Vec3 brute_point;
      const double brute = brute_distance(c, a, r, q, &brute_point);
      CAPTURE(k);
      CHECK(std::abs(p.distance - brute) <= 1e-12 * 4.0);
      CHECK((p.point - brute_point).norm() <= 1e-6);
      CHECK(std::abs(t->h(p.point)) <= 1e-13);
      // Optimality: q - p along the outward normal grad h(p).
      const Vec3 n = t->jet(p.point).gradient.normalized();
      CHECK(((q - p.point).normalized() - n).norm() <= 1e-12);
    }
    CHECK(outside >= 12 / k_sweep_stride);
  }

  TEST_CASE("ellipsoid: the support point maximises n . z over the surface, its normal is n") {
    const Vec3 c(1, 2, 3), a(3, 0.5, 1);
    const Vec3 angles(10, 20, 30);
    const Mat3 r = rotation_from_euler_zyx_deg(angles);
    const auto t = make_ellipsoid_target(c, a, angles);
    for (const Vec3& d : {Vec3(1, 0, 0), Vec3(0.3, -0.2, 0.9), Vec3(-1, -1, 1)}) {
      const Vec3 n = d.normalized();
      const SupportOf<3> s = t->support(n);
      double best = -std::numeric_limits<double>::infinity();
      for (int i = 0; i < 400; ++i) {
        for (int j = 0; j <= 200; ++j) {
          best = std::max(best, n.dot(ellipsoid_point(c, a, r, 2 * std::numbers::pi * i / 400, std::numbers::pi * j / 200)));
        }
      }
      CHECK(s.value >= best - 1e-12);
      CHECK(s.value - best <= 1e-3);
      CHECK(std::abs(n.dot(s.point) - s.value) <= 1e-12);
      CHECK(std::abs(t->h(s.point)) <= 1e-13);
      CHECK((t->jet(s.point).gradient.normalized() - n).norm() <= 1e-12);
    }
  }

  TEST_CASE("rotation_from_euler_zyx_deg: Rz Ry Rx, a proper rotation, and (a, 0, 0) turns about z") {
    const Mat3 r = rotation_from_euler_zyx_deg({90, 0, 0});
    CHECK((r * Vec3(1, 0, 0) - Vec3(0, 1, 0)).norm() <= 1e-15);
    const Mat3 q = rotation_from_euler_zyx_deg({30, -40, 75});
    CHECK((q * q.transpose() - Mat3::Identity()).norm() <= 1e-15);
    CHECK(q.determinant() == doctest::Approx(1.0));
    const Mat3 y = rotation_from_euler_zyx_deg({0, 90, 0});
    CHECK((y * Vec3(0, 0, 1) - Vec3(1, 0, 0)).norm() <= 1e-15);
  }

  TEST_CASE("make_sphere_target, make_ellipsoid_target: empty, degenerate or non-finite shapes are errors") {
    CHECK_THROWS_WITH_AS(static_cast<void>(make_sphere_target({0, 0, 0}, 0.0)), doctest::Contains("sphere radius must be a positive"), Error);
    CHECK_THROWS_WITH_AS(static_cast<void>(make_sphere_target({0, 0, 0}, -1.0)), doctest::Contains("sphere radius"), Error);
    CHECK_THROWS_WITH_AS(static_cast<void>(make_sphere_target({0, std::nan(""), 0}, 1.0)), doctest::Contains("sphere centre must have finite"), Error);
    CHECK_THROWS_WITH_AS(static_cast<void>(make_ellipsoid_target({0, 0, 0}, {1, 0, 1}, {0, 0, 0})), doctest::Contains("ellipsoid semi-axis 2"), Error);
    CHECK_THROWS_WITH_AS(static_cast<void>(make_ellipsoid_target({0, 0, 0}, {1, 1, 1}, {0, INFINITY, 0})), doctest::Contains("ellipsoid rotation"), Error);
    CHECK_THROWS_AS(static_cast<void>(make_sphere_target({2e9, 0, 0}, 1.0)), Error);
  }
}
