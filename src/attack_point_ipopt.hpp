#pragma once
// The attack-point problem solved by Ipopt: min f(z) s.t. h(z) = 0, f(z) <= 0 (the Apollonius
// disk |z - xE| <= gamma |z - xP|), scaled so that every quantity Ipopt sees is of order one.

#include "attack_objective.hpp"
#include "tptdg/target.hpp"

namespace tptdg {

struct IpoptOutcome {
  Vec2 point;
  bool converged = false;
  int iterations = 0;
  std::string status;
};

/// Solves from `start` with exact derivatives. Ipopt (with MUMPS) is not thread-safe, so every
/// call is serialised on one process-wide application, which also keeps its set-up warm.
IpoptOutcome solve_attack_with_ipopt(const Target& target, const AttackObjective& f, const Vec2& start);

}  // namespace tptdg
