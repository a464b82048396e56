#include "tptdg/attack_point.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "attack_objective.hpp"
#include "attack_point_ipopt.hpp"
#include "boundary_newton.hpp"
#include "tptdg/error.hpp"
#include "tptdg/format.hpp"

namespace tptdg {
namespace {

struct Candidate {
  Vec2 point;
  double objective;
  int iterations;
  bool refined;
};

// Newton from one sampled local minimum, kept only if it improves on the sample (so a step
// that wandered to another stationary point, a maximum say, is rejected).
Candidate refine(const Target& target, const AttackObjective& f, const Vec2& seed, double max_step,
                 double tolerance) {
  const double seed_value = f.value(seed);
  const auto phi = [&f](const Vec2& z) { return f.jet(z); };
  const auto result = boundary_newton(target, phi, seed, max_step, tolerance);
  if (result) {
    const double v = f.value(result->point);
    if (v <= seed_value + tolerance && v <= 0.0) return {result->point, v, result->iterations, true};
  }
  return {seed, seed_value, 0, false};
}

}  // namespace

AttackSolver parse_attack_solver(const std::string& name) {
  if (name == "ipopt") return AttackSolver::ipopt;
  if (name == "newton" || name == "fast") return AttackSolver::newton;
  throw Error("unknown attack solver " + quote_input(name) + "; use ipopt or newton");
}

const char* to_string(AttackSolver solver) {
  return solver == AttackSolver::ipopt ? "ipopt" : "newton";
}

AttackPoint solve_attack_point(const Target& target, const Vec2& pursuer, const Vec2& evader,
                               double gamma, AttackSolver solver) {
  const AttackObjective f{pursuer, evader, gamma};
  const double scale = target.size() + (evader - target.interior_point()).norm() +
                       (pursuer - target.interior_point()).norm();
  const double tolerance = 1e-11 * scale;  // a Newton step this short leaves ~1e-22 (quadratic)

  AttackPoint out;
  out.solver = solver;
  Candidate best{evader, std::numeric_limits<double>::infinity(), 0, false};
  // Every feasible (f <= 0) sampled local minimum of f along every curve is refined; corners,
  // where f can have a kink minimum, are candidates as they are.
  for (const auto& curve : target.boundary()) {
    const auto& ref = curve->reference();
    const int n = static_cast<int>(ref.size());
    std::vector<double> values(n);
    for (int i = 0; i < n; ++i) values[i] = f.value(ref[i].point);
    const double max_step = 2.0 * curve->length() / n;
    for (int i = 0; i < n; ++i) {
      const double v = values[i];
      if (!(v <= 0.0 && v <= values[(i + n - 1) % n] && v < values[(i + 1) % n])) continue;
      ++out.local_minima;
      const Candidate c = refine(target, f, ref[i].point, max_step, tolerance);
      if (c.objective < best.objective) best = c;
    }
    for (const auto& corner : curve->corners()) {
      const double v = f.value(corner.point);
      if (v <= 0.0 && v < best.objective) best = {corner.point, v, 0, true};
    }
  }
  // Near the boundary f has a sharp minimum close to the evader's own nearest boundary point,
  // narrower than the scan's spacing: seed from that point too.
  const Projection near = target.project(evader);
  if (!near.inside && f.value(near.point) <= 0.0) {
    const double step = std::max(near.distance, 1e-3 * target.size());
    const Candidate c = refine(target, f, near.point, step, tolerance);
    if (c.objective < best.objective) best = c;
  }
  if (!std::isfinite(best.objective)) {
    out.point = evader;
    out.objective = f.value(evader);
    out.status = "no boundary point is reached by the evader first: the state is not in the attack set";
    return out;
  }

  if (solver == AttackSolver::ipopt) {
    const IpoptOutcome ipopt = solve_attack_with_ipopt(target, f, best.point);
    const double v = f.value(ipopt.point);
    // Ipopt is local and starts from the global scan's best: an answer that is not converged,
    // not on the boundary or worse than that start (a kink of a non-smooth boundary can send it
    // off) is not returned; the certified start is.
    const bool feasible = std::abs(target.h(ipopt.point)) <= 1e-9 * scale && v <= tolerance;
    if (ipopt.converged && feasible && v <= best.objective + tolerance) {
      out.point = ipopt.point;
      out.objective = v;
      out.converged = true;
      out.iterations = ipopt.iterations;
      out.status = ipopt.status;
    } else {
      out.point = best.point;
      out.objective = best.objective;
      out.converged = false;
      out.iterations = ipopt.iterations;
      const std::string why = !ipopt.converged ? ipopt.status
                              : !feasible      ? "Ipopt converged off the boundary"
                                               : "Ipopt converged to a worse point than its start";
      out.status = why + "; the best point of the boundary scan and Newton is returned";
    }
  } else {
    out.point = best.point;
    out.objective = best.objective;
    out.converged = best.refined;
    out.iterations = best.iterations;
    out.status = best.refined ? "optimal" : "Newton did not converge; best scanned point returned";
  }
  return out;
}

}  // namespace tptdg
