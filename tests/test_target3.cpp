// The 3-D targets: sphere, ellipsoid and h(x, y, z), their projection and support against brute
// force of the surface, and the checks on their parameters and on the expressions.

#include <doctest/doctest.h>

#include <Eigen/LU>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <sstream>

#include "test_support.hpp"
#include "tptdg/error.hpp"
#include "tptdg/game.hpp"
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

// The nearest point to q of the star-shaped surface {rho(d) d : |d| = 1} (about the origin):
// a dense grid of directions, then a pattern search around the best.
template <class Radius>
double radial_brute_distance(Radius rho, const Vec3& q) {
  const auto point = [&](double u, double v) {
    const Vec3 d(std::sin(v) * std::cos(u), std::sin(v) * std::sin(u), std::cos(v));
    return Vec3(rho(d) * d);
  };
  double best = std::numeric_limits<double>::infinity(), bu = 0.0, bv = 0.0;
  const int nu = 720, nv = 360;
  for (int i = 0; i < nu; ++i) {
    for (int j = 0; j <= nv; ++j) {
      const double u = 2.0 * std::numbers::pi * i / nu, v = std::numbers::pi * j / nv;
      const double d = (point(u, v) - q).norm();
      if (d < best) best = d, bu = u, bv = v;
    }
  }
  for (double h = std::numbers::pi / nv; h > 1e-13; h *= 0.5) {
    for (bool moved = true; moved;) {
      moved = false;
      for (const auto& [du, dv] : {std::pair{h, 0.0}, {-h, 0.0}, {0.0, h}, {0.0, -h}}) {
        const double d = (point(bu + du, bv + dv) - q).norm();
        if (d < best) best = d, bu += du, bv += dv, moved = true;
      }
    }
  }
  return best;
}

// h(z) = (z - c)^T M (z - c) - 1 for the ellipsoid (c, a, angles), written out as text.
std::string ellipsoid_expression(const Vec3& c, const Vec3& a, const Vec3& angles) {
  const Mat3 r = rotation_from_euler_zyx_deg(angles);
  const Mat3 m = r * a.cwiseInverse().cwiseAbs2().asDiagonal() * r.transpose();
  std::ostringstream text;
  text.precision(17);
  const char* names[] = {"x", "y", "z"};
  text << "-1";
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      text << " + " << m(i, j) << "*(" << names[i] << " - (" << c[i] << "))*(" << names[j] << " - (" << c[j] << "))";
    }
  }
  return text.str();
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

  TEST_CASE("expression target: projection and support equal a dense brute force of the surface, and are optimal") {
    // A superellipsoid |x|^4 + |y / 1.5|^4 + |z / 0.8|^4 <= 1: star-shaped about the origin with
    // the radius rho(d) = (dx^4 + (dy / 1.5)^4 + (dz / 0.8)^4)^(-1/4).
    const auto t = make_expression_target3("x^4 + (y/1.5)^4 + (z/0.8)^4 - 1");
    CHECK(t->warnings().empty());
    CHECK(t->is_convex());
    const auto rho = [](const Vec3& d) {
      return std::pow(std::pow(d.x(), 4) + std::pow(d.y() / 1.5, 4) + std::pow(d.z() / 0.8, 4), -0.25);
    };
    double widest = 0.0;  // the set is symmetric about the origin: its diameter is 2 max rho
    for (int i = 0; i < 400; ++i) {
      for (int j = 0; j <= 200; ++j) {
        const double a = 2 * std::numbers::pi * i / 400, b = std::numbers::pi * j / 200;
        widest = std::max(widest, 2.0 * rho(Vec3(std::sin(b) * std::cos(a), std::sin(b) * std::sin(a), std::cos(b))));
      }
    }
    CHECK(t->size() == doctest::Approx(widest).epsilon(1e-3));
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-3.0, 3.0);
    int outside = 0;
    for (int k = 0; k < 16 / k_sweep_stride; ++k) {
      const Vec3 q(u(rng), u(rng), u(rng));
      const ProjectionOf<3> p = t->project(q);
      CAPTURE(q);
      if (p.inside) {
        CHECK(t->h(q) <= 0.0);
        continue;
      }
      ++outside;
      const double brute = radial_brute_distance(rho, q);
      CHECK(std::abs(p.distance - brute) <= 1e-9);
      CHECK(std::abs(t->h(p.point)) <= 1e-12);
      CHECK(((q - p.point).normalized() - t->jet(p.point).gradient.normalized()).norm() <= 1e-9);
    }
    CHECK(outside >= 8 / k_sweep_stride);
    for (const Vec3& d : {Vec3(1, 0, 0), Vec3(0.3, -0.2, 0.9), Vec3(-1, -1, 1), Vec3(1, 1, 1)}) {
      const Vec3 n = d.normalized();
      const SupportOf<3> s = t->support(n);
      double best = -std::numeric_limits<double>::infinity();
      for (int i = 0; i < 400; ++i) {
        for (int j = 0; j <= 200; ++j) {
          const double a = 2 * std::numbers::pi * i / 400, b = std::numbers::pi * j / 200;
          const Vec3 e(std::sin(b) * std::cos(a), std::sin(b) * std::sin(a), std::cos(b));
          best = std::max(best, n.dot(rho(e) * e));
        }
      }
      CAPTURE(n);
      CHECK(s.value >= best - 1e-12);
      CHECK(s.value - best <= 1e-3);
      CHECK(std::abs(t->h(s.point)) <= 1e-12);
      CHECK((t->jet(s.point).gradient.normalized() - n).norm() <= 1e-9);
    }
  }

  TEST_CASE("expression target: h for a sphere or an ellipsoid is the built-in shape (projection, B, attack point)") {
    const Vec3 c(0.5, -1, 0.25), a(2, 1, 0.7), angles(30, 20, 10);
    const std::pair<std::shared_ptr<const TargetSet<3>>, std::shared_ptr<const TargetSet<3>>> pairs[] = {
        {make_sphere_target(c, 1.5), make_expression_target3("(x - 0.5)^2 + (y + 1)^2 + (z - 0.25)^2 - 2.25")},
        {make_ellipsoid_target(c, a, angles), make_expression_target3(ellipsoid_expression(c, a, angles))}};
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-4.0, 4.0);
    for (const auto& pair : pairs) {
      const auto& shape = pair.first;
      const auto& text = pair.second;
      CAPTURE(text->description());
      CHECK(text->warnings().empty());
      CHECK(text->size() == doctest::Approx(shape->size()).epsilon(1e-3));
      for (int k = 0; k < 12; ++k) {
        const Vec3 q = c + Vec3(u(rng), u(rng), u(rng));
        const ProjectionOf<3> ps = shape->project(q), pt = text->project(q);
        CHECK(ps.inside == pt.inside);
        CHECK((ps.point - pt.point).norm() <= 1e-9);
        const Vec3 n = Vec3(u(rng), u(rng), u(rng)).normalized();
        CHECK((shape->support(n).point - text->support(n).point).norm() <= 1e-9);
      }
      int attacks = 0;
      for (int k = 0; k < 40; ++k) {
        const GameState3 s{c + Vec3(u(rng), u(rng), u(rng)), c + 0.7 * Vec3(u(rng), u(rng), u(rng))};
        if (shape->h(s.evader) <= 0.0) continue;
        const double b = barrier(*shape, s, 0.7);
        CHECK(barrier(*text, s, 0.7) == doctest::Approx(b).epsilon(1e-9));
        if (b > 0.0 || attacks >= 3) continue;
        ++attacks;
        const AttackPointOf<3> as = solve_attack_point(*shape, s.pursuer, s.evader, 0.7, AttackSolver::ipopt);
        const AttackPointOf<3> at = solve_attack_point(*text, s.pursuer, s.evader, 0.7, AttackSolver::ipopt);
        CHECK(as.converged);
        CHECK(at.converged);
        CHECK((as.point - at.point).norm() <= 1e-9);
      }
      CHECK(attacks >= 2);
    }
  }

  TEST_CASE("expression target: empty, unbounded, non-convex, non-smooth, interior_point, strict and accept") {
    CHECK_THROWS_WITH_AS(static_cast<void>(make_expression_target3("x^2 + y^2 + z^2 + 1")),
                         doctest::Contains("target is empty: h(x, y, z) = 'x^2 + y^2 + z^2 + 1' is >= 0"), Error);
    CHECK_THROWS_WITH_AS(static_cast<void>(make_expression_target3("x^2 + y^2 - 1 + 0*z")),
                         doctest::Contains("target is unbounded: h stays <= 0 along the ray"), Error);
    CHECK_THROWS_WITH_AS(static_cast<void>(make_expression_target3("x^2 + y^2 + (z - 1)^2")),
                         doctest::Contains("target is empty"), Error);  // one point: no interior
    // Two balls: a second part, reported where h is lowest; a peanut curves inward at its waist.
    const auto two = make_expression_target3("min(x^2 + y^2 + z^2 - 1, (x - 3)^2 + y^2 + z^2 - 1)");
    REQUIRE(two->warnings().size() == 1);
    CHECK(two->warnings().front() == "target is not convex: h < 0 at (3, 0, 0), outside the part of {h <= 0} around "
                                     "the interior point (0, 0, 0) (a second part, or one hidden behind its surface)");
    CHECK(!two->is_convex());
    const std::string peanut = "(x^2 + y^2 + z^2)^2 - 4*x^2 - 0.5";
    const auto p = make_expression_target3(peanut);
    REQUIRE(p->warnings().size() == 1);
    CHECK(p->warnings().front().rfind("target is not convex: its surface curves inward near (", 0) == 0);
    TargetOptionsOf<3> strict;
    strict.strict = true;
    CHECK_THROWS_WITH_AS(static_cast<void>(make_expression_target3(peanut, strict)),
                         doctest::Contains("an error under --strict; drop --strict"), Error);
    strict.accept_non_convex = true;
    const auto accepted = make_expression_target3(peanut, strict);
    CHECK(accepted->warnings().empty());
    CHECK(accepted->accepted_warnings().size() == 1);
    CHECK(!accepted->is_convex());
    // A cube: creases where grad h jumps.
    const auto cube = make_expression_target3("max(abs(x), abs(y), abs(z)) - 1");
    REQUIRE(cube->warnings().size() == 1);
    CHECK(cube->warnings().front().find("target boundary is not smooth at (") == 0);
    CHECK(cube->warnings().front().find("an edge or a corner, where the normal turns by 90 degrees") != std::string::npos);
    const ProjectionOf<3> corner = cube->project({3, 2, 4});
    CHECK((corner.point - Vec3(1, 1, 1)).norm() <= 1e-9);
    const ProjectionOf<3> face = cube->project({3, 0.2, -0.4});
    CHECK((face.point - Vec3(1, 0.2, -0.4)).norm() <= 1e-9);
    // A cone's apex: grad h = 0 there.
    const auto cone = make_expression_target3("max(x^2 + y^2 - (1 - z)^2, -z, z - 1)");
    CHECK(!cone->warnings().empty());
    // interior_point: used, and checked.
    TargetOptionsOf<3> at;
    at.interior_point = Vec3(5.2, 0, 0);
    const auto far = make_expression_target3("(x - 5)^2 + y^2 + z^2 - 1", at);
    CHECK((far->interior_point() - Vec3(5.2, 0, 0)).norm() == 0.0);
    CHECK(far->project({8, 0, 0}).distance == doctest::Approx(2.0).epsilon(1e-12));
    at.interior_point = Vec3(0, 0, 0);
    CHECK_THROWS_WITH_AS(static_cast<void>(make_expression_target3("(x - 5)^2 + y^2 + z^2 - 1", at)),
                         doctest::Contains("target.interior_point (0, 0, 0) is not inside the target"), Error);
  }
}
