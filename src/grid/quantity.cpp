#include "tptdg/grid/quantity.hpp"

#include <limits>

#include "tptdg/error.hpp"
#include "tptdg/format.hpp"

namespace tptdg::grid {

const char* to_string(Quantity quantity) {
  switch (quantity) {
    case Quantity::barrier: return "barrier";
    case Quantity::value: return "value";
    case Quantity::winner: return "winner";
  }
  return "?";
}

Quantity parse_quantity(const std::string& text) {
  for (const Quantity q : {Quantity::barrier, Quantity::value, Quantity::winner}) {
    if (text == to_string(q)) return q;
  }
  throw Error("unknown --quantity " + quote_input(text) + "; use barrier, value or winner");
}

double quantity_at(Quantity quantity, const Target& target, const GameState& state, double gamma) {
  switch (quantity) {
    case Quantity::barrier: return barrier(target, state, gamma);
    case Quantity::value:
      // At equal speeds the capture game has no value (docs/math.md, "Equal speeds").
      if (gamma == 1.0 && barrier(target, state, gamma) > 0.0) return std::numeric_limits<double>::quiet_NaN();
      return signed_value(target, state.pursuer, state.evader, gamma);
    case Quantity::winner: return winner_from_barrier(barrier(target, state, gamma)) == Winner::pursuer ? 1.0 : -1.0;
  }
  return 0.0;
}

}  // namespace tptdg::grid
