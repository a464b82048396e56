#pragma once
/// \file
/// Feedback strategies, chosen by name: pursuer `optimal`, `pure-pursuit`, `straight:X,Y`;
/// evader `optimal`, `straight:X,Y`, `pure-evasion`.

#include <functional>
#include <memory>
#include <string>

#include "tptdg/game.hpp"

namespace tptdg {

enum class Role { pursuer, evader };

/// What a strategy may look at when it decides, besides the state.
struct DecisionContext {
  const Target& target;
  Speeds speeds;
  double dt;                                      ///< length of the step the control is held for
  std::function<const GameSolution&()> solution;  ///< the game solved at this state (computed once)
  /// The evader's control for this step. The evader decides first and the pursuer sees it, so a
  /// pursuer within a step of the evader can meet it there instead of overshooting.
  Vec2 evader_control = Vec2::Zero();
};

/// A feedback strategy: the control u (|u| <= 1, a fraction of the player's top speed in a
/// direction) held constant over the next step.
class Strategy {
 public:
  virtual ~Strategy() = default;
  virtual Vec2 control(const GameState& state, const DecisionContext& context) const = 0;
  /// The name it was made from ("optimal", "straight:1,2").
  virtual std::string name() const = 0;
  /// True if control() uses context.solution().
  virtual bool needs_solution() const { return false; }
};

/// Makes a strategy from its name; throws tptdg::Error listing the choices for `role`.
/// `optimal`: the capture-game strategy while B > 0, the attack-game strategy when B <= 0.
/// `pure-pursuit` (pursuer): head at the evader. A pursuer playing either heads for the meeting
/// point instead when it can meet the evader (holding its control) within the step. `pure-evasion` (evader): head straight away
/// from the pursuer. `straight:X,Y`: head to the point (X, Y) and stop there.
std::unique_ptr<Strategy> make_strategy(Role role, const std::string& name);

}  // namespace tptdg
