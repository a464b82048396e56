#pragma once
// A straight-line program evaluating several GiNaC expressions of (x, y) at once, with common
// subexpressions computed once.

#include <ginac/ginac.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "expression_parser.hpp"

namespace tptdg {

class Tape {
 public:
  /// Compiles `roots`; throws tptdg::Error for constructs outside the supported set.
  Tape(const std::vector<GiNaC::ex>& roots, const detail::Coordinates& coordinates);

  /// Evaluates all roots at (x, y) into out[0 .. roots.size()).
  void evaluate(double x, double y, double* out) const;

  std::size_t slot_count() const { return slot_count_; }

 private:
  enum class Op : std::uint8_t { add, sub, mul, div, inv, sqrt, pow, exp, log, sin, cos, tan, atan, atan2, abs, max, step };
  struct Instruction {
    Op op;
    std::uint32_t out, a, b;
  };

  std::uint32_t emit(const GiNaC::ex& e);
  std::uint32_t emit_integer_power(std::uint32_t base, long exponent);
  std::uint32_t push(Op op, std::uint32_t a, std::uint32_t b = 0);
  std::uint32_t constant(double v);

  void place_constants_first();
  const std::string& canonical_key(const GiNaC::ex& e);
  std::vector<GiNaC::ex> operands_in_canonical_order(const GiNaC::ex& e);

  // Slots 0 and 1 hold x and y, then the constants, then the results of code_ in order, so an
  // evaluation copies only the constants.
  std::vector<double> constants_;
  std::vector<bool> is_constant_;  // while compiling: which slots are constants
  std::vector<Instruction> code_;
  std::size_t slot_count_ = 0;
  std::vector<std::uint32_t> roots_;
  std::map<GiNaC::ex, std::uint32_t, GiNaC::ex_is_less> memo_;   // while compiling
  std::map<GiNaC::ex, std::string, GiNaC::ex_is_less> keys_;    // while compiling
};

}  // namespace tptdg
