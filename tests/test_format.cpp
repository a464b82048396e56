#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>

#include "test_support.hpp"
#include "tptdg/format.hpp"

using namespace tptdg;

TEST_SUITE("format") {
  TEST_CASE("format_shortest: the shortest text that reads back exactly") {
    CHECK(format_shortest(3.204) == "3.204");
    CHECK(format_shortest(0.1 + 0.2) == "0.30000000000000004");
    CHECK(format_shortest(0.7) == "0.7");
    CHECK(format_shortest(-0.5) == "-0.5");
    CHECK(format_shortest(100.0) == "100");
    CHECK(format_shortest(1e-7) == "1e-07");
    CHECK(format_shortest(-0.0) == "0");
    CHECK(format_shortest(std::numeric_limits<double>::denorm_min()) == "5e-324");
    CHECK(format_shortest(std::numeric_limits<double>::infinity()) == "inf");
    // Random doubles over many magnitudes: each reads back exactly, with no more digits than
    // the fewest that printf needs to round-trip it.
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
    std::uniform_int_distribution<int> exponent(-30, 30);
    for (int i = 0; i < 20000; ++i) {
      const double v = std::ldexp(mantissa(rng), exponent(rng));
      const std::string text = format_shortest(v);
      CAPTURE(text);
      REQUIRE(std::strtod(text.c_str(), nullptr) == v);
      REQUIRE(significant_digits(text) <= fewest_round_trip_digits(v));
    }
  }

  TEST_CASE("format_shortest_point: both coordinates exact") {
    CHECK(format_shortest_point({3.204, -0.1}) == "(3.204, -0.1)");
    CHECK(format_shortest_point({1.0 / 3.0, 0.0}) == "(0.3333333333333333, 0)");
  }
}
