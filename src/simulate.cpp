#include "tptdg/simulate.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <utility>
#include <variant>

#include "tptdg/error.hpp"
#include "tptdg/format.hpp"
#include "tptdg/limits.hpp"

namespace tptdg {
namespace {

// Motion over one step with both controls held: x(tau) = x0 + tau v.
template <int D>
struct Step {
  GameStateOf<D> start;
  Vec<D> velocity_pursuer, velocity_evader;
  GameStateOf<D> at(double tau) const {
    return {start.pursuer + tau * velocity_pursuer, start.evader + tau * velocity_evader};
  }
};

// The point where g changes sign in [lo, hi] (g(lo) > 0 >= g(hi)), on the side where g <= 0: the
// event has happened there.
template <class G>
double bisect_root(G&& g, double lo, double hi) {
  const double width = hi - lo;
  for (int k = 0; k < 60 && hi - lo > 1e-15 * width; ++k) {
    const double m = 0.5 * (lo + hi);
    if (g(m) <= 0.0) hi = m; else lo = m;
  }
  return hi;
}

// Capture is |xP - xE| <= r; a closest approach within this of r, relative to the step's starting
// distance, also counts: a meeting that is exact in theory (an interception with r = 0) is not
// lost to rounding.
constexpr double k_capture_rounding = 1e-12;

// First tau in [0, dt] with |xP - xE| <= r: the squared distance is quadratic in tau, so the
// closest approach over the step decides whether there is one, and the smaller root is it.
template <int D>
std::optional<double> capture_time(const Step<D>& s, double dt, double r) {
  const Vec<D> d0 = s.start.evader - s.start.pursuer;
  const Vec<D> dv = s.velocity_evader - s.velocity_pursuer;
  const double a = dv.squaredNorm(), c = d0.squaredNorm() - r * r;
  if (c <= 0.0) return 0.0;
  if (a == 0.0) return std::nullopt;
  const double closest_tau = std::clamp(-d0.dot(dv) / a, 0.0, dt);
  const double closest = (d0 + closest_tau * dv).norm();
  if (closest > r + k_capture_rounding * d0.norm()) return std::nullopt;
  if (closest >= r) return closest_tau;
  // The smaller root, in the form that avoids cancellation (b < 0: the gap is closing). The
  // discriminant b^2 - 4ac is 4a (r^2 - m^2), m the line's distance from the origin (the closest
  // approach were the step unbounded), and is written so: as b^2 - 4ac, two nearly equal terms
  // cancel on a head-on approach and leave the root (and the gap at capture) wrong by 1e-3 r.
  const double b = 2.0 * d0.dot(dv);
  const double m = (d0 - (d0.dot(dv) / a) * dv).norm();
  const double root = 2.0 * std::sqrt(a * std::max(r - m, 0.0) * (r + m));
  const double tau = b < 0.0 ? 2.0 * c / (root - b) : (-b - root) / (2.0 * a);
  return std::clamp(tau, 0.0, closest_tau);
}

// A point of [a, b] with g <= 0, looked for by golden section on g (exact when g is unimodal
// there), or none.
template <class G>
std::optional<double> golden_dip(G&& g, double a, double b) {
  const double phi = (std::sqrt(5.0) - 1.0) / 2.0, width = b - a;
  double x1 = b - phi * (b - a), x2 = a + phi * (b - a);
  double g1 = g(x1), g2 = g(x2);
  for (int k = 0; k < 80 && b - a > 1e-15 * width; ++k) {
    if (g1 <= 0.0) return x1;
    if (g2 <= 0.0) return x2;
    if (g1 < g2) { b = x2; x2 = x1; g2 = g1; x1 = b - phi * (b - a); g1 = g(x1); }
    else { a = x1; x1 = x2; g1 = g2; x2 = a + phi * (b - a); g2 = g(x2); }
  }
  return std::nullopt;
}

// First tau in [lo, dt] with g(tau) <= 0 given g(lo) > 0, for targets not known to be convex:
// g sampled at 8 pieces; the first sign change is bisected, and round every sampled local
// minimum golden section looks for a dip below 0 between the samples (a thin part).
template <class G>
std::optional<double> first_dip(G&& g, double lo, double dt) {
  constexpr int k_pieces = 8;
  std::array<double, k_pieces + 1> s, v;
  for (int i = 0; i <= k_pieces; ++i) {
    s[i] = lo + (dt - lo) * i / k_pieces;
    v[i] = g(s[i]);
  }
  for (int j = 0; j <= k_pieces; ++j) {
    if (v[j] <= 0.0) return bisect_root(g, s[j - 1], s[j]);  // j > 0: g(lo) > 0
    const bool lowest = (j == 0 || v[j] <= v[j - 1]) && (j == k_pieces || v[j] <= v[j + 1]);
    if (!lowest) continue;
    const double a = s[std::max(j - 1, 0)], b = s[std::min(j + 1, k_pieces)];
    if (const auto m = golden_dip(g, a, b)) return bisect_root(g, a, *m);
  }
  return std::nullopt;
}

// The evader's arrival in the target over one step, located exactly whatever the target's
// thickness when the target is convex (docs/math.md, "Simulation"). The target's projection (its
// global nearest point) proves the half-space beyond the tangent (plane) there free of the target; along
// the step that excludes an interval, and stepping to its end is Newton's method on the distance,
// which is convex along the segment, so it never passes the first zero. The last half-plane is
// kept: a step that stays inside it needs no work. Targets not known to be convex (the checks
// warned) are sampled: first_dip.
template <int D>
class ArrivalLocator {
 public:
  explicit ArrivalLocator(const TargetSet<D>& target) : target_(target), convex_(target.is_convex()) {}

  // First tau in [0, dt] with the evader x0 + tau v in the target, given h(x0) > 0.
  std::optional<double> first_arrival(const Vec<D>& x0, const Vec<D>& v, double dt) {
    const auto h = [&](double tau) { return target_.h(x0 + tau * v); };
    if (v == Vec<D>::Zero() || (excluded(x0) && excluded(x0 + dt * v))) return std::nullopt;
    if (!convex_) return first_dip(h, 0.0, dt);
    // Distances this close to the target are at the projection's own accuracy: arrival.
    const double tolerance = k_arrival_tolerance * (target_.size() + (x0 - target_.interior_point()).norm());
    double tau = 0.0;
    for (int i = 0; i < k_max_iterations; ++i) {
      const Vec<D> z = x0 + tau * v;
      const ProjectionOf<D> p = target_.project(z);
      if (p.inside || p.distance == 0.0) return tau;
      const Vec<D> normal = (z - p.point) / p.distance;
      const double closing = -normal.dot(v);  // rate at which the distance falls
      if (p.distance <= tolerance) {
        // Within rounding of the target: the crossing of h, if there is one this close.
        const double reach = 2.0 * p.distance / std::max(closing, 1e-6 * v.norm());
        const double hi = closing > 0.0 ? std::min(dt, tau + reach) : tau;
        return hi > tau && h(hi) <= 0.0 ? bisect_root(h, tau, hi) : tau;
      }
      free_ = {p.point, normal};
      if (closing <= 0.0) return std::nullopt;  // moving away from the tangent
      tau += p.distance / closing;
      if (tau > dt) return std::nullopt;
    }
    return first_dip(h, tau, dt);  // not reached for a convex target: Newton is fast
  }

 private:
  static constexpr double k_arrival_tolerance = 1e-12;
  static constexpr int k_max_iterations = 64;

  // The half-plane n . (z - point) > 0, free of the target; none yet (n = 0) excludes nothing.
  struct FreeHalfPlane {
    Vec<D> point = Vec<D>::Zero();
    Vec<D> normal = Vec<D>::Zero();
  };
  bool excluded(const Vec<D>& z) const { return free_.normal.dot(z - free_.point) > 0.0; }

  const TargetSet<D>& target_;
  bool convex_;
  FreeHalfPlane free_;
};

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

namespace {

// The capture radius l of the game: a set radius is the game's (2-D), unset only stands in for
// point capture (l = 0).
double game_radius(const SimulationOptions& options) { return options.capture_radius.value_or(0.0); }

// B at a state with the point of the target nearest the dominance region: point capture in any
// dimension, B_l with a capture radius (2-D).
template <int D>
struct Contact {
  DominanceContactOf<D> point_capture;
  std::conditional_t<D == 2, CaptureContact, std::monostate> with_radius{};
  double barrier = 0.0;
};

// The game written once over the target type T: Target (2-D, which has the capture-radius game)
// or TargetSet<3>.
template <class T, int D = T::dimension>
SimulationResultOf<D> simulate_game(const T& target, const GameStateOf<D>& start, const Speeds& speeds,
                                    const StrategyOf<D>& pursuer, const StrategyOf<D>& evader,
                                    const SimulationOptions& options,
                                    const std::type_identity_t<TrajectorySinkOf<D>>& sink) {
  validate_simulation(start, speeds, options);
  const double gamma = speeds.gamma();
  SimulationResultOf<D> result;
  result.capture_radius = options.capture_radius.value_or(1e-3 * (start.evader - start.pursuer).norm());
  const double r = result.capture_radius;

  // B at a state comes with the point of the target nearest the dominance region; when a
  // strategy asks for the solution at the next step, solve_game is handed it (one projection per
  // step, not two). A capture radius that is set is the game's: B is then B_l and the optimal
  // strategies are those of the game with radius l (docs/math.md, "Capture radius"); unset, the
  // default radius only stands in for point capture.
  const double l = game_radius(options);
  const auto contact_at = [&](const GameStateOf<D>& s) {
    Contact<D> c;
    if constexpr (D == 2) {
      if (l > 0.0) {
        c.with_radius = capture_contact(target, s.pursuer, s.evader, gamma, l);
        c.barrier = c.with_radius.barrier;
        return c;
      }
    }
    c.point_capture = dominance_contact<D>(target, s.pursuer, s.evader, gamma);
    c.barrier = c.point_capture.barrier;
    return c;
  };
  const auto barrier_at = [&](const GameStateOf<D>& s) { return contact_at(s).barrier; };
  GameStateOf<D> state = start;
  double t = 0.0;
  Contact<D> contact = contact_at(state);
  double b = contact.barrier;
  // Each sample goes to the sink once the controls held from it to the next are known; the last
  // keeps zero controls.
  TrajectorySampleOf<D> pending{t, state, b};
  auto finish = [&](Outcome o) {
    sink(pending);
    result.outcome = o;
    result.t_final = t;
    result.final_state = state;
    return result;
  };
  if (target.h(state.evader) <= 0.0) return finish(Outcome::attack);
  if ((state.evader - state.pursuer).norm() <= r) return finish(Outcome::capture);

  const auto steps = static_cast<std::int64_t>(std::ceil(options.t_max / options.dt - 1e-9));
  const SolveOptions solve{options.attack_solver, false, l};  // the headings need no dispersal search
  ArrivalLocator<D> arrival(target);
  for (std::int64_t k = 0; k < steps; ++k) {
    const double t0 = static_cast<double>(k) * options.dt;  // not a running sum: no drift
    const double dt = std::min(options.dt, options.t_max - t0);
    std::optional<GameSolutionOf<D>> solved;
    DecisionContextOf<D> context{target, speeds, dt,
                                 [&]() -> const GameSolutionOf<D>& {
                                   if (!solved) {
                                     if constexpr (D == 2) {
                                       if (l > 0.0) solved = solve_game(target, state, speeds, solve, contact.with_radius);
                                     }
                                     if (!solved) solved = solve_game(target, state, speeds, solve, contact.point_capture);
                                   }
                                   return *solved;
                                 },
                                 Vec<D>::Zero()};
    // The evader decides first; the pursuer sees its control (to intercept within the step).
    context.evader_control = evader.control(state, context);
    const Vec<D> u_pursuer = pursuer.control(state, context);
    pending.u_pursuer = u_pursuer;
    pending.u_evader = context.evader_control;
    sink(pending);
    const Step<D> step{state, speeds.pursuer * u_pursuer, speeds.evader * context.evader_control};

    const std::optional<double> caught = capture_time(step, dt, r);
    const std::optional<double> reached = arrival.first_arrival(step.start.evader, step.velocity_evader, dt);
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

    const GameStateOf<D> next = step.at(tau);
    const Contact<D> contact_next = contact_at(next);
    const double b_next = contact_next.barrier;
    if (!result.t_switch && (b > 0.0) != (b_next > 0.0)) {
      const auto side = [&](double s) { return barrier_at(step.at(s)) > 0.0; };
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
    contact = contact_next;
    b = b_next;
    ++result.steps;
    pending = {t, state, b};
    if (event) return finish(*event);
  }
  return finish(Outcome::timeout);
}

// The whole trajectory kept: the sink overload into a vector.
template <class T, int D = T::dimension>
SimulationResultOf<D> simulate_kept(const T& target, const GameStateOf<D>& start, const Speeds& speeds,
                                    const StrategyOf<D>& pursuer, const StrategyOf<D>& evader,
                                    const SimulationOptions& options) {
  std::vector<TrajectorySampleOf<D>> trajectory;
  SimulationResultOf<D> result = simulate_game(target, start, speeds, pursuer, evader, options,
                                               [&](const TrajectorySampleOf<D>& s) { trajectory.push_back(s); });
  result.trajectory = std::move(trajectory);
  return result;
}

}  // namespace

template <int D>
void validate_simulation(const GameStateOf<D>& start, const Speeds& speeds, const SimulationOptions& options) {
  validate_speeds(speeds);
  validate_state(start);
  validate(options);
  if (!options.capture_radius) return;
  if constexpr (D == 2) {
    validate_capture_radius(*options.capture_radius, start.pursuer, start.evader);
  } else if (*options.capture_radius != 0.0) {
    throw Error("capture radius " + format_number(*options.capture_radius) +
                ": the game with a capture radius is 2-D only; leave it out in 3-D (point capture)");
  }
}

template void validate_simulation<2>(const GameStateOf<2>&, const Speeds&, const SimulationOptions&);
template void validate_simulation<3>(const GameStateOf<3>&, const Speeds&, const SimulationOptions&);

SimulationResult simulate(const Target& target, const GameState& start, const Speeds& speeds,
                          const Strategy& pursuer, const Strategy& evader, const SimulationOptions& options) {
  return simulate_kept(target, start, speeds, pursuer, evader, options);
}

SimulationResult simulate(const Target& target, const GameState& start, const Speeds& speeds,
                          const Strategy& pursuer, const Strategy& evader, const SimulationOptions& options,
                          const TrajectorySink& sink) {
  return simulate_game(target, start, speeds, pursuer, evader, options, sink);
}

SimulationResult3 simulate(const TargetSet<3>& target, const GameState3& start, const Speeds& speeds,
                           const Strategy3& pursuer, const Strategy3& evader, const SimulationOptions& options) {
  return simulate_kept(target, start, speeds, pursuer, evader, options);
}

SimulationResult3 simulate(const TargetSet<3>& target, const GameState3& start, const Speeds& speeds,
                           const Strategy3& pursuer, const Strategy3& evader, const SimulationOptions& options,
                           const TrajectorySink3& sink) {
  return simulate_game(target, start, speeds, pursuer, evader, options, sink);
}

}  // namespace tptdg
