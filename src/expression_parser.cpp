#include "expression_parser.hpp"

#include <cctype>
#include <cmath>
#include <string_view>

#include "tptdg/error.hpp"
#include "tptdg/format.hpp"
#include "tptdg/limits.hpp"

namespace tptdg::detail {
namespace {

constexpr const char* k_allowed = "use numbers, x, y, pi, + - * / ^, parentheses and "
                                  "sqrt exp log sin cos tan abs";

// Decimal order of magnitude log10 |q| of a non-zero rational: exact where q fits a double, else
// from the bit lengths of numerator and denominator (within a third), without computing q.
double decimal_magnitude(const GiNaC::numeric& q) {
  const int bits = q.numer().int_length() - q.denom().int_length();
  if (std::abs(bits) < 1000) return std::log10(std::abs(q.to_double()));
  return bits * std::log10(2.0);
}

// Recursive descent over the grammar
//   sum     := product (('+' | '-') product)*
//   product := unary (('*' | '/') unary)*
//   unary   := ('+' | '-') unary | power
//   power   := primary ('^' unary)?          (right-associative; -x^2 is -(x^2))
//   primary := number | name | name '(' sum ')' | '(' sum ')'
class Parser {
 public:
  Parser(const std::string& text, const Coordinates& c) : text_(text), c_(c) {}

  GiNaC::ex parse() {
    skip_space();
    if (pos_ == text_.size()) fail_at(pos_, "the expression is empty");
    GiNaC::ex e = sum();
    if (pos_ != text_.size()) unexpected();
    return e;
  }

 private:
  [[noreturn]] void fail_at(std::size_t pos, const std::string& what, const std::string& fix = k_allowed) const {
    throw Error("target expression " + quote_input(text_) + ": " + what + " at column " + std::to_string(pos + 1) +
                "; " + fix);
  }
  // A constant of about 10^magnitude, as written or computed, must fit a double (checked before
  // GiNaC computes it exactly: 9^9^9 has 369 million digits).
  void check_magnitude(double magnitude, std::size_t at) const {
    const double bound = std::log10(limits::constant_magnitude.value);
    if (std::abs(magnitude) <= bound) return;
    fail_at(at,
            "a constant of about 10^" + format_number(std::round(magnitude), 12) + " is " +
                (magnitude > 0 ? "over" : "under") + " the limit " + std::string(limits::constant_magnitude.name) +
                " = 1e" + (magnitude > 0 ? "+" : "-") + format_number(bound),
            "use constants a double can hold");
  }
  // `e` itself, after checking it is no constant out of range.
  GiNaC::ex checked(GiNaC::ex e, std::size_t at) const {
    if (GiNaC::is_a<GiNaC::numeric>(e) && !e.is_zero()) {
      const auto& q = GiNaC::ex_to<GiNaC::numeric>(e);
      if (q.is_rational()) check_magnitude(decimal_magnitude(q), at);
    }
    return e;
  }
  [[noreturn]] void unexpected() const {
    if (pos_ == text_.size()) fail_at(pos_, "unexpected end of expression");
    fail_at(pos_, std::string("unexpected '") + text_[pos_] + "'");
  }

  void skip_space() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  }
  bool accept(char ch) {
    skip_space();
    if (pos_ < text_.size() && text_[pos_] == ch) {
      ++pos_;
      skip_space();
      return true;
    }
    return false;
  }

  GiNaC::ex sum() {
    GiNaC::ex e = product();
    for (;;) {
      const std::size_t at = pos_;
      if (accept('+')) e = checked(e + product(), at);
      else if (accept('-')) e = checked(e - product(), at);
      else return e;
    }
  }
  GiNaC::ex product() {
    GiNaC::ex e = unary();
    for (;;) {
      skip_space();
      const std::size_t at = pos_;
      if (accept('*')) {
        e = checked(e * unary(), at);
      } else if (pos_ < text_.size() && text_[pos_] == '/') {
        accept('/');
        const GiNaC::ex d = unary();
        if (d.is_zero()) fail_at(at, "division by zero");
        e = checked(e / d, at);
      } else {
        return e;
      }
    }
  }
  // Every level of nesting passes through here, so the depth limit keeps the recursion (here and in
  // GiNaC) off the end of the stack.
  GiNaC::ex unary() {
    if (++depth_ > limits::expression_depth.value) {
      fail_at(pos_, limits::message(limits::expression_depth, depth_, "nesting", ""),
              "split it into fewer parentheses, signs and powers");
    }
    GiNaC::ex e;
    if (accept('-')) e = -unary();
    else if (accept('+')) e = unary();
    else e = power();
    --depth_;
    return e;
  }
  GiNaC::ex power() {
    GiNaC::ex base = primary();
    const std::size_t at = pos_;
    if (!accept('^')) return base;
    const GiNaC::ex exponent = unary();
    if (GiNaC::is_a<GiNaC::numeric>(base) && GiNaC::is_a<GiNaC::numeric>(exponent)) {
      check_power(GiNaC::ex_to<GiNaC::numeric>(base), GiNaC::ex_to<GiNaC::numeric>(exponent), at);
    }
    return checked(GiNaC::pow(base, exponent), at);
  }
  // A constant power, before GiNaC computes it: a pole (0^-1) or a result out of range (10^10^10).
  void check_power(const GiNaC::numeric& base, const GiNaC::numeric& exponent, std::size_t at) const {
    if (!base.is_real() || !exponent.is_real()) return;
    if (base.is_zero()) {
      if (!exponent.is_positive()) fail_at(at, "0 to a power <= 0 cannot be evaluated (a division by zero)");
      return;
    }
    if (GiNaC::abs(base).is_equal(1)) return;
    check_magnitude(exponent.to_double() * decimal_magnitude(GiNaC::abs(base)), at);
  }
  GiNaC::ex primary() {
    skip_space();
    if (pos_ == text_.size()) unexpected();
    const char ch = text_[pos_];
    if (ch == '(') {
      accept('(');
      GiNaC::ex e = sum();
      if (!accept(')')) expect_close();
      return e;
    }
    if (std::isdigit(static_cast<unsigned char>(ch)) || ch == '.') return number();
    if (std::isalpha(static_cast<unsigned char>(ch)) || ch == '_') return name();
    unexpected();
  }
  [[noreturn]] void expect_close() const {
    if (pos_ == text_.size()) fail_at(pos_, "missing ')'");
    fail_at(pos_, std::string("expected ')' but found '") + text_[pos_] + "'");
  }

  // Exact rational value of a decimal literal such as 12.5e-3.
  GiNaC::ex number() {
    const std::size_t start = pos_;
    GiNaC::numeric mantissa = 0;
    int scale = 0;
    bool digits = false;
    while (pos_ < text_.size() && std::isdigit(static_cast<unsigned char>(text_[pos_]))) {
      mantissa = mantissa * 10 + (text_[pos_++] - '0');
      digits = true;
    }
    if (pos_ < text_.size() && text_[pos_] == '.') {
      ++pos_;
      while (pos_ < text_.size() && std::isdigit(static_cast<unsigned char>(text_[pos_]))) {
        mantissa = mantissa * 10 + (text_[pos_++] - '0');
        --scale;
        digits = true;
      }
    }
    if (!digits) fail_at(start, "malformed number");
    if (pos_ < text_.size() && (text_[pos_] == 'e' || text_[pos_] == 'E')) {
      std::size_t p = pos_ + 1;
      int sign = 1;
      if (p < text_.size() && (text_[p] == '+' || text_[p] == '-')) sign = text_[p++] == '-' ? -1 : 1;
      if (p == text_.size() || !std::isdigit(static_cast<unsigned char>(text_[p]))) {
        fail_at(pos_, "malformed exponent in number");
      }
      int exponent = 0;
      while (p < text_.size() && std::isdigit(static_cast<unsigned char>(text_[p]))) {
        const int digit = text_[p++] - '0';
        if (exponent < 100000) exponent = exponent * 10 + digit;  // more is far out of range anyway
      }
      scale += sign * exponent;
      pos_ = p;
    }
    skip_space();
    if (mantissa.is_zero()) return mantissa;
    check_magnitude(decimal_magnitude(mantissa) + scale, start);
    return mantissa * GiNaC::pow(GiNaC::numeric(10), scale);
  }

  GiNaC::ex name() {
    const std::size_t start = pos_;
    while (pos_ < text_.size() &&
           (std::isalnum(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '_')) {
      ++pos_;
    }
    const std::string id = text_.substr(start, pos_ - start);
    skip_space();
    if (pos_ < text_.size() && text_[pos_] == '(') {
      accept('(');
      const GiNaC::ex arg = sum();
      if (pos_ < text_.size() && text_[pos_] == ',') {
        fail_at(pos_, "function " + quote_input(id) + " takes one argument");
      }
      if (!accept(')')) expect_close();
      if (id == "sqrt") return GiNaC::sqrt(arg);
      if (id == "exp") return GiNaC::exp(arg);
      if (id == "log") {
        if (arg.is_zero()) fail_at(start, "log(0) cannot be evaluated (a logarithm of zero)");
        return GiNaC::log(arg);
      }
      if (id == "sin") return GiNaC::sin(arg);
      if (id == "cos") return GiNaC::cos(arg);
      if (id == "tan") {
        const GiNaC::ex half_turns = arg / GiNaC::Pi - GiNaC::numeric(1, 2);
        if (GiNaC::is_a<GiNaC::numeric>(half_turns) && GiNaC::ex_to<GiNaC::numeric>(half_turns).is_integer()) {
          fail_at(start, "tan cannot be evaluated at odd multiples of pi/2");
        }
        return GiNaC::tan(arg);
      }
      if (id == "abs") return GiNaC::abs(arg);
      fail_at(start, "unknown function " + quote_input(id));
    }
    if (id == "x") return c_.x;
    if (id == "y") return c_.y;
    if (id == "pi") return GiNaC::Pi;
    fail_at(start, "unknown symbol " + quote_input(id));
  }

  const std::string& text_;
  const Coordinates& c_;
  std::size_t pos_ = 0;
  int depth_ = 0;
};

}  // namespace

GiNaC::ex parse_expression(const std::string& text, const Coordinates& coordinates) {
  limits::check(limits::expression_length, static_cast<double>(text.size()), "target expression " + quote_input(text),
                "write a shorter one");
  try {
    return Parser(text, coordinates).parse();
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {  // GiNaC refuses poles such as log(0) or 0^(-1)
    throw Error("target expression " + quote_input(text) + " cannot be evaluated (" + e.what() +
                "); check for a division by zero or a logarithm of zero");
  }
}

}  // namespace tptdg::detail
