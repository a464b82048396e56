#include "expression_parser.hpp"

#include <cctype>
#include <string_view>

#include "tptdg/error.hpp"

namespace tptdg::detail {
namespace {

constexpr const char* k_allowed = "use numbers, x, y, pi, + - * / ^, parentheses and "
                                  "sqrt exp log sin cos tan abs";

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
  [[noreturn]] void fail_at(std::size_t pos, const std::string& what) const {
    throw Error("target expression '" + text_ + "': " + what + " at column " +
                std::to_string(pos + 1) + "; " + k_allowed);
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
      if (accept('+')) e += product();
      else if (accept('-')) e -= product();
      else return e;
    }
  }
  GiNaC::ex product() {
    GiNaC::ex e = unary();
    for (;;) {
      skip_space();
      if (accept('*')) {
        e *= unary();
      } else if (pos_ < text_.size() && text_[pos_] == '/') {
        const std::size_t at = pos_;
        accept('/');
        const GiNaC::ex d = unary();
        if (d.is_zero()) fail_at(at, "division by zero");
        e /= d;
      } else {
        return e;
      }
    }
  }
  GiNaC::ex unary() {
    if (accept('-')) return -unary();
    if (accept('+')) return unary();
    return power();
  }
  GiNaC::ex power() {
    GiNaC::ex base = primary();
    if (accept('^')) return GiNaC::pow(base, unary());
    return base;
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
        if (exponent > 1000) fail_at(start, "number out of range");
        exponent = exponent * 10 + (text_[p++] - '0');
      }
      scale += sign * exponent;
      pos_ = p;
    }
    if (scale > 300 || scale < -300) fail_at(start, "number out of range");
    skip_space();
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
        fail_at(pos_, "function '" + id + "' takes one argument");
      }
      if (!accept(')')) expect_close();
      if (id == "sqrt") return GiNaC::sqrt(arg);
      if (id == "exp") return GiNaC::exp(arg);
      if (id == "log") return GiNaC::log(arg);
      if (id == "sin") return GiNaC::sin(arg);
      if (id == "cos") return GiNaC::cos(arg);
      if (id == "tan") return GiNaC::tan(arg);
      if (id == "abs") return GiNaC::abs(arg);
      fail_at(start, "unknown function '" + id + "'");
    }
    if (id == "x") return c_.x;
    if (id == "y") return c_.y;
    if (id == "pi") return GiNaC::Pi;
    fail_at(start, "unknown symbol '" + id + "'");
  }

  const std::string& text_;
  const Coordinates& c_;
  std::size_t pos_ = 0;
};

}  // namespace

GiNaC::ex parse_expression(const std::string& text, const Coordinates& coordinates) {
  try {
    return Parser(text, coordinates).parse();
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {  // GiNaC refuses poles such as log(0) or 0^(-1)
    throw Error("target expression '" + text + "' cannot be evaluated (" + e.what() +
                "); check for a division by zero or a logarithm of zero");
  }
}

}  // namespace tptdg::detail
