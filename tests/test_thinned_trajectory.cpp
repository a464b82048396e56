#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "tptdg/error.hpp"
#include "tptdg/thinned_trajectory.hpp"

using namespace tptdg;

namespace {

// The positions at time t by linear interpolation between the samples around it.
GameState interpolate(const std::vector<TrajectorySample>& rows, double t) {
  const auto b = std::lower_bound(rows.begin(), rows.end(), t, [](const TrajectorySample& s, double v) { return s.t < v; });
  if (b == rows.begin()) return b->state;
  const auto a = b - 1;
  const double f = (t - a->t) / (b->t - a->t);
  return {a->state.pursuer + f * (b->state.pursuer - a->state.pursuer),
          a->state.evader + f * (b->state.evader - a->state.evader)};
}

double max_coordinate_error(const GameState& a, const GameState& b) {
  return std::max((a.pursuer - b.pursuer).cwiseAbs().maxCoeff(), (a.evader - b.evader).cwiseAbs().maxCoeff());
}

// A pursuer circling the origin and an evader on a widening spiral, sampled every dt.
std::vector<TrajectorySample> curved(double dt, int steps) {
  std::vector<TrajectorySample> rows;
  for (int k = 0; k <= steps; ++k) {
    const double t = k * dt;
    const double r = 2 + 0.1 * t, a = 0.5 * t;
    rows.push_back({t, {{std::cos(t), std::sin(t)}, {r * std::cos(a), r * std::sin(a)}}, 0.1 * t});
  }
  return rows;
}

std::vector<TrajectorySample> thinned(const std::vector<TrajectorySample>& rows, double tolerance) {
  ThinnedTrajectory thin(tolerance);
  for (const auto& r : rows) thin.add(r);
  return thin.take();
}

}  // namespace

TEST_SUITE("thinned_trajectory") {
  TEST_CASE("ThinnedTrajectory: every dropped sample is within the tolerance of the interpolated kept ones") {
    const auto rows = curved(1e-3, 20000);
    for (const double tolerance : {1e-2, 1e-3, 1e-4}) {
      const auto kept = thinned(rows, tolerance);
      CAPTURE(tolerance);
      CHECK(kept.front().t == rows.front().t);
      CHECK(kept.back().t == rows.back().t);
      CHECK(max_coordinate_error(kept.back().state, rows.back().state) == 0.0);
      double worst = 0.0;
      for (const auto& r : rows) worst = std::max(worst, max_coordinate_error(interpolate(kept, r.t), r.state));
      CHECK(worst <= tolerance * (1 + 1e-9));
      // The bound is used, not just kept: the error reaches a good part of it, with few samples.
      CHECK(worst >= 0.25 * tolerance);
      CHECK(kept.size() < rows.size() / 4);
      // Kept samples are original samples, in order, with their barrier values.
      for (const auto& k : kept) {
        const auto index = static_cast<std::size_t>(std::lround(k.t / 1e-3));
        CHECK(k.barrier == rows[index].barrier);
      }
    }
  }

  TEST_CASE("ThinnedTrajectory: straight motion at constant speed keeps its two ends") {
    std::vector<TrajectorySample> rows;
    for (int k = 0; k <= 1000; ++k) rows.push_back({k * 0.5, {{k * 1.0, 0.0}, {3.0, -0.25 * k}}, 0.0});
    CHECK(thinned(rows, 1e-9).size() == 2);
    // A turn in the middle keeps its corner too.
    rows.push_back({1000 * 0.5 + 0.5, {{1000.0, 1.0}, {3.0, -250.25}}, 0.0});
    const auto kept = thinned(rows, 1e-9);
    REQUIRE(kept.size() == 3);
    CHECK(kept[1].t == 500.0);
  }

  TEST_CASE("ThinnedTrajectory: a repeated time (an event at a step's start) keeps the later sample") {
    // The event sample repeats the last step's time and positions, with its own barrier value.
    const std::vector<TrajectorySample> rows = {
        {0.0, {{0, 0}, {1, 0}}, 1.0}, {0.1, {{0.1, 0}, {1, 0}}, 1.0}, {0.2, {{0.2, 0}, {1, 0}}, 1.0},
        {0.2, {{0.2, 0}, {1, 0}}, 0.5}};
    const auto kept = thinned(rows, 1e-3);
    REQUIRE(kept.size() == 2);
    CHECK(kept[1].t == 0.2);
    CHECK(kept[1].barrier == 0.5);
    // An event at t = 0 repeats the first sample: both stay.
    CHECK(thinned({rows[0], {0.0, rows[0].state, 0.5}}, 1e-3).size() == 2);
  }

  TEST_CASE("ThinnedTrajectory: a tolerance that is not a positive length is an error") {
    for (const double bad : {0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
      CHECK_THROWS_WITH_AS(ThinnedTrajectory{bad}, doctest::Contains("positive length"), Error);
    }
    ThinnedTrajectory reused(1e-3);
    reused.add({0.0, {{0, 0}, {1, 1}}, 0.0});
    CHECK(reused.take().size() == 1);
    CHECK(reused.take().empty());
  }
}
