#include "tptdg/team/team_game.hpp"

#include <cmath>
#include <set>

#include "tptdg/error.hpp"
#include "tptdg/format.hpp"
#include "tptdg/game.hpp"
#include "tptdg/limits.hpp"

namespace tptdg::team {
namespace {

void validate_player(const Player& p, const char* side) {
  if (!is_finite(p.position)) throw Error(std::string(side) + " " + p.name + ": position must be finite");
  if (!(std::isfinite(p.speed) && p.speed > 0.0)) {
    throw Error(std::string(side) + " " + p.name + ": speed " + format_shortest(p.speed) + " must be finite and positive");
  }
}

// Calls visit(group) for every subset of {0..n-1} with 1 to k members, in lexicographic order.
template <class Visit>
void for_each_group(int n, int k, std::vector<int>& group, Visit&& visit) {
  const int first = group.empty() ? 0 : group.back() + 1;
  for (int i = first; i < n; ++i) {
    group.push_back(i);
    visit(group);
    if (static_cast<int>(group.size()) < k) for_each_group(n, k, group, visit);
    group.pop_back();
  }
}

long group_count(int n, int k) {
  long total = 0, binomial = 1;
  for (int size = 1; size <= k && size <= n; ++size) {
    binomial = binomial * (n - size + 1) / size;
    total += binomial;
    if (total > k_max_candidate_groups) break;
  }
  return total;
}

}  // namespace

void validate_team_game(const TeamGame& game) {
  if (game.pursuers.empty()) throw Error("no pursuers: give at least one (a 'pursuers' list or --pursuer X,Y)");
  if (game.evaders.empty()) throw Error("no evaders: give at least one (an 'evaders' list or --evader X,Y)");
  limits::check(limits::team_players, static_cast<double>(game.pursuers.size()), "pursuers", "use fewer players");
  limits::check(limits::team_players, static_cast<double>(game.evaders.size()), "evaders", "use fewer players");
  std::vector<const Player*> all;
  for (const Player& p : game.pursuers) validate_player(p, "pursuer"), all.push_back(&p);
  for (const Player& e : game.evaders) validate_player(e, "evader"), all.push_back(&e);
  std::set<std::string> names;
  for (std::size_t a = 0; a < all.size(); ++a) {
    if (!names.insert(all[a]->name).second) throw Error("two players are named " + quote_input(all[a]->name) + ": give each a name of its own");
    for (std::size_t b = 0; b < a; ++b) {
      if (all[a]->position == all[b]->position) {
        throw Error("players " + all[b]->name + " and " + all[a]->name + " start at the same point " +
                    format_shortest_point(all[a]->position) + ": move one of them");
      }
    }
  }
  for (const Player& e : game.evaders) {
    for (const Player& p : game.pursuers) {
      if (!(e.speed < p.speed)) {
        throw Error("evader " + e.name + " (speed " + format_shortest(e.speed) + ") is not slower than pursuer " + p.name +
                    " (speed " + format_shortest(p.speed) + "): a team game needs every evader slower than every pursuer");
      }
    }
  }
}

void validate_team_options(const TeamGame& game, const TeamOptions& options) {
  validate_team_game(game);
  const int np = static_cast<int>(game.pursuers.size()), ne = static_cast<int>(game.evaders.size());
  if (options.max_group < 1) throw Error("--max-group " + std::to_string(options.max_group) + ": use a whole number of at least 1");
  if (group_count(np, std::min(options.max_group, np)) * ne > k_max_candidate_groups) {
    throw Error("--max-group " + std::to_string(options.max_group) + " with " + std::to_string(np) + " pursuers and " +
                std::to_string(ne) + " evaders has too many groups to examine: use a smaller --max-group");
  }
}

TeamGame team_game_of(const Scenario& scenario) {
  TeamGame g;
  for (const PlayerSpec& p : scenario.pursuers) g.pursuers.push_back({p.name, *p.position, *p.speed});
  for (const PlayerSpec& e : scenario.evaders) g.evaders.push_back({e.name, *e.position, *e.speed});
  return g;
}

TeamSolution solve_team(const Target& target, const TeamGame& game, const TeamOptions& options) {
  validate_team_options(game, options);
  const int np = static_cast<int>(game.pursuers.size()), ne = static_cast<int>(game.evaders.size());
  const int k = std::min(options.max_group, np);
  TeamSolution s;
  s.pairwise_barrier.assign(np, std::vector<double>(ne));
  for (int i = 0; i < np; ++i) {
    for (int j = 0; j < ne; ++j) {
      const Player& p = game.pursuers[i];
      const Player& e = game.evaders[j];
      s.pairwise_barrier[i][j] = barrier(target, {p.position, e.position}, e.speed / p.speed);
    }
  }
  std::vector<Group> candidates;
  std::vector<Player> members;
  for (int j = 0; j < ne; ++j) {
    const Player& e = game.evaders[j];
    s.team_barrier.push_back(team_barrier(target, game.pursuers, e).value);
    if (target.project(e.position).inside) s.warnings.push_back("evader " + e.name + " starts inside the target: it has already attacked");
    std::vector<int> group;
    for_each_group(np, k, group, [&](const std::vector<int>& g) {
      if (g.size() == 1) {
        if (s.pairwise_barrier[g[0]][j] > 0.0) candidates.push_back({j, g, s.pairwise_barrier[g[0]][j]});
        return;
      }
      members.clear();
      for (const int i : g) members.push_back(game.pursuers[i]);
      if (const auto b = positive_team_barrier(target, members, e)) candidates.push_back({j, g, b->value});
    });
  }
  s.assignment = assign(np, ne, candidates);
  std::vector<bool> stopped(ne, false);
  for (const Group& g : s.assignment) stopped[g.evader] = true;
  for (int j = 0; j < ne; ++j) {
    if (!stopped[j]) s.free_evaders.push_back(j);
  }
  if (!target.is_convex()) {
    s.warnings.push_back("the target is not convex: team barriers of groups are exact only for a convex target");
  }
  return s;
}

}  // namespace tptdg::team
