#pragma once
/// \file
/// The optimal attack point x+ (docs/math.md, "Attack game of degree"): the global minimiser of
///   f(z) = -|z - xP| + |z - xE| / gamma   subject to   h(z) = 0,  |z - xE| <= gamma |z - xP|.

#include <string>

#include "tptdg/target.hpp"
#include "tptdg/target_set.hpp"

namespace tptdg {

/// Which local solver refines the minimiser found by the boundary scan.
enum class AttackSolver {
  ipopt,   ///< Ipopt (interior point, exact Hessian): the solver of record; ~ms per call
  newton,  ///< Newton's method on the optimality system on the boundary; ~us per call
};

/// Parses "ipopt" or "newton" (also "fast"); throws tptdg::Error naming the choices otherwise.
AttackSolver parse_attack_solver(const std::string& name);
/// "ipopt" or "newton".
const char* to_string(AttackSolver solver);

/// The attack point and how it was found.
template <int D>
struct AttackPointOf {
  Vec<D> point;               ///< x+
  double objective = 0.0;     ///< f(x+), <= 0
  AttackSolver solver = AttackSolver::ipopt;
  bool converged = false;     ///< the local solver met its tolerance at a feasible point
  int local_minima = 0;       ///< local minima of f seen in the boundary scan (each refined)
  int iterations = 0;         ///< iterations of the local solver on the winning seed
  std::string status;         ///< "optimal", or what went wrong
};
using AttackPoint = AttackPointOf<2>;

/// Solves for x+ globally: scans every boundary curve (plus corners, the evader's nearest boundary
/// point and, near the barrier, the target's point nearest the Apollonius centre), refines every
/// sampled local minimum of f with Newton's method (its answer certified by first- and
/// second-order conditions, else golden section along the curve), and, for AttackSolver::ipopt,
/// solves again with Ipopt from the best scan point and returns Ipopt's answer (or, when Ipopt
/// fails or ends worse or off the boundary, the scan's best, with converged false and why). Needs a state in
/// the attack set (some boundary point with f <= 0); otherwise status says so and converged is
/// false. Ipopt calls are serialised internally (Ipopt is not thread-safe); the newton solver is
/// safe to call from several threads.
AttackPoint solve_attack_point(const Target& target, const Vec2& pursuer, const Vec2& evader,
                               double gamma, AttackSolver solver);

/// In 3-D: scans the surface (the support points of a fine sphere of normals, the target being
/// convex and smooth), refines every low local minimum of f on that scan's mesh and returns the
/// best that lies on the boundary and beats its start (or the scan's best, with converged false
/// and why). AttackSolver::ipopt refines with Ipopt; AttackSolver::newton with Newton's method on
/// the optimality system (certified by the second-order condition on the tangent plane, about
/// 30 times faster: the simulation's per-step solves), Ipopt where Newton's answer is not
/// certified (`solver` then says ipopt). Not thread-safe when Ipopt runs (serialised).
AttackPointOf<3> solve_attack_point(const TargetSet<3>& target, const Vec3& pursuer, const Vec3& evader,
                                    double gamma, AttackSolver solver);

/// Points per boundary curve in the scan that seeds the local solvers.
inline constexpr int k_attack_scan_points = 512;

}  // namespace tptdg
