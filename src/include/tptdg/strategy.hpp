#pragma once
/// \file
/// Feedback strategies, chosen by name: pursuer `optimal`, `pure-pursuit`, `straight:X,Y`;
/// evader `optimal`, `straight:X,Y`, `pure-evasion` (`straight:X,Y,Z` in 3-D). One code for the
/// plane and space: templates on the dimension D, as the game solver.

#include <functional>
#include <memory>
#include <string>

#include "tptdg/game.hpp"

namespace tptdg {

enum class Role { pursuer, evader };

/// What a strategy may look at when it decides, besides the state.
template <int D>
struct DecisionContextOf {
  const TargetSet<D>& target;
  Speeds speeds;
  double dt;                                            ///< length of the step the control is held for
  std::function<const GameSolutionOf<D>&()> solution;  ///< the game solved at this state (computed once)
  /// The evader's control for this step. The evader decides first and the pursuer sees it, so a
  /// pursuer within a step of the evader can meet it there instead of overshooting.
  Vec<D> evader_control = Vec<D>::Zero();
};
using DecisionContext = DecisionContextOf<2>;
using DecisionContext3 = DecisionContextOf<3>;

/// A feedback strategy: the control u (|u| <= 1, a fraction of the player's top speed in a
/// direction) held constant over the next step.
template <int D>
class StrategyOf {
 public:
  virtual ~StrategyOf() = default;
  virtual Vec<D> control(const GameStateOf<D>& state, const DecisionContextOf<D>& context) const = 0;
  /// The name it was made from ("optimal", "straight:1,2").
  virtual std::string name() const = 0;
  /// True if control() uses context.solution().
  virtual bool needs_solution() const { return false; }
};
using Strategy = StrategyOf<2>;
using Strategy3 = StrategyOf<3>;

/// Makes a strategy of the game in R^D from its name; throws tptdg::Error listing the choices for
/// `role`, or naming the dimension when a `straight:` point has the wrong number of coordinates.
/// `optimal`: the capture-game strategy while B > 0, the attack-game strategy when B <= 0.
/// `pure-pursuit` (pursuer): head at the evader. A pursuer playing either heads for the meeting
/// point instead when it can meet the evader (holding its control) within the step. `pure-evasion` (evader): head straight away
/// from the pursuer. `straight:X,Y` (`straight:X,Y,Z` in 3-D): head to the point and stop there.
template <int D = 2>
std::unique_ptr<StrategyOf<D>> make_strategy(Role role, const std::string& name);

extern template std::unique_ptr<StrategyOf<2>> make_strategy<2>(Role, const std::string&);
extern template std::unique_ptr<StrategyOf<3>> make_strategy<3>(Role, const std::string&);

}  // namespace tptdg
