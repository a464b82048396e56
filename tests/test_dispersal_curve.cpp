#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "tptdg/dispersal_curve.hpp"
#include "tptdg/error.hpp"
#include "tptdg/game.hpp"

using namespace tptdg;

namespace {

// The points of the curve whose centre C has nearest points at least `separation` apart: a branch
// can run into a focal point of the boundary, where its two nearest points merge into one (there
// neither the curve's precision nor the game's test for two distinct points holds). At least
// half the points must be of that kind, so the checks on them cannot pass vacuously.
std::vector<Vec2> separated_points(const Target& t, const DispersalCurve& d, const Vec2& pursuer, double gamma,
                                   double separation) {
  std::vector<Vec2> out;
  std::size_t all = 0;
  for (const auto& branch : d.branches) {
    for (const Vec2& e : branch) {
      ++all;
      const Vec2 c = (e - gamma * gamma * pursuer) / (1.0 - gamma * gamma);
      const std::vector<Vec2> nearest = t.nearest_points(c, 1e-6 * t.size());
      double widest = 0.0;
      for (const Vec2& a : nearest) {
        for (const Vec2& b : nearest) widest = std::max(widest, (a - b).norm());
      }
      if (widest >= separation) out.push_back(e);
    }
  }
  CHECK(2 * out.size() >= all);
  return out;
}

// Every point of the curve lies in the box, and every separated one is a dispersal state by the
// game's own test; returns the separated points.
std::vector<Vec2> check_dispersal_states(const Target& t, const DispersalCurve& d, const Vec2& pursuer, double gamma,
                                         const Vec2& lo, const Vec2& hi) {
  for (const auto& branch : d.branches) {
    CHECK(branch.size() >= 2);
    for (const Vec2& e : branch) {
      CHECK((e.array() >= lo.array() - 1e-9).all());
      CHECK((e.array() <= hi.array() + 1e-9).all());
    }
  }
  const std::vector<Vec2> separated = separated_points(t, d, pursuer, gamma, 0.01 * t.size());
  for (std::size_t i = 0; i < separated.size(); i += 5) {
    CAPTURE(separated[i]);
    CHECK(solve_game(t, {pursuer, separated[i]}, {1.0, gamma}).dispersal.size() >= 2);
  }
  return separated;
}

}  // namespace

TEST_SUITE("dispersal_curve") {
  TEST_CASE("dispersal_curve: two discs and a dumbbell have it on their axis of symmetry") {
    const double gamma = 0.5;
    const Vec2 pursuer(0, -3), lo(-4, -4), hi(4, 6);
    for (const char* h : {"min((x - 1.5)^2 + y^2 - 1, (x + 1.5)^2 + y^2 - 1)", "((x - 1)^2 + y^2)*((x + 1)^2 + y^2) - 1.1"}) {
      CAPTURE(h);
      const auto t = make_expression_target(h);
      const DispersalCurve d = dispersal_curve(*t, pursuer, gamma, lo, hi, 800);
      REQUIRE(!d.branches.empty());
      double y_min = 1e300, y_max = -1e300;
      for (const Vec2& e : check_dispersal_states(*t, d, pursuer, gamma, lo, hi)) CHECK(std::abs(e.x()) < 1e-9);
      for (const auto& branch : d.branches) {
        for (const Vec2& e : branch) {
          y_min = std::min(y_min, e.y());
          y_max = std::max(y_max, e.y());
        }
      }
      // The axis from the box's bottom edge to its top edge, but for the dumbbell's waist and
      // the centres just beyond it, whose nearest point is the waist's alone (to the focal point
      // of the boundary there). Near the edges the rays meet the axis at a grazing angle, so the
      // samples reach them only to within a few tenths (the dumbbell's upper edge: 4.7 of 6).
      CHECK(y_min < lo.y() + 0.3);
      CHECK(y_max > hi.y() - 1.5);
    }
  }

  TEST_CASE("dispersal_curve: the paper's target has one from its reflex corner, and a convex target none") {
    const auto t = make_expression_target("x^4 + x^2*y^2 - 2*x*y^2 - 2*y^3 + y^4");
    const Vec2 pursuer(1, -0.5), lo(-3, -3), hi(3, 3);
    const DispersalCurve d = dispersal_curve(*t, pursuer, 0.5, lo, hi, 800);
    REQUIRE(!d.branches.empty());
    CHECK(check_dispersal_states(*t, d, pursuer, 0.5, lo, hi).size() > 50);
    // Its centres start at the corner at (0, 0), where both parts meet: the nearest evader
    // position is that of C = (0, 0).
    const Vec2 corner_state = 0.25 * pursuer;
    double nearest = 1e300;
    for (const auto& branch : d.branches) {
      for (const Vec2& e : branch) nearest = std::min(nearest, (e - corner_state).norm());
    }
    CHECK(nearest < 0.02);

    CHECK(dispersal_curve(*make_circle_target({0, 0}, 1), pursuer, 0.5, lo, hi, 800).branches.empty());
  }

  TEST_CASE("dispersal_curve: bad arguments are errors") {
    const auto t = make_circle_target({0, 0}, 1);
    CHECK_THROWS_WITH_AS(dispersal_curve(*t, {3, 0}, 1.0, {-1, -1}, {1, 1}, 100), doctest::Contains("0 < gamma < 1"), Error);
    CHECK_THROWS_WITH_AS(dispersal_curve(*t, {3, 0}, 0.5, {1, -1}, {1, 1}, 100), doctest::Contains("box is empty"), Error);
    CHECK_THROWS_WITH_AS(dispersal_curve(*t, {3, 0}, 0.5, {-1, -1}, {1, 1}, 8), doctest::Contains("at least 16"), Error);
  }
}
