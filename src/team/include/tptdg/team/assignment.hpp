#pragma once
/// \file
/// The assignment of disjoint pursuer groups to evaders (docs/math.md, "Assignment"): maximise
/// the evaders stopped, then the smallest barrier of the groups chosen, then (fewest pursuers
/// committed) keep the most pursuers free.

#include <vector>

namespace tptdg::team {

/// A group of pursuers (indices, ascending) that stops an evader: barrier B_S,j > 0.
struct Group {
  int evader = 0;
  std::vector<int> pursuers;
  double barrier = 0.0;
};

/// The best set of disjoint candidate groups, at most one per evader, sorted by evader. Groups of
/// one pursuer only (every candidate a single pursuer): a bipartite maximum matching (Boost.Graph,
/// Edmonds) searched for its bottleneck; otherwise a set-packing integer program (CBC), solved
/// for the count, then for the bottleneck, then for the fewest pursuers. Deterministic: the same
/// candidates in the same order give the same groups (ties are broken by the solvers, which are
/// deterministic, single-threaded and see the candidates in order).
std::vector<Group> assign(int pursuers, int evaders, const std::vector<Group>& candidates);

}  // namespace tptdg::team
