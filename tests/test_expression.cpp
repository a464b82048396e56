#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "tptdg/error.hpp"
#include "tptdg/expression.hpp"

using tptdg::Expression;
using tptdg::Vec2;

TEST_SUITE("expression") {
  TEST_CASE("parse: evaluates the paper's quartic and its exact derivatives") {
    const Expression e = Expression::parse("x^4 + x^2*y^2 - 2*x*y^2 - 2*y^3 + y^4");
    const Vec2 z(1.3, -0.7);
    const double x = z.x(), y = z.y();
    CHECK(e.value(z) == doctest::Approx(x * x * x * x + x * x * y * y - 2 * x * y * y - 2 * y * y * y + y * y * y * y).epsilon(1e-15));
    const auto j = e.jet(z);
    CHECK(j.gradient.x() == doctest::Approx(4 * x * x * x + 2 * x * y * y - 2 * y * y).epsilon(1e-15));
    CHECK(j.gradient.y() == doctest::Approx(2 * x * x * y - 4 * x * y - 6 * y * y + 4 * y * y * y).epsilon(1e-15));
    CHECK(j.hessian(0, 0) == doctest::Approx(12 * x * x + 2 * y * y).epsilon(1e-15));
    CHECK(j.hessian(0, 1) == doctest::Approx(4 * x * y - 4 * y).epsilon(1e-15));
    CHECK(j.hessian(1, 0) == j.hessian(0, 1));
    CHECK(j.hessian(1, 1) == doctest::Approx(2 * x * x - 4 * x - 12 * y + 12 * y * y).epsilon(1e-15));
  }

  TEST_CASE("parse: every supported function matches central differences") {
    const char* texts[] = {"sqrt(x^2 + 2*y^2 + 1) - exp(x/3) + log(2 + y^2)",
                           "sin(x)*cos(y) + tan(x/4) + abs(x - 3) + pi*y^3",
                           "(x - 1)^2 / (1 + y^2) + x^-2 + 2^x + x^(3/2)",
                           // At (0.8, 0.4) no two arguments of a min or max are equal (no kink).
                           "max(x^2, y, x*y - 1) + min(x, y^2) + max(x*y) + atan2(y - 2, x) + hypot(x, y + 1)",
                           "atan2(y, 2) + atan2(x, -3) - atan2(-1, x - 2)*hypot(2, x*y)"};
    for (const char* text : texts) {
      CAPTURE(text);
      const Expression e = Expression::parse(text);
      const Vec2 z(0.8, 0.4);
      const double h = 1e-5;
      const auto j = e.jet(z);
      // The value-and-gradient evaluation is the same arithmetic, to the bit.
      const auto first = e.first_order_jet(z);
      CHECK(first.value == j.value);
      CHECK(first.gradient == j.gradient);
      for (int k = 0; k < 2; ++k) {
        const Vec2 d = k == 0 ? Vec2(h, 0) : Vec2(0, h);
        const double fd = (e.value(z + d) - e.value(z - d)) / (2 * h);
        CHECK(j.gradient[k] == doctest::Approx(fd).epsilon(1e-8));
        const auto jp = e.jet(z + d), jm = e.jet(z - d);
        for (int m = 0; m < 2; ++m) {
          CHECK(j.hessian(m, k) == doctest::Approx((jp.gradient[m] - jm.gradient[m]) / (2 * h)).epsilon(1e-7));
        }
      }
    }
  }

  TEST_CASE("parse: the value, first-order and jet tapes agree to the bit wherever they are evaluated") {
    // The three tapes hold different instructions, so each is scheduled in runs of its own; every
    // instruction keeps its operands and rounding, so h and grad h come out the same from all.
    const char* texts[] = {"x^4 + x^2*y^2 - 2*x*y^2 - 2*y^3 + y^4",
                           "sqrt(x^2 + 2*y^2 + 1) - exp(x/3) + log(2 + y^2) + sin(x)*cos(y)",
                           "max(x^2, y, x*y - 1) + min(x, y^2) + atan2(y - 2, x) + hypot(x, y + 1)",
                           "(x - 1)^2 / (1 + y^2) + x^-2 + 2^x + abs(x - y)^1.5"};
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(0.1, 2.0);
    for (const char* text : texts) {
      CAPTURE(text);
      const Expression e = Expression::parse(text);
      for (int i = 0; i < 500; ++i) {
        const Vec2 z(u(rng), u(rng) - 1.0);
        const auto j = e.jet(z);
        const auto first = e.first_order_jet(z);
        CHECK(e.value(z) == j.value);
        CHECK(first.value == j.value);
        CHECK(first.gradient == j.gradient);
      }
    }
  }

  TEST_CASE("parse: min and max of any number of arguments match std::min and std::max") {
    // Seven and five linear functions, and their mixtures, at random points (kinks included:
    // the value is exact there too).
    const Expression big_max = Expression::parse("max(x, -x, y, -y, x + y - 1, 2*x - y, 0.5 - x*y)");
    const Expression big_min = Expression::parse("min(x^2 + y, x, 3 - y, -x - y, 1.5)");
    const Expression nested = Expression::parse("max(min(x, y), min(-x, 2*y), 0.25)");
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-3.0, 3.0);
    for (int i = 0; i < 500; ++i) {
      const Vec2 z(u(rng), u(rng));
      const double x = z.x(), y = z.y();
      CAPTURE(z);
      const double want_max = std::max({x, -x, y, -y, x + y - 1, 2 * x - y, 0.5 - x * y});
      const double want_min = std::min({x * x + y, x, 3 - y, -x - y, 1.5});
      const double want_nested = std::max({std::min(x, y), std::min(-x, 2 * y), 0.25});
      CHECK(big_max.value(z) == doctest::Approx(want_max).epsilon(1e-13));
      CHECK(big_min.value(z) == doctest::Approx(want_min).epsilon(1e-13));
      CHECK(nested.value(z) == doctest::Approx(want_nested).epsilon(1e-13));
      // Away from a tie the gradient is that of the active argument.
      const double second_max = [&] {
        std::vector<double> v{x, -x, y, -y, x + y - 1, 2 * x - y, 0.5 - x * y};
        std::sort(v.begin(), v.end());
        return v[v.size() - 2];
      }();
      if (want_max - second_max > 1e-3) {
        const auto j = big_max.jet(z);
        const double h = 1e-6;
        CHECK(j.gradient.x() == doctest::Approx((big_max.value({x + h, y}) - big_max.value({x - h, y})) / (2 * h)).epsilon(1e-7));
        CHECK(j.gradient.y() == doctest::Approx((big_max.value({x, y + h}) - big_max.value({x, y - h})) / (2 * h)).epsilon(1e-7));
      }
    }
    CHECK(Expression::parse("max(x)").value({2, 1}) == 2.0);
    CHECK(Expression::parse("min(3, 1, 2)").value({0, 0}) == 1.0);
  }

  TEST_CASE("parse: atan2 and hypot match the standard library in every quadrant") {
    const Expression a = Expression::parse("atan2(y, x)");
    const Expression shifted = Expression::parse("atan2(y, 2) + atan2(y, -2) + atan2(3, x)");
    const Expression h = Expression::parse("hypot(x, y - 1)");
    for (const double x : {-2.5, -0.3, 0.4, 1.7}) {
      for (const double y : {-1.9, -0.2, 0.6, 2.2}) {
        const Vec2 z(x, y);
        CAPTURE(z);
        CHECK(a.value(z) == doctest::Approx(std::atan2(y, x)).epsilon(1e-15));
        CHECK(shifted.value(z) == doctest::Approx(std::atan2(y, 2) + std::atan2(y, -2) + std::atan2(3, x)).epsilon(1e-14));
        CHECK(h.value(z) == doctest::Approx(std::hypot(x, y - 1)).epsilon(1e-15));
        // d atan2 = (x dy - y dx) / (x^2 + y^2), exactly; d hypot = (x, y - 1) / hypot.
        const auto ja = a.jet(z);
        CHECK(ja.gradient.x() == doctest::Approx(-y / (x * x + y * y)).epsilon(1e-14));
        CHECK(ja.gradient.y() == doctest::Approx(x / (x * x + y * y)).epsilon(1e-14));
        const auto jh = h.jet(z);
        CHECK(jh.gradient.x() == doctest::Approx(x / std::hypot(x, y - 1)).epsilon(1e-14));
        CHECK(jh.gradient.y() == doctest::Approx((y - 1) / std::hypot(x, y - 1)).epsilon(1e-14));
      }
    }
  }

  TEST_CASE("parse: precedence, unary minus and right-associative powers") {
    const Vec2 z(2.0, 3.0);
    CHECK(Expression::parse("-x^2").value(z) == doctest::Approx(-4.0));
    CHECK(Expression::parse("2^3^2").value(z) == doctest::Approx(512.0));
    CHECK(Expression::parse("x - y - 1").value(z) == doctest::Approx(-2.0));
    CHECK(Expression::parse("x / y / 2").value(z) == doctest::Approx(1.0 / 3.0));
    CHECK(Expression::parse("1.5e1 + .5").value(z) == doctest::Approx(15.5));
    CHECK(Expression::parse("  x*(y + 1)  ").value(z) == doctest::Approx(8.0));
  }

  TEST_CASE("parse: bad text names the problem and the column") {
    struct Case {
      const char* text;
      const char* message;
    };
    const Case cases[] = {
        {"x^2 +* y", "unexpected '*' at column 6"},
        {"w + x", "unknown symbol 'w' at column 1"},
        {"z + x", "uses z: it is a 3-D target h(x, y, z)"},
        {"asin(x)", "unknown function 'asin' at column 1"},
        {"sin(x, y)", "takes one argument"},
        {"(x + 1", "missing ')'"},
        {"x +", "unexpected end of expression"},
        {"", "the expression is empty"},
        {"x $ y", "unexpected '$'"},
        {"1e", "malformed exponent"},
        {"x/0", "division by zero"},
        {"log(0)", "cannot be evaluated"},
        {"min()", "min() needs at least one argument at column 1"},
        {"x + max( )", "max() needs at least one argument at column 5"},
        {"atan2(x)", "function 'atan2' takes two arguments"},
        {"hypot(x, y, 1)", "function 'hypot' takes two arguments"},
        {"atan2(0, 0)", "atan2(0, 0) is undefined"},
        {"abs()", "function 'abs' takes one argument"},
        {"max(x, )", "unexpected ')'"},
        {"x**2 + y**2 - 1", "'**' is not an operator at column 2; use ^ for powers"},
    };
    for (const auto& c : cases) {
      CAPTURE(c.text);
      try {
        (void)Expression::parse(c.text);
        FAIL("no error");
      } catch (const tptdg::Error& e) {
        const std::string what = e.what();
        CHECK(what.find(c.message) != std::string::npos);
        CHECK(what.find('\n') == std::string::npos);
      }
    }
  }

  TEST_CASE("parse: a derivative GiNaC refuses is a tptdg::Error naming the text (found by fuzzing)") {
    // 0^-x^2: its derivative divides by zero inside GiNaC, which threw its own exception.
    try {
      (void)tptdg::Expression::parse("0^-x^2 - y^2");
      FAIL("no error");
    } catch (const tptdg::Error& e) {
      CHECK(std::string(e.what()).find("'0^-x^2 - y^2'") != std::string::npos);
    }
  }

  TEST_CASE("parse: a variable to a huge constant power is refused at once (found by fuzzing)") {
    // (y + 0.5)^2^64 kept GiNaC's exact arithmetic busy for ever; an exponent up to 10^4 is fine.
    CHECK_THROWS_WITH_AS((void)tptdg::Expression::parse("(y + 0.5)^2.^064/3 - 1"),
                         doctest::Contains("the exponent 1.84467e+19 is too large at column 10"), tptdg::Error);
    CHECK_THROWS_WITH_AS((void)tptdg::Expression::parse("x^-20000 + y^2 - 1"), doctest::Contains("too large"),
                         tptdg::Error);
    // A complex constant to a huge power (sqrt of a negative number): the same bound.
    CHECK_THROWS_WITH_AS((void)tptdg::Expression::parse("sqrt(-2^44)^32^3^2 + x^2 + y^2 - 1"),
                         doctest::Contains("too large"), tptdg::Error);
    const auto e = tptdg::Expression::parse("x^10000 + y^2 - 1");
    CHECK(e.value({0.5, 0.5}) == doctest::Approx(-0.75));
  }
  TEST_CASE("parse: a constant power too long to compute exactly is taken in floating point (found by fuzzing)") {
    // 0.999999999999999999^7939990000 stays near 1 but has 10^11 exact digits: 2 GB in GiNaC.
    const auto e = tptdg::Expression::parse("x^2 + y^2 - .999999999999999999^7939990000.5");
    CHECK(e.value({0, 0}) == doctest::Approx(-std::exp(7939990000.5 * std::log1p(-1e-18))).epsilon(1e-15));
    // Twice over, in a constant with a root and in a coefficient of a variable: each power is
    // bounded, not just a number's.
    const auto twice = tptdg::Expression::parse("x^2 + y^2 - (.99999999999999999999^9999)^9999");
    CHECK(twice.value({0, 0}) == doctest::Approx(-std::exp(9999.0 * 9999.0 * std::log1p(-1e-20))).epsilon(1e-15));
    const auto root = tptdg::Expression::parse("x^2 + y^2 - (sqrt(2)*.99999999999999999999^9999)^100/2^50");
    CHECK(root.value({0, 0}) == doctest::Approx(-std::exp(999900.0 * std::log1p(-1e-20))).epsilon(1e-15));
    // c = 0.99999999999999999999^200 is exact (13,400 bits); unguarded, (c*x)^9999 raised it to
    // 1.3e8 bits and its power again to 1.3e12.
    const auto coefficient = tptdg::Expression::parse("((.99999999999999999999^200*x)^9999*y)^9999 + x^2 + y^2 - 1");
    CHECK(coefficient.value({1, 0.5}) == 0.25);
    CHECK(coefficient.value({1, 1}) == doctest::Approx(1 + std::exp(200.0 * 9999 * 9999 * std::log1p(-1e-20))).epsilon(1e-15));
    // A base near 1 to a power far out of range: refused from |q| - 1, not rounded to 1 first.
    CHECK_THROWS_WITH_AS((void)tptdg::Expression::parse("x^2 + y^2 - .999999999999999999^7939990000.99999e99"),
                         doctest::Contains("a constant of about 10^-3"), tptdg::Error);
    CHECK_THROWS_WITH_AS((void)tptdg::Expression::parse("x^2 + y^2 - 1.000000000000000001^1e300"),
                         doctest::Contains("over the limit constant_magnitude"), tptdg::Error);
    CHECK(tptdg::Expression::parse("x^2 + y^2 - (-1)^(10^300)").value({0, 0}) == -1.0);
    // Short exact powers stay exact rationals: 3^600/3^599 is 3, not a rounded quotient.
    CHECK(tptdg::Expression::parse("x^2 + y^2 - 3^600/3^599").value({0, 0}) == -3.0);
  }
  TEST_CASE("parse: h(x, y, z) in space, its exact gradient and Hessian match central differences") {
    const char* text = "x^4 + 2*y^2*z - sin(x*z) + hypot(y, z + 2) + max(x, z^2)";
    CHECK(tptdg::expression_dimension(text) == 3);
    CHECK(tptdg::expression_dimension("x^2 + y^2 - 1") == 2);
    CHECK(tptdg::expression_dimension("z2 + x_z + 1e5 - y") == 2);  // names, not letters
    CHECK(tptdg::expression_dimension("0*z + x") == 3);
    const auto e = tptdg::ExpressionOf<3>::parse(text);
    const tptdg::Vec3 z(0.7, -0.4, 0.3);
    const auto j = e.jet(z);
    const auto first = e.first_order_jet(z);
    CHECK(first.value == j.value);
    CHECK(first.gradient == j.gradient);
    CHECK(j.value == doctest::Approx(std::pow(0.7, 4) + 2 * 0.16 * 0.3 - std::sin(0.21) + std::hypot(-0.4, 2.3) + 0.7).epsilon(1e-15));
    const double h = 1e-5;
    for (int k = 0; k < 3; ++k) {
      tptdg::Vec3 d = tptdg::Vec3::Zero();
      d[k] = h;
      CHECK(j.gradient[k] == doctest::Approx((e.value(z + d) - e.value(z - d)) / (2 * h)).epsilon(1e-8));
      const auto jp = e.jet(z + d), jm = e.jet(z - d);
      for (int m = 0; m < 3; ++m) {
        CHECK(j.hessian(m, k) == doctest::Approx((jp.gradient[m] - jm.gradient[m]) / (2 * h)).epsilon(1e-7));
      }
    }
    CHECK(j.hessian == j.hessian.transpose());
  }
}
