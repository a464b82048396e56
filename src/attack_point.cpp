#include "tptdg/attack_point.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "attack_objective.hpp"
#include "attack_point_ipopt.hpp"
#include "boundary_newton.hpp"
#include "golden_section.hpp"
#include "tptdg/dominance.hpp"
#include "tptdg/error.hpp"
#include "tptdg/format.hpp"

namespace tptdg {
namespace {

// How a candidate was refined.
enum class Refinement {
  newton,  // Newton's method, its answer certified a local minimum
  golden,  // golden section on the curve parameter, within a bracket of the scan
  corner,  // a corner of the boundary, as it is
  none,    // the seed itself: neither refinement improved on it
};

struct Candidate {
  Vec2 point;
  double objective = std::numeric_limits<double>::infinity();
  int iterations = 0;
  Refinement refinement = Refinement::none;
};

// A piece of one boundary curve, [lo, hi] in its parameter (hi may exceed 1), holding a minimum.
struct Bracket {
  const BoundaryCurve* curve;
  double lo, hi;
};

// The reference samples j - 1 and j + 1 around sample j of a curve.
Bracket bracket_at(const BoundaryCurve& curve, int j) {
  const auto& ref = curve.reference();
  const int n = static_cast<int>(ref.size());
  const double lo = ref[(j + n - 1) % n].s, hi = ref[(j + 1) % n].s;
  return {&curve, lo, hi <= lo ? hi + 1.0 : hi};
}

// The bracket around the reference sample nearest to z, over every curve.
Bracket bracket_around(const Target& target, const Vec2& z) {
  Bracket best{target.boundary().front().get(), 0.0, 1.0};
  double nearest = std::numeric_limits<double>::infinity();
  for (const auto& curve : target.boundary()) {
    const auto& ref = curve->reference();
    for (int j = 0; j < static_cast<int>(ref.size()); ++j) {
      const double d = (ref[j].point - z).squaredNorm();
      if (d < nearest) {
        nearest = d;
        best = bracket_at(*curve, j);
      }
    }
  }
  return best;
}

// Newton's answer z is kept only if the true derivatives at z show a local minimum of f on the
// boundary: h = 0, the tangential derivative of f zero, the reduced Hessian of the Lagrangian
// finite and >= 0. At a point of infinite curvature (abs(x)^1.2 + abs(y)^1.2 - 1 at x = 0) the
// Newton step shrinks to nothing while the point is not stationary: this is what catches it.
// Rounding z (to ~1e-16 of the problem's scale; tolerance is 1e-11 of it) moves grad f by up
// to H_f times that, which is allowed for (f is sharp near a close evader); where the boundary
// bends so sharply that rounding alone would turn the normal by the whole allowance, nothing is
// certified.
bool is_certified_minimum(const Target& target, const AttackObjective& f, const Vec2& z, double tolerance) {
  const Jet h = target.jet(z);
  const Jet j = f.jet(z);
  const double gh = h.gradient.norm(), gf = j.gradient.norm();
  if (!(gh > 0.0) || !std::isfinite(gh) || !std::isfinite(gf)) return false;
  const Vec2 n = h.gradient / gh, t(-n.y(), n.x());
  const double lambda = j.gradient.dot(n) / gh;
  const double rounding = 1e-5 * tolerance, allowance = 1e-8 * gf;
  const double bend = std::abs(lambda) * (h.hessian * t).norm();  // d(lambda grad h)/ds
  if (!std::isfinite(bend) || rounding * bend > allowance || std::abs(h.value) / gh > tolerance) return false;
  const Mat2 lagrangian = j.hessian - lambda * h.hessian;
  return std::abs(t.dot(j.gradient)) <= allowance + rounding * j.hessian.norm() &&
         t.dot(lagrangian * t) >= -1e-6 * (j.hessian.norm() + bend);
}

// Refines a seed: Newton's method if its answer is certified, otherwise golden section on the
// curve parameter in the bracket (a bracket of the scan around the seed, where f is continuous
// even when the curvature is not; made only when needed); the seed itself if neither improves.
template <class MakeBracket>
Candidate refine(const Target& target, const AttackObjective& f, const Vec2& seed, MakeBracket&& make_bracket,
                 double max_step, double tolerance) {
  const double seed_value = f.value(seed);
  const auto phi = [&f](const Vec2& z) { return f.jet(z); };
  const auto result = boundary_newton(target, phi, seed, max_step, tolerance);
  if (result) {
    const double v = f.value(result->point);
    if (v <= seed_value + tolerance && is_certified_minimum(target, f, result->point, tolerance)) {
      return {result->point, v, result->iterations, Refinement::newton};
    }
  }
  // Golden section finds the minimum of its bracket: the seed too, when it is that minimum
  // already (to rounding). Only a bracket where f is not unimodal leaves it worse.
  const Bracket bracket = make_bracket();
  const auto along = [&](double s) { return f.value(bracket.curve->at(s).point); };
  const Vec2 z = bracket.curve->at(golden_section_minimum(along, bracket.lo, bracket.hi)).point;
  const double v = f.value(z);
  if (v <= seed_value) return {z, v, 0, Refinement::golden};
  return {seed, seed_value, 0, v <= seed_value + tolerance ? Refinement::golden : Refinement::none};
}

// A boundary point in the Apollonius disk whenever B <= 0, however thin the feasible arc: the
// target's point nearest to C (|p - C| = B + R <= R), or, with C inside the target, the
// crossing of the boundary on the segment from C to the evader (both ends in the disk). At
// gamma = 1 the support point in the direction xE - xP, which lies in the evader's half-plane.
Vec2 apollonius_seed(const Target& target, const DominanceContact& contact, const Vec2& evader) {
  if (!contact.centre_inside) return contact.point;
  Vec2 in = contact.point, out = evader;
  for (int k = 0; k < 200; ++k) {
    const Vec2 mid = 0.5 * (in + out);
    if (mid == in || mid == out) break;
    (target.h(mid) <= 0.0 ? in : out) = mid;
  }
  return in;
}

const char* describe(Refinement r) {
  switch (r) {
    case Refinement::newton: return "optimal";
    case Refinement::golden: return "optimal (golden section along the boundary; Newton's answer was not certified)";
    case Refinement::corner: return "optimal (at a corner of the boundary)";
    case Refinement::none: break;
  }
  return "not refined: Newton and golden section did not improve on the best scanned point";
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
  Candidate best;
  const auto consider = [&best](const Candidate& c) {
    if (c.objective < best.objective) best = c;
  };
  // Every feasible (f <= 0) sampled local minimum of f along every curve is refined; corners,
  // where f can have a kink minimum, are candidates as they are.
  double widest_gap = 0.0;  // the longest arc between neighbouring samples
  for (const auto& curve : target.boundary()) {
    const auto& ref = curve->reference();
    const int n = static_cast<int>(ref.size());
    const auto& arc = curve->reference_arc_length();
    for (int i = 0; i < n; ++i) widest_gap = std::max(widest_gap, arc[i + 1] - arc[i]);
    // gamma f: the same minima and sign, without a division. A window of three values slides
    // round the closed curve, so the scan allocates nothing.
    const auto value = [&](int i) { return (ref[i].point - evader).norm() - gamma * (ref[i].point - pursuer).norm(); };
    const double max_step = 2.0 * curve->length() / n;
    const double first = value(0);
    double previous = value(n - 1), current = first;
    for (int i = 0; i < n; ++i) {
      const double next = i + 1 < n ? value(i + 1) : first;
      if (current <= 0.0 && current <= previous && current < next) {
        ++out.local_minima;
        const auto bracket = [&curve, i] { return bracket_at(*curve, i); };
        consider(refine(target, f, ref[i].point, bracket, max_step, tolerance));
      }
      previous = current;
      current = next;
    }
    for (const auto& corner : curve->corners()) {
      const double v = f.value(corner.point);
      if (v <= 0.0) consider({corner.point, v, 0, Refinement::corner});
    }
  }
  // Two minima can be narrower than the scan's spacing. Near the boundary f has a sharp minimum
  // close to the evader's own nearest boundary point. Just inside the barrier (B slightly below
  // 0) the feasible arc can fall between two samples, and the point nearest the Apollonius
  // centre C lies on it. f is Lipschitz along the boundary with constant 1 + 1/gamma, so
  // between two infeasible samples (f > 0) it stays above -(1 + 1/gamma) gap / 2: once the
  // scan has found a lower value, no such arc can hold the minimum and the seed is not needed.
  const double seed_step = 1e-3 * target.size();
  const Projection near = target.project(evader);
  if (!near.inside && f.value(near.point) <= 0.0) {
    const double step = std::max(near.distance, seed_step);
    const auto bracket = [&] { return bracket_around(target, near.point); };
    consider(refine(target, f, near.point, bracket, step, tolerance));
  }
  if (!(best.objective < -(1.0 + 1.0 / gamma) * widest_gap)) {
    const DominanceContact contact = dominance_contact(target, pursuer, evader, gamma);
    if (contact.barrier <= 0.0) {  // B <= 0, computed as barrier() does
      const Vec2 seed = apollonius_seed(target, contact, evader);
      const auto bracket = [&] { return bracket_around(target, seed); };
      consider(refine(target, f, seed, bracket, seed_step, tolerance));
    }
  }
  if (!std::isfinite(best.objective)) {
    out.point = evader;
    out.objective = f.value(evader);
    out.status = "no boundary point is reached by the evader first: the state is not in the attack set";
    return out;
  }

  if (solver == AttackSolver::ipopt) {
    finish_with_ipopt<2>(target, f, best.point, best.objective, scale, tolerance, "the boundary scan and Newton",
                         out);
  } else {
    out.point = best.point;
    out.objective = best.objective;
    out.converged = best.refinement != Refinement::none;
    out.iterations = best.iterations;
    out.status = describe(best.refinement);
  }
  return out;
}

}  // namespace tptdg
