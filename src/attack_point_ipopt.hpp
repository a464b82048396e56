#pragma once
// The attack-point problem solved by Ipopt: min f(z) s.t. h(z) = 0, |z - xE|^2 - gamma^2 |z - xP|^2 <= 0.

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
