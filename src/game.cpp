#include "tptdg/game.hpp"

#include <cmath>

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
  if (speeds.evader >= speeds.pursuer) {
    throw Error("evader speed " + format_number(speeds.evader) + " must be below the pursuer speed " +
                format_number(speeds.pursuer) +
                ": the solution (Apollonius circle, barrier) needs a slower evader, gamma = vE/vP < 1");
  }
}

void validate_state(const GameState& state) {
  if (!is_finite(state.pursuer)) throw Error("pursuer position must be finite, got " + format_point(state.pursuer));
  if (!is_finite(state.evader)) throw Error("evader position must be finite, got " + format_point(state.evader));
  limits::check_point(state.pursuer, "pursuer position");
  limits::check_point(state.evader, "evader position");
  if (state.pursuer == state.evader) {
    throw Error("pursuer and evader start at the same point " + format_point(state.pursuer) +
                ": the evader is captured before the game begins; move one of them");
  }
}

double barrier(const Target& target, const GameState& state, double gamma) {
  const ApolloniusCircle a = apollonius_circle(state.pursuer, state.evader, gamma);
  return target.project(a.center).distance - a.radius;
}

Winner winner_from_barrier(double barrier_value) { return barrier_value > 0.0 ? Winner::pursuer : Winner::evader; }

namespace {

// The capture game (docs/math.md): x* = C + R (P - C) / |P - C|, Vc = |P - C| - R.
void solve_capture(GameSolution& s, const GameState& state, const Speeds& speeds) {
  const Vec2 toward = s.projection.point - s.apollonius.center;
  s.game = GameKind::capture;
  s.value = s.barrier;
  s.point = s.apollonius.center + s.apollonius.radius * toward / toward.norm();
  s.u_pursuer = unit_or_zero(s.point - state.pursuer);
  s.u_evader = unit_or_zero(s.point - state.evader);
  s.terminal_time = (s.point - state.pursuer).norm() / speeds.pursuer;
}

void solve_attack(GameSolution& s, const Target& target, const GameState& state, const Speeds& speeds,
                  AttackSolver solver) {
  s.game = GameKind::attack;
  s.attack = solve_attack_point(target, state.pursuer, state.evader, s.gamma, solver);
  if (!s.attack.converged) s.warnings.push_back("attack point: " + s.attack.status);
  s.point = s.attack.point;
  s.value = -s.attack.objective;
  s.u_pursuer = unit_or_zero(s.point - state.pursuer);
  s.u_evader = unit_or_zero(s.point - state.evader);
  s.terminal_time = (s.point - state.evader).norm() / speeds.evader;
}

}  // namespace

GameSolution solve_game(const Target& target, const GameState& state, const Speeds& speeds,
                        const SolveOptions& options) {
  validate_speeds(speeds);
  validate_state(state);
  GameSolution s;
  s.gamma = speeds.gamma();
  s.apollonius = apollonius_circle(state.pursuer, state.evader, s.gamma);
  s.projection = target.project(s.apollonius.center);
  s.barrier = s.projection.distance - s.apollonius.radius;
  s.winner = winner_from_barrier(s.barrier);
  if (target.h(state.evader) <= 0.0) {
    s.game = GameKind::attack;
    s.point = state.evader;
    s.value = (state.evader - state.pursuer).norm();
    s.u_pursuer = unit_or_zero(state.evader - state.pursuer);
    s.u_evader = Vec2::Zero();
    s.attack.point = state.evader;
    s.attack.converged = true;
    s.attack.status = "evader starts inside the target";
    s.warnings.push_back("evader starts inside the target at " + format_point(state.evader) +
                         ": the attack happens at t = 0");
    return s;
  }
  if (s.winner == Winner::pursuer) solve_capture(s, state, speeds);
  else solve_attack(s, target, state, speeds, options.attack_solver);
  return s;
}

double game_value(const Target& target, const GameState& state, double gamma) {
  const ApolloniusCircle a = apollonius_circle(state.pursuer, state.evader, gamma);
  const double b = target.project(a.center).distance - a.radius;
  if (b > 0.0) return b;
  return -solve_attack_point(target, state.pursuer, state.evader, gamma, AttackSolver::newton).objective;
}

HjiCheck hji_check(const Target& target, const GameState& state, const Speeds& speeds, double step) {
  const double gamma = speeds.gamma();
  HjiCheck c;
  for (int k = 0; k < 2; ++k) {
    const Vec2 d = k == 0 ? Vec2(step, 0.0) : Vec2(0.0, step);
    c.gradient_pursuer[k] = (game_value(target, {state.pursuer + d, state.evader}, gamma) -
                             game_value(target, {state.pursuer - d, state.evader}, gamma)) / (2.0 * step);
    c.gradient_evader[k] = (game_value(target, {state.pursuer, state.evader + d}, gamma) -
                            game_value(target, {state.pursuer, state.evader - d}, gamma)) / (2.0 * step);
  }
  c.residual = speeds.pursuer * c.gradient_pursuer.norm() - speeds.evader * c.gradient_evader.norm();
  return c;
}

}  // namespace tptdg
