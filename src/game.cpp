#include "tptdg/game.hpp"

#include <cmath>
#include <limits>
#include <type_traits>

#include "tptdg/dominance.hpp"
#include "tptdg/error.hpp"
#include "tptdg/format.hpp"
#include "tptdg/limits.hpp"

namespace tptdg {

const char* to_string(Winner w) { return w == Winner::pursuer ? "pursuer" : "evader"; }
const char* to_string(GameKind g) { return g == GameKind::capture ? "capture" : "attack"; }

void validate_speeds(const Speeds& speeds) {
  for (const auto& [value, name] : {std::pair{speeds.pursuer, "pursuer"}, std::pair{speeds.evader, "evader"}}) {
    if (!(std::isfinite(value) && value > 0.0)) {
      throw Error(std::string(name) + " speed must be a positive finite number, got " + format_number(value));
    }
  }
  if (speeds.evader > speeds.pursuer) {
    throw Error("evader speed " + format_number(speeds.evader) + " is above the pursuer speed " +
                format_number(speeds.pursuer) +
                ": the solution (Apollonius circle, barrier) needs an evader no faster than the pursuer, "
                "gamma = vE/vP <= 1");
  }
}

template <int D>
void validate_state(const GameStateOf<D>& state) {
  if (!is_finite(state.pursuer)) throw Error("pursuer position must be finite, got " + format_point(state.pursuer));
  if (!is_finite(state.evader)) throw Error("evader position must be finite, got " + format_point(state.evader));
  limits::check_point(state.pursuer, "pursuer position");
  limits::check_point(state.evader, "evader position");
  if (state.pursuer == state.evader) {
    throw Error("pursuer and evader start at the same point " + format_point(state.pursuer) +
                ": the evader is captured before the game begins; move one of them");
  }
}

template void validate_state(const GameStateOf<2>&);
template void validate_state(const GameStateOf<3>&);

double barrier(const Target& target, const GameState& state, double gamma) {
  return dominance_contact(target, state.pursuer, state.evader, gamma).barrier;
}

double barrier(const TargetSet<3>& target, const GameState3& state, double gamma) {
  return dominance_contact<3>(target, state.pursuer, state.evader, gamma).barrier;
}

Winner winner_from_barrier(double barrier_value) { return barrier_value > 0.0 ? Winner::pursuer : Winner::evader; }

const char* const k_no_capture_value =
    "none: at equal speeds (gamma = 1) the pursuer cannot capture the evader without a capture "
    "radius; it keeps the evader out of the target (B1 > 0), and capture at x* happens only if the "
    "evader heads there too";

namespace {

// The game is written once over the target type T: Target (2-D, with its boundary curves) or
// TargetSet<3>; what differs per dimension (the attack point's scan of the boundary, dispersal,
// the capture radius) is reached through overloads on T.

// The capture game (docs/math.md): x* = C + R (P - C) / |P - C| = P + B (C - P) / |C - P|, the
// second form without C and R (which grow like 1 / (1 - gamma^2)); Vc = |P - C| - R = B. At
// gamma = 1 x* is the point of the bisector nearest the target and there is no value. With a
// capture radius l > 0 the capture point (the oval's point nearest the target) is given, and the
// pursuer comes within l of it as the evader arrives.
template <int D>
void solve_capture(GameSolutionOf<D>& s, const GameStateOf<D>& state, const Speeds& speeds,
                   const Vec<D>* capture_point) {
  s.game = GameKind::capture;
  if (s.gamma == 1.0) {
    s.value = std::numeric_limits<double>::quiet_NaN();
    s.no_value = k_no_capture_value;
  } else {
    s.value = s.barrier;
  }
  s.point = capture_point ? *capture_point
                          : Vec<D>(s.projection.point + s.barrier * apollonius_direction<D>(s.projection.point, state.pursuer,
                                                                                           state.evader, s.gamma));
  s.u_pursuer = unit_or_zero<D>(s.point - state.pursuer);
  s.u_evader = unit_or_zero<D>(s.point - state.evader);
  s.terminal_time = ((s.point - state.pursuer).norm() - s.capture_radius) / speeds.pursuer;
}

// The attack point minimises f(z) = -|z - xP| + |z - xE| / gamma along the boundary whatever
// the capture radius: the pursuer's margin at the evader's arrival is -f - l (docs/math.md,
// "Capture radius"), the same minimiser, the value less l.
template <class T, int D = T::dimension>
void solve_attack(GameSolutionOf<D>& s, const T& target, const GameStateOf<D>& state, const Speeds& speeds,
                  AttackSolver solver) {
  s.game = GameKind::attack;
  s.attack = solve_attack_point(target, state.pursuer, state.evader, s.gamma, solver);
  if (!s.attack.converged) s.warnings.push_back("attack point: " + s.attack.status);
  s.point = s.attack.point;
  s.value = -s.attack.objective - s.capture_radius;
  if (s.capture_radius > 0.0 && s.value < 0.0) {
    s.warnings.push_back("attack point: the evader reaches it only " + format_number(s.value + s.capture_radius) +
                         " ahead of the pursuer, within the capture radius; B_l and the attack search disagree");
  }
  s.u_pursuer = unit_or_zero<D>(s.point - state.pursuer);
  s.u_evader = unit_or_zero<D>(s.point - state.evader);
  s.terminal_time = (s.point - state.evader).norm() / speeds.evader;
}

// Everything after the barrier: who wins, and the game of degree that follows.
template <class T, int D = T::dimension>
GameSolutionOf<D>& finish_solution(GameSolutionOf<D>& s, const T& target, const GameStateOf<D>& state,
                                   const Speeds& speeds, const SolveOptions& options,
                                   const std::type_identity_t<Vec<D>>* capture_point) {
  s.winner = winner_from_barrier(s.barrier);
  if (target.h(state.evader) <= 0.0) {
    s.game = GameKind::attack;
    s.point = state.evader;
    s.value = (state.evader - state.pursuer).norm() - s.capture_radius;
    s.u_pursuer = unit_or_zero<D>(state.evader - state.pursuer);
    s.u_evader = Vec<D>::Zero();
    s.attack.point = state.evader;
    s.attack.converged = true;
    s.attack.status = "evader starts inside the target";
    s.warnings.push_back("evader starts inside the target at " + format_point(state.evader) +
                         ": the attack happens at t = 0");
    return s;
  }
  if (s.winner == Winner::pursuer) solve_capture<D>(s, state, speeds, capture_point);
  else solve_attack(s, target, state, speeds, options.attack_solver);
  return s;
}

// The dispersal search needs the boundary curves: 2-D only (3-D targets are convex).
void detect_dispersal(GameSolution& s, const Target& target) {
  // Equal distances to rounding: 1e-9 of the scale of the distances compared.
  const double tolerance = 1e-9 * (target.size() + s.projection.distance);
  std::vector<Vec2> nearest = target.nearest_points(s.apollonius.center, tolerance);
  if (nearest.size() > 1) {
    s.dispersal = std::move(nearest);
    std::string where;
    for (const Vec2& p : s.dispersal) where += (where.empty() ? "" : ", ") + format_point(p);
    s.warnings.push_back("dispersal: the Apollonius centre has " + std::to_string(s.dispersal.size()) +
                         " nearest points on the target (" + where +
                         "): B is exact, the capture point and the optimal strategies are not unique");
  }
}

// The game from the point-capture dominance contact, in any dimension.
template <class T, int D = T::dimension>
GameSolutionOf<D> solve_from_contact(const T& target, const GameStateOf<D>& state, const Speeds& speeds,
                                     const SolveOptions& options, const DominanceContactOf<D>& contact) {
  validate_speeds(speeds);
  validate_state(state);
  GameSolutionOf<D> s;
  s.gamma = speeds.gamma();
  s.capture_pursuer_point = state.pursuer;
  if (s.gamma == 1.0) {
    s.bisector = perpendicular_bisector<D>(state.pursuer, state.evader);
    s.projection = {contact.point, std::numeric_limits<double>::infinity(), false};
  } else {
    s.apollonius = apollonius_sphere<D>(state.pursuer, state.evader, s.gamma);
    s.projection = {contact.point, contact.centre_inside ? 0.0 : (contact.point - s.apollonius.center).norm(),
                    contact.centre_inside};
  }
  s.barrier = contact.barrier;
  if constexpr (D == 2) {
    if (options.detect_dispersal && s.gamma < 1.0 && !contact.centre_inside && !target.is_convex()) {
      detect_dispersal(s, target);
    }
  }
  return finish_solution(s, target, state, speeds, options, nullptr);
}

// Central differences of the value, in any dimension.
template <class T, int D = T::dimension>
HjiCheckOf<D> hji_check_of(const T& target, const GameStateOf<D>& state, const Speeds& speeds, double step) {
  const double gamma = speeds.gamma();
  HjiCheckOf<D> c;
  for (int k = 0; k < D; ++k) {
    const Vec<D> d = step * Vec<D>::Unit(k);
    c.gradient_pursuer[k] = (game_value(target, {state.pursuer + d, state.evader}, gamma) -
                             game_value(target, {state.pursuer - d, state.evader}, gamma)) / (2.0 * step);
    c.gradient_evader[k] = (game_value(target, {state.pursuer, state.evader + d}, gamma) -
                            game_value(target, {state.pursuer, state.evader - d}, gamma)) / (2.0 * step);
  }
  c.residual = speeds.pursuer * c.gradient_pursuer.norm() - speeds.evader * c.gradient_evader.norm();
  return c;
}

}  // namespace

GameSolution solve_game(const Target& target, const GameState& state, const Speeds& speeds,
                        const SolveOptions& options) {
  validate_speeds(speeds);
  validate_state(state);
  if (options.capture_radius != 0.0) {  // NaN too: validated
    validate_capture_radius(options.capture_radius, state.pursuer, state.evader);
    return solve_game(target, state, speeds, options,
                      capture_contact(target, state.pursuer, state.evader, speeds.gamma(), options.capture_radius));
  }
  return solve_game(target, state, speeds, options,
                    dominance_contact(target, state.pursuer, state.evader, speeds.gamma()));
}

GameSolution3 solve_game(const TargetSet<3>& target, const GameState3& state, const Speeds& speeds,
                         const SolveOptions& options) {
  validate_speeds(speeds);
  validate_state(state);
  if (options.capture_radius != 0.0) {
    throw Error("a capture radius is not supported in 3-D yet; leave it out (point capture)");
  }
  return solve_from_contact(target, state, speeds, options,
                            dominance_contact<3>(target, state.pursuer, state.evader, speeds.gamma()));
}

GameSolution solve_game(const Target& target, const GameState& state, const Speeds& speeds,
                        const SolveOptions& options, const DominanceContact& contact) {
  return solve_from_contact(target, state, speeds, options, contact);
}

GameSolution3 solve_game(const TargetSet<3>& target, const GameState3& state, const Speeds& speeds,
                         const SolveOptions& options, const DominanceContactOf<3>& contact) {
  if (options.capture_radius != 0.0) {
    throw Error("a capture radius is not supported in 3-D yet; leave it out (point capture)");
  }
  return solve_from_contact(target, state, speeds, options, contact);
}

GameSolution solve_game(const Target& target, const GameState& state, const Speeds& speeds,
                        const SolveOptions& options, const CaptureContact& contact) {
  validate_speeds(speeds);
  validate_state(state);
  validate_capture_radius(options.capture_radius, state.pursuer, state.evader);
  GameSolution s;
  s.gamma = speeds.gamma();
  s.capture_radius = options.capture_radius;
  s.capture_pursuer_point = contact.pursuer_point;
  const DominanceContact& c = contact.contact;
  if (s.gamma == 1.0) {
    s.bisector = perpendicular_bisector(state.pursuer, state.evader);
    s.projection = {c.point, std::numeric_limits<double>::infinity(), false};
  } else {
    s.apollonius = apollonius_circle(state.pursuer, state.evader, s.gamma);
    const Vec2 centre = apollonius_circle(contact.pursuer_point, state.evader, s.gamma).center;
    s.projection = {c.point, c.centre_inside ? 0.0 : (c.point - centre).norm(), c.centre_inside};
  }
  s.barrier = contact.barrier;
  if (s.capture_radius > 0.0 && !contact.certified) {
    s.warnings.push_back("capture radius: the sign of B_l = " + format_number(s.barrier) +
                         " was found by a scan of the pursuer's capture circle and is not proven "
                         "(docs/math.md, \"Capture radius\")");
  }
  if (s.capture_radius > 0.0 && !target.is_convex()) {
    s.warnings.push_back(
        "capture radius on a target that is not convex: B_l > 0 still proves the capture set, but the "
        "capture value and point are those of the best Apollonius disk holding the oval (a lower bound), "
        "and dispersal is not searched (docs/math.md, \"Capture radius\")");
  }
  return finish_solution(s, target, state, speeds, options, &contact.capture_point);
}

double barrier(const Target& target, const GameState& state, double gamma, double capture_radius) {
  if (capture_radius == 0.0) return barrier(target, state, gamma);
  validate_capture_radius(capture_radius, state.pursuer, state.evader);
  return capture_contact(target, state.pursuer, state.evader, gamma, capture_radius).barrier;
}

double game_value(const Target& target, const GameState& state, double gamma) {
  const double b = barrier(target, state, gamma);
  if (b > 0.0) return b;
  return -solve_attack_point(target, state.pursuer, state.evader, gamma, AttackSolver::newton).objective;
}

double signed_value(const Target& target, const Vec2& pursuer, const Vec2& evader, double gamma,
                    bool* converged) {
  if (converged) *converged = true;
  constexpr double k_nan = std::numeric_limits<double>::quiet_NaN();
  if (!(target.h(evader) > 0.0)) return k_nan;
  // docs/math.md: B = dist(C, Omega) - R; Vc = B in the capture set, Va = -f(x†) in the attack set.
  const ApolloniusCircle a = apollonius_circle(pursuer, evader, gamma);
  const double b = target.project(a.center).distance - a.radius;
  if (b > 0.0) return b;
  const AttackPoint ap = solve_attack_point(target, pursuer, evader, gamma, AttackSolver::newton);
  if (!ap.converged) {
    if (converged) *converged = false;
    return k_nan;
  }
  return ap.objective;
}

double game_value(const TargetSet<3>& target, const GameState3& state, double gamma) {
  const double b = barrier(target, state, gamma);
  if (b > 0.0) return b;
  return -solve_attack_point(target, state.pursuer, state.evader, gamma, AttackSolver::ipopt).objective;
}

HjiCheckOf<3> hji_check(const TargetSet<3>& target, const GameState3& state, const Speeds& speeds, double step) {
  return hji_check_of(target, state, speeds, step);
}

HjiCheck hji_check(const Target& target, const GameState& state, const Speeds& speeds, double step) {
  return hji_check_of(target, state, speeds, step);
}

}  // namespace tptdg
