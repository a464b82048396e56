#pragma once
/// \file
/// The game of kind (barrier B, winner) and the games of degree (capture and attack: value,
/// terminal point, optimal strategies), docs/math.md "Game of kind" to "Attack game of degree".

#include <string>
#include <vector>

#include "tptdg/apollonius.hpp"
#include "tptdg/attack_point.hpp"
#include "tptdg/capture_radius.hpp"
#include "tptdg/dominance.hpp"
#include "tptdg/target.hpp"

namespace tptdg {

enum class Winner { pursuer, evader };
enum class GameKind { capture, attack };
const char* to_string(Winner w);
const char* to_string(GameKind g);

/// Positions of both players, in length units, in R^D (D = 2 or 3).
template <int D>
struct GameStateOf {
  Vec<D> pursuer;
  Vec<D> evader;
};
using GameState = GameStateOf<2>;
using GameState3 = GameStateOf<3>;

/// Maximum speeds in length units per time unit; the evader must not be faster.
struct Speeds {
  double pursuer = 1.0;
  double evader = 0.5;
  double gamma() const { return evader / pursuer; }
};

/// Throws tptdg::Error unless both speeds are finite and positive and the evader is no faster
/// (gamma = 1, equal speeds, is allowed: docs/math.md, "Equal speeds").
void validate_speeds(const Speeds& speeds);
/// Throws tptdg::Error unless both positions are finite and distinct.
template <int D>
void validate_state(const GameStateOf<D>& state);

/// B(x) = dist(C, Omega) - R (docs/math.md): > 0 in the capture set, <= 0 in the attack set. At
/// gamma = 1, B1 = c - sigma(n) for the bisector half-plane n . z >= c, the limit of B. Evaluated
/// without C and R, so it keeps its digits as gamma -> 1.
double barrier(const Target& target, const GameState& state, double gamma);
/// The same in 3-D.
double barrier(const TargetSet<3>& target, const GameState3& state, double gamma);

/// Who wins where the barrier is `barrier_value`: the pursuer iff B > 0 (B = 0 is the evader's).
Winner winner_from_barrier(double barrier_value);

/// The solution of the game at one state, in R^D. The Apollonius circle is a sphere in 3-D.
template <int D>
struct GameSolutionOf {
  double gamma = 0.0;
  ApolloniusSphere<D> apollonius;   ///< gamma < 1 (at gamma = 1 its centre is at infinity: unset)
  PerpendicularBisector<D> bisector;  ///< gamma = 1: the evader's region is normal . z >= offset
  /// Of the Apollonius centre onto the target; at gamma = 1 the support point of the target in
  /// the bisector's normal direction (distance infinite).
  ProjectionOf<D> projection;
  double barrier = 0.0;             ///< B
  /// The nearest points of the target to the Apollonius centre when there are several (a
  /// dispersal state of a non-convex target: B is exact, but x* and the optimal strategies are
  /// not unique; `projection` is the first). Empty otherwise.
  std::vector<Vec<D>> dispersal;
  Winner winner = Winner::pursuer;  ///< pursuer iff B > 0
  GameKind game = GameKind::capture;
  /// Capture game: Vc = dist(x*, Omega) = B. Attack game: Va = |x+ - xP| - |x+ - xE| / gamma,
  /// the pursuer's distance to x+ when the evader arrives there.
  double value = 0.0;
  /// Why the game of degree has no value (then `value` is NaN): the capture game at gamma = 1
  /// with point capture. Empty otherwise.
  std::string no_value;
  Vec<D> point;                     ///< x* (capture game) or x+ (attack game)
  Vec<D> u_pursuer, u_evader;       ///< optimal headings (unit vectors; zero where undefined)
  double terminal_time = 0.0;       ///< time to reach `point` under optimal play
  AttackPointOf<D> attack;          ///< how x+ was found (attack game only)
  /// The capture radius l of the solution (SolveOptions::capture_radius). For l > 0 `barrier` is
  /// B_l, the evader's region is the oval |z - xE| <= gamma (|z - xP| - l) (`apollonius` stays the
  /// point-capture circle, which holds it), `projection` is the target's point nearest the
  /// Apollonius centre of `capture_pursuer_point`, values are those of the game with radius l.
  double capture_radius = 0.0;
  /// l > 0: the point k* of the pursuer's capture circle where B_l = B(k*, xE) (docs/math.md,
  /// "Capture radius"); xP otherwise.
  Vec<D> capture_pursuer_point;
  std::vector<std::string> warnings;
};
using GameSolution = GameSolutionOf<2>;
using GameSolution3 = GameSolutionOf<3>;

/// How solve_game works.
struct SolveOptions {
  AttackSolver attack_solver = AttackSolver::ipopt;
  /// Look for several nearest points of C on a non-convex target (GameSolution::dispersal): a
  /// second search of the boundary, which the simulation's solve at every step does without.
  bool detect_dispersal = true;
  /// The capture radius l >= 0 (docs/math.md, "Capture radius"); 0 is point capture.
  double capture_radius = 0.0;
};

/// Solves the game at `state`. Validates speeds and state (tptdg::Error). An evader that starts
/// inside the target has already attacked: game attack, point = xE, value = |xE - xP|, with a
/// warning. Warnings are about this state; the target's own are in Target::warnings().
GameSolution solve_game(const Target& target, const GameState& state, const Speeds& speeds,
                        const SolveOptions& options = {});

/// The game in 3-D: the same solution, from the same code (docs/math.md, "The game in R^n").
/// A capture radius is not supported in 3-D (tptdg::Error); 3-D targets are convex, so there is
/// no dispersal.
GameSolution3 solve_game(const TargetSet<3>& target, const GameState3& state, const Speeds& speeds,
                         const SolveOptions& options = {});

/// The same, given the state's dominance_contact() (a caller that already has it, like the
/// simulation, which needs B at every step, saves a projection).
GameSolution solve_game(const Target& target, const GameState& state, const Speeds& speeds,
                        const SolveOptions& options, const DominanceContact& contact);

/// The same in 3-D, given the state's dominance_contact() (the 3-D simulation's).
GameSolution3 solve_game(const TargetSet<3>& target, const GameState3& state, const Speeds& speeds,
                         const SolveOptions& options, const DominanceContactOf<3>& contact);

/// The same with a capture radius options.capture_radius > 0, given the state's capture_contact().
GameSolution solve_game(const Target& target, const GameState& state, const Speeds& speeds,
                        const SolveOptions& options, const CaptureContact& contact);

/// B_l (docs/math.md, "Capture radius"), = barrier() at l = 0. Validates l (tptdg::Error).
double barrier(const Target& target, const GameState& state, double gamma, double capture_radius);

/// The value V (Vc or Va) alone, for finite differences: cheaper than solve_game with the
/// newton attack solver.
double game_value(const Target& target, const GameState& state, double gamma);
double game_value(const TargetSet<3>& target, const GameState3& state, double gamma);

/// The signed value with the pursuer at `pursuer` and the evader at `evader`: Vc = B > 0 in the
/// capture set, -Va <= 0 in the attack set (Newton attack-point path; thread safe), so that it is
/// continuous across the barrier (0 there) and equal to -|xE - xP| on the target's boundary. An
/// evader in the target (h <= 0) gives NaN, as does an attack solve that does not converge (then
/// `converged`, if given, is set false). The value landscape and value grids (--quantity value).
double signed_value(const Target& target, const Vec2& pursuer, const Vec2& evader, double gamma,
                    bool* converged = nullptr);

/// The HJI equation checked by central differences of the value at a state (docs/math.md, "Checks"):
/// the gradients of V with respect to each player's position, and the residual
/// vP |grad_P V| - vE |grad_E V|, which vanishes for the true value.
template <int D>
struct HjiCheckOf {
  Vec<D> gradient_pursuer = Vec<D>::Zero();
  Vec<D> gradient_evader = Vec<D>::Zero();
  double residual = 0.0;
};
using HjiCheck = HjiCheckOf<2>;

/// Central differences with `step` (length units) of game_value(); meaningful away from the
/// barrier (B = 0), where the value changes formula, and from the target's boundary.
HjiCheck hji_check(const Target& target, const GameState& state, const Speeds& speeds, double step = 1e-5);
HjiCheckOf<3> hji_check(const TargetSet<3>& target, const GameState3& state, const Speeds& speeds,
                        double step = 1e-5);

}  // namespace tptdg
