// Closed triangle meshes: the geodesic sphere, a target's surface by its Gauss map, and the
// barrier surface B = 0, checked closed, consistently oriented and on B = 0.

#include <doctest/doctest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <map>
#include <numbers>
#include <utility>

#include "test_support.hpp"
#include "tptdg/error.hpp"
#include "tptdg/game.hpp"
#include "tptdg/surface_mesh.hpp"
#include "tptdg/target3.hpp"

using namespace tptdg;

namespace {

// Every directed edge (i, j) of the triangles appears once, and its reverse (j, i) once: every
// edge is in exactly two triangles, which turn the same way (a consistently oriented closed
// surface). No triangle is degenerate in its indices.
bool closed_and_oriented(const TriangleMesh& m) {
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : m.triangles) {
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return false;
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  }
  for (const auto& [edge, count] : directed) {
    const auto reverse = directed.find({edge.second, edge.first});
    if (count != 1 || reverse == directed.end() || reverse->second != 1) return false;
  }
  return true;
}

// The signed volume enclosed (divergence theorem): positive when the triangles turn
// counter-clockwise seen from outside.
double signed_volume(const TriangleMesh& m) {
  double v = 0.0;
  for (const auto& t : m.triangles) v += m.vertices[t[0]].dot(m.vertices[t[1]].cross(m.vertices[t[2]])) / 6.0;
  return v;
}

}  // namespace

TEST_SUITE("surface_mesh") {
  TEST_CASE("geodesic_sphere: 10 m^2 + 2 unit vertices, 20 m^2 triangles, closed, outward") {
    for (const int m : {1, 2, 5, 8}) {
      const TriangleMesh s = geodesic_sphere(m);
      CAPTURE(m);
      CHECK(s.vertices.size() == static_cast<std::size_t>(10 * m * m + 2));
      CHECK(s.triangles.size() == static_cast<std::size_t>(20 * m * m));
      for (const Vec3& v : s.vertices) CHECK(std::abs(v.norm() - 1.0) <= 1e-15);
      CHECK(closed_and_oriented(s));
      CHECK(signed_volume(s) > 0.0);
      CHECK(signed_volume(s) < 4.0 * std::numbers::pi / 3.0);
    }
    CHECK(signed_volume(geodesic_sphere(16)) == doctest::Approx(4.0 * std::numbers::pi / 3.0).epsilon(2e-3));
    CHECK(geodesic_frequency(642) == 8);
    CHECK(geodesic_frequency(500) == 7);
    CHECK(geodesic_frequency(1) == 1);
  }

  TEST_CASE("target_surface_mesh: every vertex on the surface with its normal, closed, encloses the volume") {
    const Vec3 a(2, 1, 0.5);
    const auto t = make_ellipsoid_target({1, 0, -1}, a, {20, 30, 40});
    const TriangleMesh m = target_surface_mesh(*t, 3000);
    CHECK(m.vertices.size() == m.normals.size());
    CHECK(m.vertices.size() >= 2000);
    for (std::size_t i = 0; i < m.vertices.size(); ++i) {
      CHECK(std::abs(t->h(m.vertices[i])) <= 1e-13);
      CHECK((t->jet(m.vertices[i]).gradient.normalized() - m.normals[i]).norm() <= 1e-12);
    }
    CHECK(closed_and_oriented(m));
    // Translation changes no signed volume of a closed mesh; an inscribed polyhedron is smaller.
    const double exact = 4.0 * std::numbers::pi / 3.0 * a.prod();
    CHECK(signed_volume(m) < exact);
    CHECK(signed_volume(m) == doctest::Approx(exact).epsilon(1e-2));
  }

  TEST_CASE("barrier_surface: every vertex has |B| <= 1e-9, the mesh is closed, oriented and holds the target") {
    const Vec3 xp(0.5, -3, 1);
    for (const double gamma : {0.3, 0.7, 0.95}) {
      for (const auto& t : {make_sphere_target({0, 0, 0}, 1.0), make_ellipsoid_target({0, 1, 0}, {2, 1, 0.6}, {15, 25, 35}),
                            make_expression_target3("x^4 + (y - 1)^4 + 2*(x + z)^2 + z^2 - 1")}) {
        const TriangleMesh m = barrier_surface(*t, xp, gamma, 2000);
        CAPTURE(gamma);
        CAPTURE(t->description());
        double worst = 0.0;
        for (const Vec3& e : m.vertices) worst = std::max(worst, std::abs(barrier(*t, GameState3{xp, e}, gamma)));
        CHECK(worst <= 1e-9);
        CHECK(closed_and_oriented(m));
        CHECK(signed_volume(m) > 0.0);
        CHECK(m.normals.empty());
        // Evader starts just inside the surface (towards the target) lose, just outside win.
        const Vec3 c = t->interior_point();
        int agree = 0;
        for (std::size_t i = 0; i < m.vertices.size(); i += 97) {
          const Vec3& e = m.vertices[i];
          agree += barrier(*t, GameState3{xp, e + 1e-4 * (c - e)}, gamma) <= 0.0 &&
                   barrier(*t, GameState3{xp, e - 1e-4 * (c - e)}, gamma) > 0.0;
        }
        CHECK(agree == static_cast<int>((m.vertices.size() + 96) / 97));
      }
    }
    const auto sphere = make_sphere_target({0, 0, 0}, 1.0);
    CHECK_THROWS_WITH_AS(static_cast<void>(barrier_surface(*sphere, xp, 1.5, 100)), doctest::Contains("gamma"), Error);
  }
}
