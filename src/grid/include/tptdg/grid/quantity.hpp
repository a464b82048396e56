#pragma once
/// \file
/// What a value grid holds at each state (docs/math.md, "Value grids"): all float64.
///   barrier: B = dist(C, target) - R, > 0 where the pursuer wins; defined at every state.
///   value:   signed_value() (tptdg/game.hpp), +Vc = B in the capture set, -Va <= 0 in the attack set (0 on the
///            barrier, -|xE - xP| on the target's boundary): the pursuer-positive convention of
///            HJ solvers, whose zero level is the barrier. NaN where the evader is in the target
///            (h(xE) <= 0), where the attack-point solver did not converge, and in the capture
///            set at equal speeds (gamma = 1), where the capture game has no value.
///   winner:  +1 the pursuer wins (B > 0), -1 the evader does (B <= 0).

#include <string>

#include "tptdg/game.hpp"

namespace tptdg::grid {

enum class Quantity { barrier, value, winner };
const char* to_string(Quantity quantity);
/// "barrier", "value" or "winner"; throws tptdg::Error naming --quantity otherwise.
Quantity parse_quantity(const std::string& text);

/// `quantity` at `state` (thread safe; allocates nothing for a circle or an ellipse).
double quantity_at(Quantity quantity, const Target& target, const GameState& state, double gamma);

}  // namespace tptdg::grid
