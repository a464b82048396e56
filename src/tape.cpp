#include "tape.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <utility>

#include "tptdg/error.hpp"
#include "tptdg/format.hpp"

namespace tptdg {

Tape::Tape(const std::vector<GiNaC::ex>& roots, const detail::Coordinates& coordinates, int dimension)
    : constants_(dimension, 0.0), is_constant_(dimension, true) {
  const GiNaC::realsymbol* symbols[] = {&coordinates.x, &coordinates.y, &coordinates.z};
  for (int k = 0; k < dimension; ++k) memo_[*symbols[k]] = static_cast<std::uint32_t>(k);
  for (const auto& r : roots) roots_.push_back(emit(r));
  memo_.clear();  // only needed while compiling
  keys_.clear();
  place_constants_first();
  schedule_in_runs();
}

// Depth 0 holds the coordinates and the constants; an instruction lies one deeper than its deepest operand.
// Scheduled depth by depth, instructions read only slots written before them, and those of one
// depth are independent. Within a depth they are grouped by operation, the previous depth's last
// operation first, so that neighbours with the same operation share a run. Slots are then
// renumbered in that order: a run writes consecutive slots, and a result needs no index.
void Tape::schedule_in_runs() {
  std::vector<std::uint32_t> depth(slot_count_, 0);
  std::uint32_t deepest = 0;
  for (const Instruction& i : code_) {
    depth[i.out] = 1 + std::max(depth[i.a], depth[i.b]);  // unary: b = 0, a depth-0 slot
    deepest = std::max(deepest, depth[i.out]);
  }
  std::vector<std::vector<Instruction>> levels(deepest + 1);
  for (const Instruction& i : code_) levels[depth[i.out]].push_back(i);
  std::vector<Instruction> order;
  for (auto& level : levels) {
    const bool continues = !order.empty();
    const Op last = continues ? order.back().op : Op::add;
    const auto rank = [&](Op op) { return continues && op == last ? -1 : static_cast<int>(op); };
    std::stable_sort(level.begin(), level.end(),
                     [&](const Instruction& p, const Instruction& q) { return rank(p.op) < rank(q.op); });
    order.insert(order.end(), level.begin(), level.end());
  }
  const auto constant_count = static_cast<std::uint32_t>(constants_.size());
  std::vector<std::uint32_t> slot(slot_count_);
  for (std::uint32_t k = 0; k < constant_count; ++k) slot[k] = k;
  for (std::size_t k = 0; k < order.size(); ++k) slot[order[k].out] = constant_count + static_cast<std::uint32_t>(k);
  for (std::size_t k = 0; k < order.size(); ++k) {
    const Instruction& i = order[k];
    const auto at = static_cast<std::uint32_t>(k);
    if (runs_.empty() || runs_.back().op != i.op) runs_.push_back({i.op, at, at});
    ++runs_.back().end;
    operands_.push_back(static_cast<std::uint64_t>(slot[i.b]) << 32 | slot[i.a]);
  }
  for (auto& r : roots_) r = slot[r];
  code_.clear();
  code_.shrink_to_fit();
}

void Tape::place_constants_first() {
  const std::size_t n = constants_.size();
  std::vector<std::uint32_t> slot(n);
  std::vector<double> constants;
  for (std::size_t i = 0; i < n; ++i) {
    if (is_constant_[i]) {
      slot[i] = static_cast<std::uint32_t>(constants.size());
      constants.push_back(constants_[i]);
    }
  }
  std::uint32_t next = static_cast<std::uint32_t>(constants.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (!is_constant_[i]) slot[i] = next++;
  }
  for (Instruction& i : code_) {
    i.out = slot[i.out];
    i.a = slot[i.a];
    i.b = slot[i.b];
  }
  for (auto& r : roots_) r = slot[r];
  constants_ = std::move(constants);
  is_constant_.clear();
  slot_count_ = n;
}

std::uint32_t Tape::push(Op op, std::uint32_t a, std::uint32_t b) {
  const auto out = static_cast<std::uint32_t>(constants_.size());
  constants_.push_back(0.0);
  is_constant_.push_back(false);
  code_.push_back({op, out, a, b});
  return out;
}

std::uint32_t Tape::constant(double v) {
  const auto out = static_cast<std::uint32_t>(constants_.size());
  constants_.push_back(v);
  is_constant_.push_back(true);
  return out;
}

// x^n by repeated squaring; negative n through one reciprocal.
std::uint32_t Tape::emit_integer_power(std::uint32_t base, long exponent) {
  if (exponent < 0) return push(Op::inv, emit_integer_power(base, -exponent));
  if (exponent == 0) return constant(1.0);
  std::uint32_t result = 0;
  bool have = false;
  std::uint32_t square = base;
  for (long n = exponent;;) {
    if (n & 1) {
      result = have ? push(Op::mul, result, square) : square;
      have = true;
    }
    n >>= 1;
    if (n == 0) break;
    square = push(Op::mul, square, square);
  }
  return result;
}

std::uint32_t Tape::emit(const GiNaC::ex& e) {
  if (auto it = memo_.find(e); it != memo_.end()) return it->second;
  std::uint32_t out = 0;
  if (GiNaC::is_a<GiNaC::numeric>(e) || GiNaC::is_a<GiNaC::constant>(e)) {
    const GiNaC::ex v = GiNaC::evalf(e);
    if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_real()) {
      throw Error(std::string("target expression has a non-real constant ") + GiNaC::ex_to<GiNaC::basic>(e).class_name());
    }
    out = constant(GiNaC::ex_to<GiNaC::numeric>(v).to_double());
  } else if (GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e)) {
    const bool is_add = GiNaC::is_a<GiNaC::add>(e);
    const std::vector<GiNaC::ex> terms = operands_in_canonical_order(e);
    out = emit(terms[0]);
    for (std::size_t i = 1; i < terms.size(); ++i) {
      const GiNaC::ex& term = terms[i];
      // a - b and a / b read better and round once less than a + (-1 * b) or a * b^-1.
      if (is_add && GiNaC::is_a<GiNaC::mul>(term) && term.nops() >= 2 &&
          GiNaC::is_a<GiNaC::numeric>(term.op(term.nops() - 1)) &&
          GiNaC::ex_to<GiNaC::numeric>(term.op(term.nops() - 1)).is_equal(-1)) {
        out = push(Op::sub, out, emit(-term));
      } else if (!is_add && GiNaC::is_a<GiNaC::power>(term) && term.op(1).is_equal(-1)) {
        out = push(Op::div, out, emit(term.op(0)));
      } else {
        out = push(is_add ? Op::add : Op::mul, out, emit(term));
      }
    }
  } else if (GiNaC::is_a<GiNaC::power>(e)) {
    const GiNaC::ex base = e.op(0);
    const GiNaC::ex exponent = e.op(1);
    const std::uint32_t b = emit(base);
    if (GiNaC::is_a<GiNaC::numeric>(exponent) && GiNaC::ex_to<GiNaC::numeric>(exponent).is_integer() &&
        std::abs(GiNaC::ex_to<GiNaC::numeric>(exponent).to_long()) <= 64) {
      out = emit_integer_power(b, GiNaC::ex_to<GiNaC::numeric>(exponent).to_long());
    } else if (exponent.is_equal(GiNaC::numeric(1, 2))) {
      out = push(Op::sqrt, b);
    } else if (exponent.is_equal(GiNaC::numeric(-1, 2))) {
      out = push(Op::inv, push(Op::sqrt, b));
    } else if (GiNaC::is_a<GiNaC::numeric>(exponent) &&
               GiNaC::ex_to<GiNaC::numeric>(exponent).is_rational() &&
               GiNaC::ex_to<GiNaC::numeric>(exponent).denom() == 2) {
      // x^(k/2) = sqrt(x)^k keeps the domain of sqrt instead of pow's NaN for negative bases.
      out = emit_integer_power(push(Op::sqrt, b), GiNaC::ex_to<GiNaC::numeric>(exponent).numer().to_long());
    } else {
      out = push(Op::pow, b, emit(exponent));
    }
  } else if (GiNaC::is_a<GiNaC::function>(e)) {
    const std::string name = GiNaC::ex_to<GiNaC::function>(e).get_name();
    const std::uint32_t a = emit(e.op(0));
    if (name == "atan2") out = push(Op::atan2, a, emit(e.op(1)));
    else if (name == "maximum") out = push(Op::max, a, emit(e.op(1)));
    else if (name == "unit_step") out = push(Op::step, a);
    else if (name == "atan") out = push(Op::atan, a);  // GiNaC's form of atan2(y, c), c > 0 constant
    else if (name == "exp") out = push(Op::exp, a);
    else if (name == "log") out = push(Op::log, a);
    else if (name == "sin") out = push(Op::sin, a);
    else if (name == "cos") out = push(Op::cos, a);
    else if (name == "tan") out = push(Op::tan, a);
    else if (name == "abs") out = push(Op::abs, a);
    else throw Error("target expression: function " + quote_input(name) + " is not supported; use " +
                     detail::k_function_names);
  } else {
    throw Error(std::string("target expression: unsupported term of type ") + GiNaC::ex_to<GiNaC::basic>(e).class_name());
  }
  memo_[e] = out;
  return out;
}

// GiNaC orders the operands of sums and products by hashes seeded from the addresses of type
// names, which move with address randomisation: emitted in GiNaC's order, the same text would
// round differently from one process to the next. The key depends on structure alone.
const std::string& Tape::canonical_key(const GiNaC::ex& e) {
  if (auto it = keys_.find(e); it != keys_.end()) return it->second;
  std::string key;
  if (GiNaC::is_a<GiNaC::numeric>(e)) {
    std::ostringstream text;
    text << e;  // exact rationals (CLN's printing does not depend on addresses)
    key = "n" + text.str();
  } else if (GiNaC::is_a<GiNaC::symbol>(e) || GiNaC::is_a<GiNaC::constant>(e)) {
    std::ostringstream text;
    text << e;
    key = "s" + text.str();
  } else if (GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e)) {
    std::vector<std::string> parts;
    for (std::size_t i = 0; i < e.nops(); ++i) parts.push_back(canonical_key(e.op(i)));
    std::sort(parts.begin(), parts.end());
    key = GiNaC::is_a<GiNaC::add>(e) ? "+(" : "*(";
    for (const auto& p : parts) key += p + ",";
    key += ")";
  } else {
    key = GiNaC::is_a<GiNaC::function>(e) ? GiNaC::ex_to<GiNaC::function>(e).get_name()
                                         : GiNaC::ex_to<GiNaC::basic>(e).class_name();
    key += "(";
    for (std::size_t i = 0; i < e.nops(); ++i) key += canonical_key(e.op(i)) + ",";
    key += ")";
  }
  return keys_.emplace(e, std::move(key)).first->second;
}

std::vector<GiNaC::ex> Tape::operands_in_canonical_order(const GiNaC::ex& e) {
  std::vector<std::pair<std::string, GiNaC::ex>> keyed;
  for (std::size_t i = 0; i < e.nops(); ++i) keyed.emplace_back(canonical_key(e.op(i)), e.op(i));
  std::stable_sort(keyed.begin(), keyed.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<GiNaC::ex> terms;
  for (auto& [key, term] : keyed) terms.push_back(term);
  return terms;
}

template <int D>
void Tape::evaluate(const Vec<D>& z, double* out) const {
  constexpr std::size_t k_stack_slots = 512;
  double stack_slots[k_stack_slots];
  std::vector<double> heap_slots;
  double* s = stack_slots;
  if (slot_count_ > k_stack_slots) {
    heap_slots.resize(slot_count_);
    s = heap_slots.data();
  }
  std::copy(constants_.begin(), constants_.end(), s);
  for (int k = 0; k < D; ++k) s[k] = z[k];
  double* const result = s + constants_.size();  // the k-th instruction's slot is result + k
  const std::uint64_t* const operands = operands_.data();
  for (const Run& r : runs_) {
    // One loop per run: f(s[a], s[b]) in turn (unary operations ignore their b, slot 0).
    const auto run = [&](auto f) {
      for (std::uint32_t k = r.begin; k < r.end; ++k) {
        const std::uint64_t ab = operands[k];
        result[k] = f(s[ab & 0xffffffffu], s[ab >> 32]);
      }
    };
    switch (r.op) {
      case Op::add: run([](double u, double v) { return u + v; }); break;
      case Op::sub: run([](double u, double v) { return u - v; }); break;
      case Op::mul: run([](double u, double v) { return u * v; }); break;
      case Op::div: run([](double u, double v) { return u / v; }); break;
      case Op::inv: run([](double u, double) { return 1.0 / u; }); break;
      case Op::sqrt: run([](double u, double) { return std::sqrt(u); }); break;
      case Op::pow: run([](double u, double v) { return std::pow(u, v); }); break;
      case Op::exp: run([](double u, double) { return std::exp(u); }); break;
      case Op::log: run([](double u, double) { return std::log(u); }); break;
      case Op::sin: run([](double u, double) { return std::sin(u); }); break;
      case Op::cos: run([](double u, double) { return std::cos(u); }); break;
      case Op::tan: run([](double u, double) { return std::tan(u); }); break;
      case Op::atan: run([](double u, double) { return std::atan(u); }); break;
      case Op::atan2: run([](double u, double v) { return std::atan2(u, v); }); break;
      case Op::abs: run([](double u, double) { return std::fabs(u); }); break;
      // NaN (h undefined: outside) propagates through both, as through the other operations.
      case Op::max: run([](double u, double v) { return u > v ? u : (u <= v ? v : u + v); }); break;
      case Op::step: run([](double u, double) { return u > 0.0 ? 1.0 : (u < 0.0 ? 0.0 : 0.5 + u); }); break;
    }
  }
  for (std::size_t r = 0; r < roots_.size(); ++r) out[r] = s[roots_[r]];
}

template void Tape::evaluate<2>(const Vec2& z, double* out) const;
template void Tape::evaluate<3>(const Vec3& z, double* out) const;

}  // namespace tptdg
