#pragma once
// A straight-line program evaluating several GiNaC expressions of (x, y) or (x, y, z) at once, with common
// subexpressions computed once. The instructions run in runs of one operation each (all of one
// depth in the dependency graph, so independent of each other): one dispatch per run instead of
// one per instruction, with every instruction's operands and rounding as in program order.

#include <ginac/ginac.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "expression_parser.hpp"
#include "tptdg/vec2.hpp"

namespace tptdg {

class Tape {
 public:
  /// Compiles `roots`, functions of the first `dimension` (2 or 3) coordinates; throws
  /// tptdg::Error for constructs outside the supported set.
  Tape(const std::vector<GiNaC::ex>& roots, const detail::Coordinates& coordinates, int dimension);

  /// Evaluates all roots at z (D = the tape's dimension) into out[0 .. roots.size()).
  template <int D>
  void evaluate(const Vec<D>& z, double* out) const;

  std::size_t slot_count() const { return slot_count_; }
  std::size_t instruction_count() const { return operands_.size(); }
  /// How many runs of one operation the instructions are scheduled in (one dispatch each).
  std::size_t run_count() const { return runs_.size(); }

 private:
  enum class Op : std::uint8_t { add, sub, mul, div, inv, sqrt, pow, exp, log, sin, cos, tan, atan, atan2, abs, max, step };
  struct Instruction {
    Op op;
    std::uint32_t out, a, b;
  };
  struct Run {  // instructions [begin, end) of operands_, all with operation op
    Op op;
    std::uint32_t begin, end;
  };

  std::uint32_t emit(const GiNaC::ex& e);
  std::uint32_t emit_integer_power(std::uint32_t base, long exponent);
  std::uint32_t push(Op op, std::uint32_t a, std::uint32_t b = 0);
  std::uint32_t constant(double v);

  void place_constants_first();
  void schedule_in_runs();
  const std::string& canonical_key(const GiNaC::ex& e);
  std::vector<GiNaC::ex> operands_in_canonical_order(const GiNaC::ex& e);

  // Slots 0 .. dimension - 1 hold the coordinates, then the constants, then the results of code_ in order, so an
  // evaluation copies only the constants.
  std::vector<double> constants_;
  std::vector<bool> is_constant_;  // while compiling: which slots are constants
  std::vector<Instruction> code_;  // while compiling, in program order
  std::vector<Run> runs_;
  std::vector<std::uint64_t> operands_;  // the scheduled instructions' operand slots: b << 32 | a
  std::size_t slot_count_ = 0;
  std::vector<std::uint32_t> roots_;
  std::map<GiNaC::ex, std::uint32_t, GiNaC::ex_is_less> memo_;   // while compiling
  std::map<GiNaC::ex, std::string, GiNaC::ex_is_less> keys_;    // while compiling
};

}  // namespace tptdg
