#pragma once
// The attack-point problem solved by Ipopt: min f(z) s.t. h(z) = 0, f(z) <= 0 (the Apollonius
// disk |z - xE| <= gamma |z - xP|), scaled so that every quantity Ipopt sees is of order one.

#include "attack_objective.hpp"
#include "tptdg/attack_point.hpp"
#include "tptdg/target_set.hpp"

namespace tptdg {

template <int D>
struct IpoptOutcomeOf {
  Vec<D> point;
  bool converged = false;
  int iterations = 0;
  std::string status;
};
using IpoptOutcome = IpoptOutcomeOf<2>;

/// Solves from `start` with exact derivatives. Ipopt (with MUMPS) is not thread-safe, so every
/// call is serialised on one process-wide application, which also keeps its set-up warm. In R^D
/// (D variables); instantiated for D = 2 and 3.
template <int D>
IpoptOutcomeOf<D> solve_attack_with_ipopt(const TargetSet<D>& target, const AttackObjectiveOf<D>& f,
                                          const Vec<D>& start);

/// The last step of every attack-point solve: Ipopt from `seed`, the best point of a global scan
/// (with its objective `seed_value`). Ipopt's answer goes into `out` when it converged, lies on
/// the boundary (|h| <= 1e-9 scale) and is no worse than the seed (to `tolerance`); otherwise
/// the seed does, with converged false and why (naming `scan`, what found the seed).
template <int D>
void finish_with_ipopt(const TargetSet<D>& target, const AttackObjectiveOf<D>& f, const Vec<D>& seed,
                       double seed_value, double scale, double tolerance, const char* scan,
                       AttackPointOf<D>& out);

}  // namespace tptdg
