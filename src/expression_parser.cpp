#include "expression_parser.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string_view>
#include <vector>

#include "tptdg/error.hpp"
#include "tptdg/format.hpp"
#include "tptdg/limits.hpp"

namespace tptdg::detail {
namespace {

// max(a, b) as a GiNaC function whose partial derivatives are unit steps: d max(a, b) =
// step(a - b) da + step(b - a) db, step(0) = 1/2, and step' = 0 (the jump at a = b is a corner of
// the boundary, found where grad h jumps, as for abs). Written as (a + b + |a - b|) / 2 instead,
// every level of nesting would repeat both arguments' derivatives: 2^depth copies, and GiNaC
// took 90 s for eight levels around a 6000-character expression.
DECLARE_FUNCTION_1P(unit_step)
DECLARE_FUNCTION_2P(maximum)

GiNaC::ex unit_step_eval(const GiNaC::ex& u) {
  if (GiNaC::is_a<GiNaC::numeric>(u) && GiNaC::ex_to<GiNaC::numeric>(u).is_real()) {
    const GiNaC::numeric& q = GiNaC::ex_to<GiNaC::numeric>(u);
    return q.is_positive() ? GiNaC::numeric(1) : q.is_zero() ? GiNaC::numeric(1, 2) : GiNaC::numeric(0);
  }
  return unit_step(u).hold();
}
GiNaC::ex unit_step_deriv(const GiNaC::ex&, unsigned) { return 0; }
GiNaC::ex unit_step_conjugate(const GiNaC::ex& u) { return unit_step(u.conjugate()); }
GiNaC::ex unit_step_real_part(const GiNaC::ex& u) { return unit_step(u.real_part()); }
GiNaC::ex unit_step_imag_part(const GiNaC::ex&) { return 0; }

GiNaC::ex maximum_eval(const GiNaC::ex& a, const GiNaC::ex& b) {
  if (a.is_equal(b)) return a;
  const GiNaC::ex d = a - b;
  if (GiNaC::is_a<GiNaC::numeric>(d) && GiNaC::ex_to<GiNaC::numeric>(d).is_real()) {
    return GiNaC::ex_to<GiNaC::numeric>(d).is_negative() ? b : a;
  }
  return maximum(a, b).hold();
}
GiNaC::ex maximum_deriv(const GiNaC::ex& a, const GiNaC::ex& b, unsigned parameter) {
  return parameter == 0 ? unit_step(a - b) : unit_step(b - a);
}
GiNaC::ex maximum_conjugate(const GiNaC::ex& a, const GiNaC::ex& b) { return maximum(a.conjugate(), b.conjugate()); }
GiNaC::ex maximum_real_part(const GiNaC::ex& a, const GiNaC::ex& b) { return maximum(a.real_part(), b.real_part()); }
GiNaC::ex maximum_imag_part(const GiNaC::ex&, const GiNaC::ex&) { return 0; }

REGISTER_FUNCTION(unit_step, eval_func(unit_step_eval).derivative_func(unit_step_deriv)
                                 .conjugate_func(unit_step_conjugate).real_part_func(unit_step_real_part)
                                 .imag_part_func(unit_step_imag_part))
REGISTER_FUNCTION(maximum, eval_func(maximum_eval).derivative_func(maximum_deriv)
                               .conjugate_func(maximum_conjugate).real_part_func(maximum_real_part)
                               .imag_part_func(maximum_imag_part))

const std::string k_allowed = std::string("use numbers, x, y, z (3-D), pi, + - * / ^, parentheses and ") + k_function_names;

// Decimal order of magnitude log10 |q| of a non-zero real: for a rational exact where q fits a
// double (near 1 from |q| - 1, which a double keeps: a power multiplies it), else from the bit
// lengths of numerator and denominator (within a third), without computing q; for a float (of
// any exponent, in CLN) from its logarithm.
double decimal_magnitude(const GiNaC::numeric& q) {
  if (!q.is_rational()) return GiNaC::log(GiNaC::abs(q)).to_double() / std::log(10.0);
  const int bits = q.numer().int_length() - q.denom().int_length();
  if (std::abs(bits) >= 1000) return bits * std::log10(2.0);
  const double above_one = (GiNaC::abs(q) - 1).to_double();
  return std::abs(above_one) < 0.5 ? std::log1p(above_one) / std::log(10.0) : std::log10(std::abs(q.to_double()));
}

// Recursive descent over the grammar
//   sum     := product (('+' | '-') product)*
//   product := unary (('*' | '/') unary)*
//   unary   := ('+' | '-') unary | power
//   power   := primary ('^' unary)?          (right-associative; -x^2 is -(x^2))
//   primary := number | name | name '(' arguments ')' | '(' sum ')'
//   arguments := (sum (',' sum)*)?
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
      if (q.is_real()) check_magnitude(decimal_magnitude(q), at);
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
        if (pos_ < text_.size() && text_[pos_] == '*') fail_at(at, "'**' is not an operator", "use ^ for powers");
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
    if (GiNaC::is_a<GiNaC::numeric>(exponent)) {
      const auto& p = GiNaC::ex_to<GiNaC::numeric>(exponent);
      if (GiNaC::is_a<GiNaC::numeric>(base)) check_power(GiNaC::ex_to<GiNaC::numeric>(base), p, at);
      else check_exponent(p, at);
      if (exact_power_too_long(base, p)) base = in_floating_point(base, p);
    }
    return checked(GiNaC::pow(base, exponent), at);
  }
  // A constant power of a variable: GiNaC's exact arithmetic on a huge exponent (y^2^64, found by
  // fuzzing) runs for ever in its derivatives' coefficients, and no target needs one.
  void check_exponent(const GiNaC::numeric& exponent, std::size_t at) const {
    constexpr double k_max_exponent = 1e4;
    if (!exponent.is_real() || std::abs(exponent.to_double()) <= k_max_exponent) return;
    fail_at(at, "the exponent " + format_number(exponent.to_double(), 6) + " is too large",
            "a power of a variable takes an exponent from -10000 to 10000");
  }
  // GiNaC raises the numbers in a base to an integer power exactly, and a number near 1 with many
  // digits stays in range while its power grows without bound (0.999999999999999999^7939990000 has
  // 10^11 digits, found by fuzzing; (c*x)^9999 raises c alike). Past a few thousand bits the base's
  // numbers are taken in CLN's software floating point, deterministic on every machine, with the
  // digits a double needs after the power (20 + log10 |p|: the power multiplies the base's relative
  // error by |p|).
  static bool exact_power_too_long(const GiNaC::ex& base, const GiNaC::numeric& exponent) {
    constexpr double k_max_exact_bits = 16384;
    if (!exponent.is_real()) return false;
    if (GiNaC::is_a<GiNaC::numeric>(base) && GiNaC::abs(GiNaC::ex_to<GiNaC::numeric>(base)).is_equal(1)) return false;
    long bits = 1;
    for (auto node = base.preorder_begin(); node != base.preorder_end(); ++node) {
      if (!GiNaC::is_a<GiNaC::numeric>(*node) || !GiNaC::ex_to<GiNaC::numeric>(*node).is_crational()) continue;
      const auto& q = GiNaC::ex_to<GiNaC::numeric>(*node);
      for (const GiNaC::numeric& part : {q.real(), q.imag()}) {
        bits = std::max({bits, static_cast<long>(part.numer().int_length()), static_cast<long>(part.denom().int_length())});
      }
    }
    return std::abs(exponent.to_double()) * static_cast<double>(bits) > k_max_exact_bits;
  }
  static GiNaC::ex in_floating_point(const GiNaC::ex& base, const GiNaC::numeric& exponent) {
    struct Restore {
      long digits = GiNaC::Digits;
      ~Restore() { GiNaC::Digits = digits; }
    } restore;
    const double exponent_digits = std::log10(1 + std::abs(exponent.to_double()));
    GiNaC::Digits = 20 + static_cast<long>(std::ceil(std::min(exponent_digits, 400.0)));
    return base.evalf();
  }
  // A constant power, before GiNaC computes it: a pole (0^-1) or a result out of range (10^10^10).
  void check_power(const GiNaC::numeric& base, const GiNaC::numeric& exponent, std::size_t at) const {
    if (!exponent.is_real()) return;
    if (!base.is_real()) return check_exponent(exponent, at);  // sqrt(-2^44)^32^9, found by fuzzing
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
      std::vector<GiNaC::ex> args;
      if (!accept(')')) {
        args.push_back(sum());
        while (accept(',')) args.push_back(sum());
        if (!accept(')')) expect_close();
      }
      if (id == "min" || id == "max") {
        if (args.empty()) fail_at(start, id + "() needs at least one argument", "write " + id + "(a, b, ...)");
        return extremum(std::move(args), id == "max");
      }
      if (id == "atan2" || id == "hypot") {
        if (args.size() != 2) fail_at(start, "function " + quote_input(id) + " takes two arguments");
        if (id == "hypot") return GiNaC::sqrt(args[0] * args[0] + args[1] * args[1]);
        if (args[0].is_zero() && args[1].is_zero()) fail_at(start, "atan2(0, 0) is undefined");
        return GiNaC::atan2(args[0], args[1]);
      }
      if (args.size() != 1) fail_at(start, "function " + quote_input(id) + " takes one argument");
      const GiNaC::ex& arg = args.front();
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
    if (id == "z") return c_.z;
    if (id == "pi") return GiNaC::Pi;
    fail_at(start, "unknown symbol " + quote_input(id));
  }

  // max pairs its arguments as a balanced tree (fewer rounding steps deep than a chain), and
  // min(a, b) = -max(-a, -b).
  static GiNaC::ex extremum(std::vector<GiNaC::ex> args, bool is_max) {
    if (!is_max) {
      for (auto& a : args) a = -a;
    }
    while (args.size() > 1) {
      std::vector<GiNaC::ex> next;
      for (std::size_t i = 0; i + 1 < args.size(); i += 2) next.push_back(maximum(args[i], args[i + 1]));
      if (args.size() % 2 == 1) next.push_back(args.back());
      args = std::move(next);
    }
    return is_max ? args.front() : -args.front();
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

bool names_z(const std::string& text) {
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (!(std::isalpha(c) || c == '_' || std::isdigit(c))) {
      ++i;
      continue;
    }
    // A name or a number (whose exponent letter is no name): [A-Za-z0-9_.]+ as one token.
    const std::size_t start = i;
    while (i < text.size() && (std::isalnum(static_cast<unsigned char>(text[i])) || text[i] == '_' || text[i] == '.')) ++i;
    if (i - start == 1 && text[start] == 'z') return true;
  }
  return false;
}

}  // namespace tptdg::detail
