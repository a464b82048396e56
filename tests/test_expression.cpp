#include <doctest/doctest.h>

#include <cmath>
#include <string>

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
                           "(x - 1)^2 / (1 + y^2) + x^-2 + 2^x + x^(3/2)"};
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
        {"z + x", "unknown symbol 'z' at column 1"},
        {"asin(x)", "unknown function 'asin' at column 1"},
        {"sin(x, y)", "takes one argument"},
        {"(x + 1", "missing ')'"},
        {"x +", "unexpected end of expression"},
        {"", "the expression is empty"},
        {"x $ y", "unexpected '$'"},
        {"1e", "malformed exponent"},
        {"x/0", "division by zero"},
        {"log(0)", "cannot be evaluated"},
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
}
