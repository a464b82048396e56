#include "tptdg/simulate.hpp"

#include <cmath>
#include <cstdint>

#include "tptdg/error.hpp"
#include "tptdg/format.hpp"
#include "tptdg/limits.hpp"

namespace tptdg {
namespace {

// Motion over one step with both controls held: x(tau) = x0 + tau v.
struct Step {
  GameState start;
  Vec2 velocity_pursuer, velocity_evader;
  GameState at(double tau) const {
    return {start.pursuer + tau * velocity_pursuer, start.evader + tau * velocity_evader};
  }
};

// First tau in [0, dt] with |xP - xE| <= r: the squared distance is quadratic in tau.
std::optional<double> capture_time(const Step& s, double dt, double r) {
  const Vec2 d0 = s.start.evader - s.start.pursuer;
  const Vec2 dv = s.velocity_evader - s.velocity_pursuer;
  const double a = dv.squaredNorm(), b = 2.0 * d0.dot(dv), c = d0.squaredNorm() - r * r;
  if (c <= 0.0) return 0.0;
  if (a == 0.0) return std::nullopt;
  const double disc = b * b - 4.0 * a * c;
  if (disc < 0.0) return std::nullopt;
  // The smaller root, in the form that avoids cancellation.
  const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
  const double r1 = q / a, r2 = c / q;
  const double tau = std::min(r1, r2) >= 0.0 ? std::min(r1, r2) : std::max(r1, r2);
  if (tau < 0.0 || tau > dt) return std::nullopt;
  return tau;
}

// First tau in [0, dt] with g(tau) <= 0 given g(0) > 0: the step is scanned in a few pieces (a
// thin corner of the target is not stepped over) and the first sign change bisected.
template <class G>
std::optional<double> first_root(G&& g, double dt) {
  constexpr int k_pieces = 8;
  double lo = 0.0;
  for (int i = 1; i <= k_pieces; ++i) {
    const double hi = dt * i / k_pieces;
    if (g(hi) <= 0.0) {
      double a = lo, b = hi;
      for (int k = 0; k < 60 && b - a > 1e-15 * dt; ++k) {
        const double m = 0.5 * (a + b);
        if (g(m) <= 0.0) b = m; else a = m;
      }
      return b;  // the side where g <= 0: the event has happened
    }
    lo = hi;
  }
  return std::nullopt;
}

}  // namespace

const char* to_string(Outcome o) {
  switch (o) {
    case Outcome::capture: return "capture";
    case Outcome::attack: return "attack";
    case Outcome::timeout: return "timeout";
  }
  return "timeout";
}

void validate(const SimulationOptions& o) {
  if (!(std::isfinite(o.dt) && o.dt > 0.0)) {
    throw Error("dt must be a positive finite time step, got " + format_number(o.dt) + "; try --dt 0.001");
  }
  if (!(std::isfinite(o.t_max) && o.t_max > 0.0)) {
    throw Error("t_max must be a positive finite time, got " + format_number(o.t_max));
  }
  // Checked as doubles before any count is cast: t_max 1e300 or dt 1e-300 overflow an integer.
  limits::check(limits::simulation_steps, std::ceil(o.t_max / o.dt), "t_max / dt = " + format_number(o.t_max) + " / " +
                format_number(o.dt), "raise dt or lower t_max");
  if (o.capture_radius && !(std::isfinite(*o.capture_radius) && *o.capture_radius >= 0.0)) {
    throw Error("capture radius must be a finite number >= 0, got " + format_number(*o.capture_radius));
  }
}

SimulationResult simulate(const Target& target, const GameState& start, const Speeds& speeds,
                          const Strategy& pursuer, const Strategy& evader, const SimulationOptions& options) {
  validate_speeds(speeds);
  validate_state(start);
  validate(options);
  const double gamma = speeds.gamma();
  SimulationResult result;
  result.capture_radius = options.capture_radius.value_or(1e-3 * (start.evader - start.pursuer).norm());
  const double r = result.capture_radius;

  GameState state = start;
  double t = 0.0;
  double b = barrier(target, state, gamma);
  result.trajectory.push_back({t, state, b});
  auto finish = [&](Outcome o) {
    result.outcome = o;
    result.t_final = t;
    result.final_state = state;
    return result;
  };
  if (target.h(state.evader) <= 0.0) return finish(Outcome::attack);
  if ((state.evader - state.pursuer).norm() <= r) return finish(Outcome::capture);

  const auto steps = static_cast<std::int64_t>(std::ceil(options.t_max / options.dt - 1e-9));
  const SolveOptions solve{options.attack_solver};
  for (std::int64_t k = 0; k < steps; ++k) {
    const double t0 = static_cast<double>(k) * options.dt;  // not a running sum: no drift
    const double dt = std::min(options.dt, options.t_max - t0);
    std::optional<GameSolution> solved;
    const DecisionContext context{target, speeds, dt, [&]() -> const GameSolution& {
                                    if (!solved) solved = solve_game(target, state, speeds, solve);
                                    return *solved;
                                  }};
    const Step step{state, speeds.pursuer * pursuer.control(state, context),
                    speeds.evader * evader.control(state, context)};

    const std::optional<double> caught = capture_time(step, dt, r);
    const std::optional<double> reached =
        first_root([&](double tau) { return target.h(step.at(tau).evader); }, dt);
    // The earlier event ends the game; at a tie the evader, already in the target, has won.
    double tau = dt;
    std::optional<Outcome> event;
    if (reached && (!caught || *reached <= *caught)) {
      tau = *reached;
      event = Outcome::attack;
    } else if (caught) {
      tau = *caught;
      event = Outcome::capture;
    }

    const GameState next = step.at(tau);
    const double b_next = barrier(target, next, gamma);
    if (!result.t_switch && (b > 0.0) != (b_next > 0.0)) {
      const auto side = [&](double s) { return barrier(target, step.at(s), gamma) > 0.0; };
      const bool start_side = b > 0.0;
      double lo = 0.0, hi = tau;
      for (int i = 0; i < 60 && hi - lo > 1e-15 * dt; ++i) {
        const double m = 0.5 * (lo + hi);
        if (side(m) == start_side) lo = m; else hi = m;
      }
      result.t_switch = t0 + hi;
    }
    t = t0 + tau;
    state = next;
    b = b_next;
    result.trajectory.push_back({t, state, b});
    if (event) return finish(*event);
  }
  return finish(Outcome::timeout);
}

}  // namespace tptdg
