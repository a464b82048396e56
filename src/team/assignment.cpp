#include "tptdg/team/assignment.hpp"

#include <Cbc_C_Interface.h>

#include <algorithm>
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/max_cardinality_matching.hpp>
#include <functional>
#include <memory>
#include <stdexcept>

#include "tptdg/shared_library.hpp"

namespace tptdg::team {
namespace {

// CBC's C interface, opened on first use.
struct Cbc {
  decltype(&Cbc_newModel) new_model;
  decltype(&Cbc_deleteModel) delete_model;
  decltype(&Cbc_setLogLevel) set_log_level;
  decltype(&Cbc_loadProblem) load_problem;
  decltype(&Cbc_setObjSense) set_objective_sense;
  decltype(&Cbc_setInteger) set_integer;
  decltype(&Cbc_setParameter) set_parameter;
  decltype(&Cbc_solve) solve;
  decltype(&Cbc_isProvenOptimal) is_proven_optimal;
  decltype(&Cbc_getColSolution) column_solution;
};

const Cbc& cbc() {
  static const Cbc api = [] {
    static const SharedLibrary library("the team assignment with --max-group 2 or more", TPTDG_SONAME_CBC, "coinor-libcbc3");
    Cbc c{};
    library.bind(c.new_model, "Cbc_newModel");
    library.bind(c.delete_model, "Cbc_deleteModel");
    library.bind(c.set_log_level, "Cbc_setLogLevel");
    library.bind(c.load_problem, "Cbc_loadProblem");
    library.bind(c.set_objective_sense, "Cbc_setObjSense");
    library.bind(c.set_integer, "Cbc_setInteger");
    library.bind(c.set_parameter, "Cbc_setParameter");
    library.bind(c.solve, "Cbc_solve");
    library.bind(c.is_proven_optimal, "Cbc_isProvenOptimal");
    library.bind(c.column_solution, "Cbc_getColSolution");
    return c;
  }();
  return api;
}

// The candidates with a barrier of at least tau that a solver picks: a maximum set of disjoint
// groups, fewest pursuers among those.
using Solver = std::function<std::vector<int>(double tau)>;

std::vector<int> matching(int pursuers, int evaders, const std::vector<Group>& candidates, double tau) {
  using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS>;
  Graph g(pursuers + evaders);
  for (const Group& c : candidates) {
    if (c.barrier >= tau) boost::add_edge(c.pursuers[0], pursuers + c.evader, g);
  }
  std::vector<boost::graph_traits<Graph>::vertex_descriptor> mate(pursuers + evaders);
  // Edmonds' augmenting paths from a plain greedy start: the default's degree-sorted start cost
  // more than the augmentations on these graphs (and it is run a dozen times for the bottleneck).
  boost::matching<Graph, decltype(mate.data()), boost::property_map<Graph, boost::vertex_index_t>::type,
                  boost::edmonds_augmenting_path_finder, boost::greedy_matching, boost::no_matching_verifier>(
      g, mate.data(), boost::get(boost::vertex_index, g));
  std::vector<int> chosen;
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    const Group& c = candidates[k];
    if (c.barrier >= tau && mate[c.pursuers[0]] == static_cast<std::size_t>(pursuers + c.evader)) {
      chosen.push_back(static_cast<int>(k));
      mate[c.pursuers[0]] = boost::graph_traits<Graph>::null_vertex();  // one candidate per pair
    }
  }
  return chosen;
}

// max sum over chosen groups of (W - |S|), W = pursuers + 1 (so the count comes first), subject to
// each pursuer and each evader in at most one chosen group.
std::vector<int> set_packing(int pursuers, int evaders, const std::vector<Group>& candidates, double tau) {
  std::vector<int> columns;
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    if (candidates[k].barrier >= tau) columns.push_back(static_cast<int>(k));
  }
  if (columns.empty()) return {};
  const Cbc& api = cbc();
  const std::unique_ptr<Cbc_Model, void (*)(Cbc_Model*)> model(api.new_model(), api.delete_model);
  api.set_log_level(model.get(), 0);
  const int rows = pursuers + evaders;
  std::vector<int> starts = {0}, index;
  std::vector<double> value, lower(columns.size(), 0.0), upper(columns.size(), 1.0), objective;
  for (const int k : columns) {
    const Group& c = candidates[k];
    for (const int i : c.pursuers) index.push_back(i);
    index.push_back(pursuers + c.evader);
    starts.push_back(static_cast<int>(index.size()));
    objective.push_back(static_cast<double>(pursuers + 1) - static_cast<double>(c.pursuers.size()));
  }
  value.assign(index.size(), 1.0);
  const std::vector<double> row_lower(rows, 0.0), row_upper(rows, 1.0);
  api.load_problem(model.get(), static_cast<int>(columns.size()), rows, starts.data(), index.data(), value.data(),
                  lower.data(), upper.data(), objective.data(), row_lower.data(), row_upper.data());
  api.set_objective_sense(model.get(), -1.0);
  for (int k = 0; k < static_cast<int>(columns.size()); ++k) api.set_integer(model.get(), k);
  api.set_parameter(model.get(), "threads", "1");
  api.solve(model.get());
  if (!api.is_proven_optimal(model.get())) throw std::runtime_error("CBC did not prove the assignment optimal");
  const double* x = api.column_solution(model.get());
  std::vector<int> chosen;
  for (std::size_t k = 0; k < columns.size(); ++k) {
    if (x[k] > 0.5) chosen.push_back(columns[k]);
  }
  return chosen;
}

}  // namespace

std::vector<Group> assign(int pursuers, int evaders, const std::vector<Group>& candidates) {
  const bool singles = std::all_of(candidates.begin(), candidates.end(), [](const Group& c) { return c.pursuers.size() == 1; });
  const Solver solve = [&](double tau) {
    return singles ? matching(pursuers, evaders, candidates, tau) : set_packing(pursuers, evaders, candidates, tau);
  };
  // The count first (every candidate), then the largest threshold keeping that count: the
  // bottleneck is one of the candidates' barriers, found by bisection over them, sorted.
  const std::size_t count = solve(-INFINITY).size();
  std::vector<double> levels;
  for (const Group& c : candidates) levels.push_back(c.barrier);
  std::sort(levels.begin(), levels.end());
  levels.erase(std::unique(levels.begin(), levels.end()), levels.end());
  std::size_t lo = 0, hi = levels.size();  // levels[lo] keeps the count; levels[hi] (if any) does not
  while (count > 0 && hi - lo > 1) {
    const std::size_t mid = lo + (hi - lo) / 2;
    (solve(levels[mid]).size() == count ? lo : hi) = mid;
  }
  std::vector<Group> out;
  if (count == 0) return out;
  for (const int k : solve(levels[lo])) out.push_back(candidates[k]);
  std::sort(out.begin(), out.end(), [](const Group& a, const Group& b) { return a.evader < b.evader; });
  return out;
}

}  // namespace tptdg::team
