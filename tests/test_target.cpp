#include <doctest/doctest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <random>
#include <thread>

#include "brute_force_curve.hpp"
#include "curve_projection.hpp"
#include "test_support.hpp"
#include "tptdg/dispersal_curve.hpp"
#include "tptdg/attack_point.hpp"
#include "tptdg/error.hpp"
#include "tptdg/game.hpp"
#include "tptdg/target.hpp"

using namespace tptdg;

namespace {

constexpr const char* k_paper = "x^4 + x^2*y^2 - 2*x*y^2 - 2*y^3 + y^4";

// The nearest boundary point by brute force over a dense sampling, polished by golden section.
Vec2 brute_force_projection(const Target& t, const Vec2& c) {
  double best = std::numeric_limits<double>::infinity();
  Vec2 best_point;
  for (const auto& curve : t.boundary()) {
    for (const auto& s : curve->sample(20000)) {
      const double d = (s.point - c).norm();
      if (d < best) {
        best = d;
        best_point = s.point;
      }
    }
  }
  return best_point;
}

std::string first_warning(const Target& t) { return t.warnings().empty() ? "" : t.warnings().front(); }

TargetOptions strict_options() {
  TargetOptions o;
  o.strict = true;
  return o;
}

// Thin ellipses as expressions: aspect a/b from 10 to 1000 at several rotations, a = 2.
struct ThinEllipse {
  double aspect;
  double degrees;
  double a() const { return 2.0; }
  double b() const { return 2.0 / aspect; }
  std::string expression() const { return brute_force::ellipse_expression(a(), b(), degrees); }
};
std::vector<ThinEllipse> thin_ellipses() {
  std::vector<ThinEllipse> out;
  for (const double aspect : {10.0, 30.0, 100.0, 300.0, 1000.0}) {
    for (const double degrees : {0.0, 20.0, 45.0, 77.0, 135.0}) out.push_back({aspect, degrees});
  }
  return out;
}

// Convex polygons, counter-clockwise, as nested abs: hexagon, octagon, thin triangles, a tilted
// square.
std::vector<std::vector<Vec2>> polygons() {
  std::vector<std::vector<Vec2>> out;
  std::vector<Vec2> hexagon, octagon;
  for (int i = 0; i < 6; ++i) hexagon.push_back(brute_force::rotated({1.2, 0}, 60.0 * i + 10.0));
  for (int i = 0; i < 8; ++i) octagon.push_back(brute_force::rotated({1.0, 0}, 45.0 * i + 22.5));
  out.push_back(hexagon);
  out.push_back(octagon);
  out.push_back({{-2, -0.1}, {2, -0.1}, {0, 0.15}});
  out.push_back({{-1, -0.3}, {3, 0.1}, {-0.8, 0.05}});
  out.push_back({brute_force::rotated({1, 0}, 30), brute_force::rotated({0, 1}, 30),
                 brute_force::rotated({-1, 0}, 30), brute_force::rotated({0, -1}, 30)});
  return out;
}

}  // namespace

TEST_SUITE("target") {
  TEST_CASE("make_circle_target: closed-form projection, boundary and normals") {
    const auto t = make_circle_target({1, 2}, 0.5);
    const Projection p = t->project({4, 6});
    CHECK(p.point.x() == doctest::Approx(1 + 0.5 * 0.6).epsilon(1e-15));
    CHECK(p.point.y() == doctest::Approx(2 + 0.5 * 0.8).epsilon(1e-15));
    CHECK(p.distance == doctest::Approx(4.5).epsilon(1e-15));
    CHECK(t->project({1.1, 2.1}).inside);
    for (const auto& s : t->boundary().front()->samples()) {
      CHECK(std::abs(t->h(s.point)) < 1e-14);
      CHECK((s.normal - (s.point - Vec2(1, 2)) / 0.5).norm() < 1e-14);
    }
    CHECK(t->is_convex());
    CHECK(t->boundary().front()->length() == doctest::Approx(std::numbers::pi).epsilon(1e-5));
  }

  TEST_CASE("make_ellipse_target: projection exact to 1e-12 against brute force") {
    const auto t = make_ellipse_target({0.5, -1}, {3, 1}, 35);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-6, 6);
    for (int i = 0; i < 40; ++i) {
      const Vec2 c(u(rng), u(rng));
      const Projection p = t->project(c);
      if (p.inside) {
        CHECK(t->h(c) <= 0.0);
        continue;
      }
      CHECK(std::abs(t->h(p.point)) < 1e-13);
      // Optimality: c - p is along the outward normal.
      const Vec2 n = t->jet(p.point).gradient.normalized();
      CHECK(std::abs(cross(n, (c - p.point).normalized())) < 1e-12);
      CHECK(n.dot(c - p.point) > 0.0);
      CHECK(p.distance <= (brute_force_projection(*t, c) - c).norm() + 1e-12);
    }
  }

  TEST_CASE("make_expression_target: projection satisfies the optimality conditions to 1e-12") {
    for (const char* text : {"(x - 1)^2/4 + (y + 0.5)^2 - 1", "x^4 + y^4 - 1", "exp(x) + exp(-x) + y^2 - 3", k_paper}) {
      CAPTURE(text);
      const auto t = make_expression_target(text);
      std::mt19937 rng(11);
      std::uniform_real_distribution<double> u(-5, 5);
      for (int i = 0; i < 30; ++i) {
        const Vec2 c(u(rng), u(rng));
        const Projection p = t->project(c);
        if (p.inside) continue;
        const auto j = t->jet(p.point);
        CHECK(std::abs(j.value) / j.gradient.norm() < 1e-12);
        const bool at_corner = j.gradient.norm() < 1e-6;
        if (!at_corner) CHECK(std::abs(cross(j.gradient.normalized(), (c - p.point).normalized())) < 1e-11);
        CHECK(p.distance <= (brute_force_projection(*t, c) - c).norm() + 1e-12);
      }
    }
  }

  TEST_CASE("make_expression_target: a convex target has no warnings and an interior point") {
    const auto t = make_expression_target("x^2/9 + (y - 2)^2/4 - 1");
    CHECK(t->warnings().empty());
    CHECK(t->h(t->interior_point()) < 0.0);
    CHECK(t->boundary().size() == 1);
    CHECK(t->boundary().front()->corners().empty());
  }

  TEST_CASE("make_expression_target: the paper's target is flagged non-convex at (0, 0)") {
    const auto t = make_expression_target(k_paper);
    REQUIRE(t->warnings().size() == 1);
    const std::string w = first_warning(*t);
    CHECK(w.find("not convex") != std::string::npos);
    CHECK(w.find("second lobe") != std::string::npos);
    CHECK(w.find("touches the main one at (0, 0)") != std::string::npos);
    CHECK(w.find("grad h = 0") != std::string::npos);
    REQUIRE(t->boundary().size() == 2);
    // The small lobe lies near (0.1, -0.08) and is much shorter than the main one.
    const auto& lobe = *t->boundary()[1];
    CHECK(lobe.length() < 0.2 * t->boundary()[0]->length());
    CHECK(lobe.bounding_disk().first.x() > 0.0);
    CHECK(lobe.bounding_disk().first.y() < 0.0);
    // The corner at the origin is found exactly.
    REQUIRE(t->boundary()[0]->corners().size() == 1);
    CHECK(t->boundary()[0]->corners()[0].point.norm() < 1e-12);
  }

  TEST_CASE("make_expression_target: parts of a union far from each other are all found") {
    // Discs of radius 1 with centres 4 and 12 apart: the second meets the first search box at
    // most at a point where h = 0, or not at all; the wider box finds it.
    for (const double half_gap : {2.0, 6.0}) {
      CAPTURE(half_gap);
      const std::string g = std::to_string(static_cast<int>(half_gap));
      const auto t = make_expression_target("min((x - " + g + ")^2 + y^2 - 1, (x + " + g + ")^2 + y^2 - 1)");
      REQUIRE(t->boundary().size() == 2);
      CHECK(first_warning(*t).find("second lobe") != std::string::npos);
      CHECK(first_warning(*t).find("apart from the main one") != std::string::npos);
      // Each part is its own unit disc, and the projection sees both.
      for (const double x : {-half_gap, half_gap}) {
        const Vec2 c(x, 3.0);
        CHECK(t->project(c).distance == doctest::Approx(2.0).epsilon(1e-12));
      }
    }
  }

  TEST_CASE("make_expression_target: --strict turns the warning into an error") {
    TargetOptions strict;
    strict.strict = true;
    CHECK_THROWS_WITH_AS(make_expression_target(k_paper, strict), doctest::Contains("--strict"), Error);
  }

  TEST_CASE("make_expression_target: a dent is a non-convexity warning") {
    const auto t = make_expression_target("x^2 + y^2 - 1 - 0.9*exp(-8*((x-1)^2 + y^2))");
    CHECK(first_warning(*t).find("curves inward") != std::string::npos);
  }

  TEST_CASE("make_expression_target: empty and unbounded targets are errors") {
    CHECK_THROWS_WITH_AS(make_expression_target("x^2 + y^2 + 1"), doctest::Contains("target is empty"), Error);
    CHECK_THROWS_WITH_AS(make_expression_target("x - y"), doctest::Contains("target is unbounded"), Error);
    CHECK_THROWS_WITH_AS(make_expression_target("x^2 - y"), doctest::Contains("target is unbounded"), Error);
    // h constant along some rays, and undefined (NaN) for x <= 0: an error, not an endless march.
    CHECK_THROWS_WITH_AS(make_expression_target("log(x)"), doctest::Contains("target is unbounded"), Error);
    // Defined for x < 0 only on the lines y = n: the march along them crawled for hours (found by
    // fuzzing); the rays' step budget makes it an error naming a ray, in about a second. So are
    // thousands of islands beside a disc, and a long h with many parts (fewer steps, each dearer).
    std::string discs = "min(";
    for (int i = -5; i <= 5; ++i) {
      for (int j = -5; j <= 5; ++j) {
        discs += (discs.size() > 4 ? ", " : "") + std::string("(x - ") + std::to_string(0.03 * i) + ")^2 + (y - " +
                 std::to_string(0.03 * j) + ")^2 - " + (i == 0 && j == 0 ? "0.000225" : "0.000064");
      }
    }
    for (const std::string& text : {std::string("5^x^y - 2 + x"), std::string("min(x^2 + y^2 - 0.25, sin(40*x)*sin(40*y) + 0.99)"),
                                    discs + ")"}) {
      CAPTURE(text.substr(0, 60));
      const auto start = std::chrono::steady_clock::now();
      CHECK_THROWS_WITH_AS(make_expression_target(text), doctest::Contains("target boundary not traced: its search along rays took over"),
                           Error);
      CHECK(std::chrono::steady_clock::now() - start < std::chrono::seconds(60));  // a hang guard, not a speed test
    }
    TargetOptions outside;
    outside.interior_point = Vec2(5, 5);
    CHECK_THROWS_WITH_AS(make_expression_target("x^2 + y^2 - 1", outside), doctest::Contains("not inside"), Error);
  }

  TEST_CASE("make_expression_target: h undefined or its gradient singular at the centre") {
    // sqrt(x^2 + y^2) has no gradient at the origin, where the boundary march starts: the unit
    // circle all the same, with exact boundary points and normals.
    const auto t = make_expression_target("sqrt(x^2 + y^2) - 1");
    for (const auto& r : t->boundary().front()->reference()) {
      CHECK(r.point.norm() == doctest::Approx(1.0).epsilon(1e-12));
      CHECK((r.normal - r.point).norm() < 1e-9);
    }
    // A target defined only on part of the plane: outside x > -1 the logarithm is NaN.
    const auto half = make_expression_target("x^2 + y^2 - 1 + 0*log(x + 1)");
    CHECK(half->project({3, 0}).point.x() == doctest::Approx(1.0).epsilon(1e-12));
  }

  TEST_CASE("make_expression_target: corners where grad h jumps are found and named") {
    const auto diamond = make_expression_target("abs(x) + abs(y) - 1");
    const auto& corners = diamond->boundary().front()->corners();
    REQUIRE(corners.size() == 4);
    for (const Corner& c : corners) {
      CAPTURE(c.point);
      CHECK(std::abs(std::abs(c.point.x()) + std::abs(c.point.y()) - 1.0) < 1e-12);
      CHECK(std::min(std::abs(c.point.x()), std::abs(c.point.y())) < 1e-9);  // a vertex
      // The cone's normals are the two edges' normals, 90 degrees apart.
      CHECK(std::abs(c.normal_before.dot(c.normal_after)) < 1e-9);
    }
    REQUIRE(diamond->warnings().size() == 4);
    CHECK(diamond->warnings().front().find("a corner, where the normal turns by 90 degrees") != std::string::npos);
    // A smooth but sharply curved boundary (an ellipse of aspect 20) has none.
    const auto thin = make_expression_target("x^2 + 400*y^2 - 1");
    CHECK(thin->boundary().front()->corners().empty());
    CHECK(thin->warnings().empty());
  }

  TEST_CASE("make_expression_target: rotated thin ellipses are convex, smooth and sampled round the tips") {
    for (const ThinEllipse& e : thin_ellipses()) {
      CAPTURE(e.expression());
      std::shared_ptr<const Target> t;
      REQUIRE_NOTHROW(t = make_expression_target(e.expression(), strict_options()));  // no warning
      REQUIRE(t->boundary().size() == 1);
      const BoundaryCurve& c = *t->boundary().front();
      CHECK(c.corners().empty());
      const auto& ref = c.reference();
      double worst_turn = 0.0;
      for (std::size_t i = 0; i < ref.size(); ++i) {
        CHECK(std::abs(t->h(ref[i].point)) < 1e-12);
        worst_turn = std::max(worst_turn, turn_angle(ref[i].normal, ref[(i + 1) % ref.size()].normal));
      }
      CHECK(worst_turn <= BoundaryCurve::k_max_turn);
      // A reference point at each tip, to within the turn bound times the tip's radius b^2 / a.
      for (const double side : {1.0, -1.0}) {
        const Vec2 tip = brute_force::rotated({side * e.a(), 0}, e.degrees);
        double nearest = std::numeric_limits<double>::infinity();
        for (const auto& r : ref) nearest = std::min(nearest, (r.point - tip).norm());
        CHECK(nearest <= BoundaryCurve::k_max_turn * e.b() * e.b() / e.a());
      }
      const auto builtin = make_ellipse_target({0, 0}, {e.a(), e.b()}, e.degrees);
      CHECK(c.length() == doctest::Approx(builtin->boundary().front()->length()).epsilon(1e-4));
    }
  }

  TEST_CASE("solve_attack_point: an expression ellipse gives the built-in ellipse's attack point") {
    // Random attack-set states round each ellipse; where the built-in ellipse's answer is
    // certified (Newton converged), the expression's must equal it. Evaders near the boundary
    // are left out (their sharp minimum is the attack point's own concern, not sampling's).
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (const ThinEllipse& e : thin_ellipses()) {
      CAPTURE(e.expression());
      const auto expr = make_expression_target(e.expression());
      const auto builtin = make_ellipse_target({0, 0}, {e.a(), e.b()}, e.degrees);
      int compared = 0;
      for (int i = 0; i < 40; ++i) {
        const Vec2 pursuer(3.0 * u(rng), 3.0 * u(rng)), evader(3.0 * u(rng), 1.5 * u(rng));
        const double gamma = 0.725 + 0.225 * u(rng);
        const AttackPoint want = solve_attack_point(*builtin, pursuer, evader, gamma, AttackSolver::newton);
        if (builtin->project(evader).distance < 0.05 || !want.converged || !(want.objective <= 0.0)) continue;
        CAPTURE(pursuer);
        CAPTURE(evader);
        const AttackPoint got = solve_attack_point(*expr, pursuer, evader, gamma, AttackSolver::newton);
        CHECK(got.objective == doctest::Approx(want.objective).epsilon(1e-9));
        CHECK((got.point - want.point).norm() < 1e-6);
        ++compared;
      }
      CHECK(compared >= 10);
    }
  }

  TEST_CASE("make_expression_target: polygons in nested abs are one part with each corner once") {
    for (const auto& vertices : polygons()) {
      const std::string text = brute_force::polygon_expression(vertices);
      CAPTURE(text);
      const auto t = make_expression_target(text);
      REQUIRE(t->boundary().size() == 1);
      const auto& corners = t->boundary().front()->corners();
      CHECK(corners.size() == vertices.size());
      for (const Vec2& v : vertices) {
        const auto at_v = std::count_if(corners.begin(), corners.end(), [&](const Corner& c) { return (c.point - v).norm() < 1e-9; });
        CHECK(at_v == 1);
      }
      // One warning per corner, and no other: nothing about convexity.
      CHECK(t->warnings().size() == vertices.size());
      for (const std::string& w : t->warnings()) CHECK(w.find("a corner, where the normal turns by") != std::string::npos);
      CHECK_THROWS_WITH_AS(make_expression_target(text, strict_options()), doctest::Contains("not smooth"), Error);
    }
  }

  TEST_CASE("make_expression_target: the square max(|x|, |y|) - 1 has its four corners") {
    const auto square = make_expression_target("max(abs(x), abs(y)) - 1");
    REQUIRE(square->boundary().size() == 1);
    const auto& corners = square->boundary().front()->corners();
    REQUIRE(corners.size() == 4);
    for (const Corner& c : corners) {
      CAPTURE(c.point);
      CHECK(std::abs(std::abs(c.point.x()) - 1.0) < 1e-9);
      CHECK(std::abs(std::abs(c.point.y()) - 1.0) < 1e-9);
      // The cone runs from one side's normal to the next, a quarter turn counter-clockwise.
      CHECK(std::abs(c.normal_before.dot(c.normal_after)) < 1e-9);
      CHECK(cross(c.normal_before, c.normal_after) > 0.99);
    }
    // Corners, and nothing about convexity.
    CHECK(square->warnings().size() == 4);
    for (const std::string& w : square->warnings()) CHECK(w.find("a corner, where the normal turns by 90 degrees") != std::string::npos);
    // The projection against the closed form of the square.
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-4.0, 4.0);
    for (int i = 0; i < 200; ++i) {
      const Vec2 c(u(rng), u(rng));
      CAPTURE(c);
      const Vec2 want(std::clamp(c.x(), -1.0, 1.0), std::clamp(c.y(), -1.0, 1.0));
      CHECK((square->project(c).point - want).norm() < 1e-12);
    }
  }

  TEST_CASE("make_expression_target: max of convex functions is convex, min (a union) is not") {
    // The lens where two discs overlap: convex, with two corners.
    const auto lens = make_expression_target("max(x^2 + y^2 - 1, (x - 0.8)^2 + y^2 - 1)");
    REQUIRE(lens->boundary().front()->corners().size() == 2);
    for (const std::string& w : lens->warnings()) {
      CAPTURE(w);
      CHECK(w.find("not convex") == std::string::npos);
      CHECK(w.find("a corner") != std::string::npos);
    }
    CHECK(lens->boundary().front()->convex());
    // Their union: the boundary turns inward where the circles cross, at (0.4, +-0.917).
    const auto both = make_expression_target("min(x^2 + y^2 - 1, (x - 0.8)^2 + y^2 - 1)");
    CHECK_FALSE(both->is_convex());
    CHECK_FALSE(both->boundary().front()->convex());
    int inward = 0;
    for (const std::string& w : both->warnings()) {
      CAPTURE(w);
      CHECK(w.find("target is not convex") != std::string::npos);
      inward += w.find("turns inward at a corner at (0.4, ") != std::string::npos;
    }
    CHECK(inward == 2);
    CHECK_THROWS_WITH_AS(make_expression_target("min(x^2 + y^2 - 1, (x - 0.8)^2 + y^2 - 1)", strict_options()),
                         doctest::Contains("not convex"), Error);
    // The union's projection is still the global nearest point: against brute force.
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> u(-3.0, 3.0);
    for (int i = 0; i < 100; ++i) {
      const Vec2 c(u(rng), u(rng));
      if (both->h(c) <= 0.0) continue;
      CAPTURE(c);
      const double want = std::min(std::abs(c.norm() - 1.0), std::abs((c - Vec2(0.8, 0)).norm() - 1.0));
      CHECK(both->project(c).distance == doctest::Approx(want).epsilon(1e-10));
    }
  }

  TEST_CASE("make_polygon_target: projection exact against every edge, either orientation") {
    for (const auto& ccw : polygons()) {
      const auto cw_list = std::vector<Vec2>(ccw.rbegin(), ccw.rend());
      const auto t = make_polygon_target(ccw);
      const auto cw = make_polygon_target(cw_list);
      CHECK(t->warnings().empty());
      REQUIRE(t->boundary().size() == 1);
      // A corner at each vertex, its cone from the previous edge's normal to the next one's.
      const auto& corners = t->boundary().front()->corners();
      REQUIRE(corners.size() == ccw.size());
      for (std::size_t i = 0; i < ccw.size(); ++i) {
        const auto it = std::find_if(corners.begin(), corners.end(), [&](const Corner& c) { return c.point == ccw[i]; });
        REQUIRE(it != corners.end());
        const Vec2 before = ccw[i] - ccw[(i + ccw.size() - 1) % ccw.size()], after = ccw[(i + 1) % ccw.size()] - ccw[i];
        CHECK((it->normal_before - Vec2(before.y(), -before.x()).normalized()).norm() < 1e-15);
        CHECK((it->normal_after - Vec2(after.y(), -after.x()).normalized()).norm() < 1e-15);
      }
      for (const auto& s : t->boundary().front()->samples()) CHECK(std::abs(t->h(s.point)) < 1e-14);
      std::mt19937 rng(17);
      std::uniform_real_distribution<double> u(-5.0, 5.0);
      for (int i = 0; i < 300; ++i) {
        const Vec2 c(u(rng), u(rng));
        CAPTURE(c);
        // Brute force: the nearest of every edge's nearest point, each by its own clamped foot.
        double want = std::numeric_limits<double>::infinity();
        bool inside = true;
        for (std::size_t k = 0; k < ccw.size(); ++k) {
          const Vec2 a = ccw[k], b = ccw[(k + 1) % ccw.size()];
          inside = inside && cross(b - a, c - a) >= 0.0;
          const double f = std::clamp((c - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
          want = std::min(want, (a + f * (b - a) - c).norm());
        }
        const Projection p = t->project(c);
        CHECK(p.inside == inside);
        CHECK(p.distance == doctest::Approx(inside ? 0.0 : want).epsilon(1e-14).scale(1.0));
        CHECK((p.point - cw->project(c).point).norm() < 1e-14);
        if (!inside) CHECK(std::abs((p.point - c).norm() - p.distance) < 1e-14);
      }
    }
  }

  TEST_CASE("make_polygon_target: the same set as max() of its half-planes, and B against brute force") {
    for (const auto& vertices : polygons()) {
      const auto poly = make_polygon_target(vertices);
      std::string text = "max(";
      for (std::size_t i = 0; i < vertices.size(); ++i) {
        const Vec2 e = vertices[(i + 1) % vertices.size()] - vertices[i];
        const Vec2 n = Vec2(e.y(), -e.x()).normalized();
        text += (i ? ", " : "") + brute_force::number(n.x()) + "*x + " + brute_force::number(n.y()) + "*y - " +
                brute_force::number(n.dot(vertices[i]));
      }
      text += ")";
      CAPTURE(text);
      const auto expr = make_expression_target(text);
      REQUIRE(expr->boundary().size() == 1);
      CHECK(expr->boundary().front()->corners().size() == vertices.size());
      std::mt19937 rng(23);
      std::uniform_real_distribution<double> u(-4.0, 4.0);
      for (int i = 0; i < 100; ++i) {
        const Vec2 z(u(rng), u(rng));
        CHECK(poly->h(z) == doctest::Approx(expr->h(z)).epsilon(1e-12).scale(1.0));
        const GameState state{{u(rng), u(rng)}, {u(rng), u(rng)}};
        const double gamma = 0.5 + 0.45 * (u(rng) + 4.0) / 8.0;
        CAPTURE(state.pursuer);
        CAPTURE(state.evader);
        CAPTURE(gamma);
        const double b = barrier(*poly, state, gamma);
        CHECK(b == doctest::Approx(barrier(*expr, state, gamma)).epsilon(1e-10).scale(1.0));
        // Brute force: B = dist(C, polygon) - R from the Apollonius circle's closed form and the
        // polygon's boundary sampled at 5000 steps per edge (or 0 inside). A sample is at most
        // half a step w from the nearest point, so the sampled distance d exceeds the true one
        // by at most (w / 2)^2 / (2 d).
        const double k = 1.0 - gamma * gamma;
        const Vec2 centre = (state.evader - gamma * gamma * state.pursuer) / k;
        const double radius = gamma * (state.evader - state.pursuer).norm() / k;
        double d = std::numeric_limits<double>::infinity(), step = 0.0;
        bool inside = true;
        for (std::size_t e = 0; e < vertices.size(); ++e) {
          const Vec2 a = vertices[e], c = vertices[(e + 1) % vertices.size()];
          inside = inside && cross(c - a, centre - a) >= 0.0;
          step = std::max(step, (c - a).norm() / 5000.0);
          for (int j = 0; j <= 5000; ++j) d = std::min(d, (a + (j / 5000.0) * (c - a) - centre).norm());
        }
        const double want = (inside ? 0.0 : d) - radius;
        CHECK(b <= want + 1e-12);
        CHECK(want - b <= (inside ? 1e-12 : 1e-12 + step * step / (8.0 * d)));
      }
    }
  }

  TEST_CASE("make_polygon_target: degenerate, non-convex and self-intersecting lists are errors") {
    struct Case {
      std::vector<Vec2> vertices;
      const char* message;
    };
    const Case cases[] = {
        {{{0, 0}, {1, 0}}, "at least three vertices, got 2"},
        {{}, "at least three vertices, got 0"},
        {{{0, 0}, {1, 0}, {1, 1}, {1, 0}}, "vertices 1 and 3 are the same point (1, 0)"},
        {{{0, 0}, {1, 0}, {2, 0}, {1, 1}}, "not convex at vertex 1 (1, 0) (it lies on the line of its neighbours)"},
        {{{0, 0}, {2, 0}, {1, 0.5}, {2, 2}, {0, 2}}, "not convex at vertex 2"},
        {{{0, 0}, {1, 1}, {1, 0}, {0, 1}}, "intersects itself (edges 0 and 2 cross)"},
        {{brute_force::rotated({1, 0}, 0), brute_force::rotated({1, 0}, 144), brute_force::rotated({1, 0}, 288),
          brute_force::rotated({1, 0}, 72), brute_force::rotated({1, 0}, 216)},
         "intersects itself"},
        {{{0, 0}, {1, 0}, {0, std::numeric_limits<double>::quiet_NaN()}}, "finite coordinates"},
        {{{0, 0}, {1, 0}, {0, 2e9}}, "over the limit coordinate"},
    };
    for (const auto& c : cases) {
      CAPTURE(c.message);
      try {
        (void)make_polygon_target(c.vertices);
        FAIL("no error");
      } catch (const Error& e) {
        const std::string what = e.what();
        CHECK(what.find(c.message) != std::string::npos);
        CHECK(what.find("target.polygon.vertices") != std::string::npos);
        CHECK(what.find('\n') == std::string::npos);
      }
    }
  }

  TEST_CASE("Target::support: closed forms and the boundary search against brute force, global over a union's parts") {
    struct Case {
      std::shared_ptr<const Target> target;
      std::function<double(const Vec2&)> sigma;  // independent
    };
    const std::vector<Vec2> square = {{1, 1}, {-1, 1}, {-1, -1}, {1, -1}};
    const auto max_over = [](const std::vector<Vec2>& ps, const Vec2& n) {
      double best = -std::numeric_limits<double>::infinity();
      for (const Vec2& p : ps) best = std::max(best, n.dot(p));
      return best;
    };
    const auto dense = [&](const Target& t) {  // the traced boundary, densely
      std::vector<Vec2> ps;
      for (const auto& curve : t.boundary()) {
        for (const auto& b : curve->sample(100000)) ps.push_back(b.point);
      }
      return ps;
    };
    const auto paper = make_expression_target(k_paper);
    const std::vector<Vec2> paper_points = dense(*paper);
    const std::vector<Case> cases = {
        {make_circle_target({0.5, -0.3}, 1.2), [](const Vec2& n) { return n.dot(Vec2(0.5, -0.3)) + 1.2; }},
        // sigma of the ellipse (x/a)^2 + (y/b)^2 <= 1 rotated by 30 degrees: |diag(a, b) R^T n|.
        {make_ellipse_target({1, 2}, {3, 0.5}, 30),
         [](const Vec2& n) {
           const Vec2 local = brute_force::rotated(n, -30);
           return n.dot(Vec2(1, 2)) + std::hypot(3 * local.x(), 0.5 * local.y());
         }},
        {make_polygon_target(square), [&](const Vec2& n) { return max_over(square, n); }},
        {make_expression_target("max(abs(x), abs(y)) - 1"), [&](const Vec2& n) { return max_over(square, n); }},
        {make_expression_target("(x - 1)^2/9 + (y - 2)^2/0.25 - 1"),
         [](const Vec2& n) { return n.dot(Vec2(1, 2)) + std::hypot(3 * n.x(), 0.5 * n.y()); }},
        // Two disjoint discs: the support is the larger of theirs.
        {make_expression_target("min(x^2 + y^2 - 1, (x - 3)^2 + y^2 - 0.25)"),
         [](const Vec2& n) { return std::max(n.norm(), n.dot(Vec2(3, 0)) + 0.5); }},
        {paper, [&](const Vec2& n) { return max_over(paper_points, n); }},
    };
    for (const Case& c : cases) {
      CAPTURE(c.target->description());
      for (int k = 0; k < 360; k += 7) {
        const Vec2 n = brute_force::rotated({1, 0}, k + 0.5);
        CAPTURE(n);
        const Support s = c.target->support(n);
        CHECK(s.value == doctest::Approx(c.sigma(n)).epsilon(1e-9));
        CHECK(std::abs(n.dot(s.point) - s.value) < 1e-12);
        CHECK(std::abs(c.target->h(s.point)) < 1e-9);
      }
    }
  }

  TEST_CASE("project_onto_boundary: the block seed scan gives the every-sample scan's answer, bit for bit") {
    // Near-dispersal centres (two nearest points, equally near to rounding), near-boundary ones
    // (where the cut is tightest), far ones, on thin, sharp, cornered and many-part targets.
    const std::vector<std::string> texts = {
        k_paper,
        "min((x - 1.5)^2 + y^2 - 1, (x + 1.5)^2 + y^2 - 1)",
        "((x - 1)^2 + y^2)*((x + 1)^2 + y^2) - 1.1",
        "min(x^2 + y^2 - 1, (x - 3)^2 + y^2 - 0.25)",
        brute_force::ellipse_expression(2.0, 2.0 / 1000.0, 20.0),
        brute_force::ellipse_expression(2.0, 2.0 / 100.0, 135.0),
        brute_force::superellipse_expression(1.1, 10.0),
        brute_force::superellipse_expression(10.0, 30.0),
        brute_force::polygon_expression(polygons()[2]),
        "max(abs(x), abs(y)) - 1",
    };
    std::mt19937 rng(2026);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int compared = 0, dispersal = 0;
    for (const std::string& text : texts) {
      const auto t = make_expression_target(text);
      CAPTURE(t->description());
      const double size = t->size();
      const Vec2 middle = t->interior_point();
      std::vector<Vec2> centres;
      for (int i = 0; i < 300; i += k_sweep_stride) {
        const double reach = i < 100 ? 2.0 : (i < 200 ? 0.3 : 1e3);
        centres.push_back(middle + reach * size * Vec2(u(rng), u(rng)));
      }
      for (const auto& curve : t->boundary()) {
        const auto& samples = curve->samples();
        for (std::size_t i = 0; i < samples.size(); i += 3 * k_sweep_stride) {
          for (const double offset : {1e-12, 1e-7, 1e-3, 0.1}) centres.push_back(samples[i].point + offset * size * samples[i].normal);
        }
      }
      if (!t->is_convex()) {
        // Centres of the dispersal curve (gamma = 0.5, pursuer far below), nudged off it.
        const Vec2 pursuer = middle - Vec2(0, 4 * size);
        const double g2 = 0.25;
        const DispersalCurve d = dispersal_curve(*t, pursuer, 0.5, middle - Vec2::Constant(4 * size),
                                                 middle + Vec2::Constant(4 * size), 256);
        for (const auto& branch : d.branches) {
          for (std::size_t i = 0; i < branch.size(); i += k_sweep_stride) {
            const Vec2 c = (branch[i] - g2 * pursuer) / (1.0 - g2);
            for (const double nudge : {0.0, 1e-14, 1e-10, 1e-6}) {
              centres.push_back(c + nudge * size * Vec2(u(rng), u(rng)));
              ++dispersal;
            }
          }
        }
      }
      for (const Vec2& c : centres) {
        CAPTURE(c);
        const Projection fast = project_onto_boundary(*t, c);
        const Projection every = project_onto_boundary(*t, c, SeedScan::every_sample);
        CHECK(fast.inside == every.inside);
        CHECK(fast.point == every.point);
        CHECK(fast.distance == every.distance);
        CHECK((fast.point - every.point).norm() <= 1e-12 * size);
        CHECK(nearest_points_of_boundary(*t, c, 1e-6 * size) ==
              nearest_points_of_boundary(*t, c, 1e-6 * size, SeedScan::every_sample));
        ++compared;
      }
      for (int i = 0; i < 360; i += k_sweep_stride) {
        const Vec2 n = brute_force::rotated({1, 0}, i + 0.25);
        const Support fast = support_of_boundary(*t, n);
        const Support every = support_of_boundary(*t, n, SeedScan::every_sample);
        CHECK(fast.point == every.point);
        CHECK(fast.value == every.value);
      }
    }
    CHECK(compared > 3000 / k_sweep_stride);
    CHECK(dispersal > 200 / k_sweep_stride);
  }

  TEST_CASE("make_circle_target / make_ellipse_target: invalid sizes are errors") {
    CHECK_THROWS_AS(make_circle_target({0, 0}, 0.0), Error);
    CHECK_THROWS_AS(make_circle_target({0, 0}, -1.0), Error);
    CHECK_THROWS_AS(make_ellipse_target({0, 0}, {1, 0}, 0), Error);
    CHECK_THROWS_AS(make_ellipse_target({0, std::numeric_limits<double>::infinity()}, {1, 1}, 0), Error);
  }

  TEST_CASE("make_expression_target: safe to build from several threads at once") {
    // GiNaC, used while parsing, is not thread-safe; figure builds make targets in parallel.
    std::vector<std::thread> threads;
    std::vector<double> sizes(4);
    for (int t = 0; t < 4; ++t) {
      threads.emplace_back([&sizes, t] {
        for (int k = 0; k < 5; ++k) sizes[t] = make_expression_target(k_paper)->size();
      });
    }
    for (auto& t : threads) t.join();
    for (const double s : sizes) CHECK(s == sizes.front());
  }

  TEST_CASE("BoundaryCurve: samples are on the boundary with unit outward normals") {
    const auto t = make_expression_target("x^4 + 2*y^2 - 1");
    const auto& c = *t->boundary().front();
    double min_gap = 1e9, max_gap = 0.0;
    const auto samples = c.sample(200);
    for (std::size_t i = 0; i < samples.size(); ++i) {
      CHECK(std::abs(t->h(samples[i].point)) < 1e-14);
      CHECK(samples[i].normal.norm() == doctest::Approx(1.0));
      CHECK(samples[i].normal.dot(samples[i].point - t->interior_point()) > 0.0);
      const double gap = (samples[(i + 1) % samples.size()].point - samples[i].point).norm();
      min_gap = std::min(min_gap, gap);
      max_gap = std::max(max_gap, gap);
    }
    CHECK(max_gap < 1.05 * min_gap);  // nearly equal arc length
  }
}
