#include "tptdg/team/team_simulate.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "tptdg/error.hpp"
#include "tptdg/format.hpp"
#include "tptdg/game.hpp"
#include "tptdg/parse.hpp"

namespace tptdg::team {
namespace {

struct EvaderPlan {
  bool straight = false;       // a fixed aim (straight:X,Y, or optimal once it found L ∩ Omega)
  bool optimal = true;
  Vec2 aim = Vec2::Zero();
};

std::vector<EvaderPlan> plans_of(const TeamSimulationOptions& o, std::size_t evaders) {
  if (!o.evader_strategies.empty() && o.evader_strategies.size() != evaders) {
    throw Error("evader strategies: " + std::to_string(o.evader_strategies.size()) + " given for " + std::to_string(evaders) +
                " evaders; give one per evader");
  }
  std::vector<EvaderPlan> plans(evaders);
  for (std::size_t j = 0; j < o.evader_strategies.size(); ++j) {
    const std::string& s = o.evader_strategies[j];
    if (s == "optimal") continue;
    if (s.rfind("straight:", 0) != 0) {
      throw Error("evader strategy " + quote_input(s) + ": a team evader plays optimal or straight:X,Y");
    }
    plans[j] = {true, false, parse_point_argument(s.substr(9), "evader strategy straight:")};
  }
  return plans;
}

// The assignment over the evaders still in the game, in the game's indices.
std::vector<Group> assignment_now(const Target& target, const TeamGame& game, const std::vector<Vec2>& p,
                                  const std::vector<Vec2>& e, const std::vector<bool>& active, const TeamOptions& options) {
  TeamGame now;
  std::vector<int> index;
  for (std::size_t i = 0; i < p.size(); ++i) now.pursuers.push_back({game.pursuers[i].name, p[i], game.pursuers[i].speed});
  for (std::size_t j = 0; j < e.size(); ++j) {
    if (!active[j]) continue;
    now.evaders.push_back({game.evaders[j].name, e[j], game.evaders[j].speed});
    index.push_back(static_cast<int>(j));
  }
  if (now.evaders.empty()) return {};
  std::vector<Group> groups = solve_team(target, now, options).assignment;
  for (Group& g : groups) g.evader = index[g.evader];
  return groups;
}

// The first time in [0, dt] at which |r + s v| <= radius (r the relative position, v the
// relative velocity), if any.
std::optional<double> first_contact(const Vec2& r, const Vec2& v, double radius, double dt) {
  const double a = v.squaredNorm(), b = r.dot(v), c = r.squaredNorm() - radius * radius;
  if (c <= 0.0) return 0.0;
  if (a == 0.0 || b >= 0.0) return std::nullopt;
  const double disc = b * b - a * c;
  if (disc < 0.0) return std::nullopt;
  const double s = c / (-b + std::sqrt(disc));  // the smaller root, without cancellation
  return s <= dt ? std::optional<double>(s) : std::nullopt;
}

// The first fraction in (0, 1] of the segment from a to b inside the target, if b is inside.
std::optional<double> arrival(const Target& target, const Vec2& a, const Vec2& b) {
  if (target.h(b) > 0.0) return std::nullopt;
  double lo = 0.0, hi = 1.0;
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (lo + hi);
    (target.h(a + mid * (b - a)) <= 0.0 ? hi : lo) = mid;
  }
  return hi;
}

}  // namespace

Reassign parse_reassign(const std::string& name) {
  if (name == "events") return Reassign::events;
  if (name == "never") return Reassign::never;
  throw Error("--reassign " + quote_input(name) + ": use events or never");
}

const char* to_string(TeamOutcome o) {
  switch (o) {
    case TeamOutcome::captured: return "captured";
    case TeamOutcome::attack: return "attack";
    case TeamOutcome::timeout: break;
  }
  return "timeout";
}

TeamSimulationOptions team_simulation_options_of(const Scenario& scenario) {
  TeamSimulationOptions o;
  o.simulation = scenario.simulation;
  for (const PlayerSpec& p : scenario.pursuers) {
    if (p.strategy != "optimal") {
      throw Error("pursuer " + p.name + ": strategy " + quote_input(p.strategy) +
                  ": team pursuers play parallel navigation in their group; leave it optimal");
    }
  }
  for (const PlayerSpec& e : scenario.evaders) o.evader_strategies.push_back(e.strategy);
  return o;
}

void validate_team_simulation(const TeamGame& game, const TeamSimulationOptions& options) {
  validate_team_options(game, options.team);
  validate(options.simulation);
  plans_of(options, game.evaders.size());
}

TeamPlay simulate_team(const Target& target, const TeamGame& game, const TeamSimulationOptions& options,
                       const std::function<void(const TeamStep&)>& on_step) {
  validate_team_simulation(game, options);
  std::vector<EvaderPlan> plans = plans_of(options, game.evaders.size());
  const std::size_t np = game.pursuers.size(), ne = game.evaders.size();
  std::vector<Vec2> p, e;
  for (const Player& x : game.pursuers) p.push_back(x.position);
  for (const Player& x : game.evaders) e.push_back(x.position);
  TeamPlay play;
  double smallest = INFINITY;
  for (const Vec2& a : p) {
    for (const Vec2& b : e) smallest = std::min(smallest, (a - b).norm());
  }
  play.capture_radius = options.simulation.capture_radius.value_or(1e-3 * smallest);
  play.evaders.resize(ne);
  std::vector<bool> active(ne, true);
  for (std::size_t j = 0; j < ne; ++j) {
    if (target.h(e[j]) <= 0.0) {  // already in: an attack at t = 0
      active[j] = false;
      play.evaders[j] = {TeamOutcome::attack, 0.0, {}, e[j]};
    }
  }
  std::vector<Group> assignment = assignment_now(target, game, p, e, active, options.team);
  play.initial_assignment = assignment;
  const double dt = options.simulation.dt;
  double t = 0.0;
  std::vector<Vec2> ue(ne, Vec2::Zero()), vp(np, Vec2::Zero());
  for (long step = 0;; ++step) {
    if (on_step) on_step({t, p, e, active, assignment});
    if (std::none_of(active.begin(), active.end(), [](bool a) { return a; }) || t >= options.simulation.t_max) break;
    // Evaders' headings.
    for (std::size_t j = 0; j < ne; ++j) {
      if (!active[j]) continue;
      const Player now{game.evaders[j].name, e[j], game.evaders[j].speed};
      EvaderPlan& plan = plans[j];
      if (plan.optimal && !plan.straight) {
        std::vector<Player> pursuers;
        for (std::size_t i = 0; i < np; ++i) pursuers.push_back({game.pursuers[i].name, p[i], game.pursuers[i].speed});
        const TeamBarrier all = team_barrier(target, pursuers, now);
        if (all.value <= 0.0) {
          plan.straight = true;  // L ∩ Omega is not empty: run to its deepest point, and keep to it
          plan.aim = all.point;
        } else {
          std::size_t threat = 0;
          double strongest = -INFINITY;
          for (std::size_t i = 0; i < np; ++i) {
            const double b = barrier(target, {p[i], e[j]}, now.speed / game.pursuers[i].speed);
            if (b > strongest) strongest = b, threat = i;
          }
          SolveOptions fast{AttackSolver::newton, false};
          ue[j] = solve_game(target, {p[threat], e[j]}, {game.pursuers[threat].speed, now.speed}, fast).u_evader;
        }
      }
      if (plan.straight) ue[j] = unit_or_zero(plan.aim - e[j]);
    }
    // Pursuers: parallel navigation in a group, pure pursuit of the nearest evader when free.
    std::vector<int> target_of(np, -1);
    for (const Group& g : assignment) {
      for (const int i : g.pursuers) target_of[i] = g.evader;
    }
    for (std::size_t i = 0; i < np; ++i) {
      const double speed = game.pursuers[i].speed;
      vp[i] = Vec2::Zero();
      if (target_of[i] >= 0 && active[target_of[i]]) {
        const int j = target_of[i];
        const Vec2 los = unit_or_zero(e[j] - p[i]);
        const Vec2 ve = game.evaders[j].speed * ue[j];
        const Vec2 across = ve - ve.dot(los) * los;
        vp[i] = across + std::sqrt(std::max(0.0, speed * speed - across.squaredNorm())) * los;
        continue;
      }
      double nearest = INFINITY;
      for (std::size_t j = 0; j < ne; ++j) {
        if (active[j] && (e[j] - p[i]).norm() < nearest) {
          nearest = (e[j] - p[i]).norm();
          vp[i] = speed * unit_or_zero(e[j] - p[i]);
        }
      }
    }
    // Events within the step: the first capture (by any pursuer) or arrival of each evader.
    bool captured = false;
    for (std::size_t j = 0; j < ne; ++j) {
      if (!active[j]) continue;
      const Vec2 ve = game.evaders[j].speed * ue[j];
      double first = INFINITY;
      int by = -1;
      for (std::size_t i = 0; i < np; ++i) {
        if (const auto s = first_contact(e[j] - p[i], ve - vp[i], play.capture_radius, dt); s && *s < first) {
          first = *s;
          by = static_cast<int>(i);
        }
      }
      const auto arrive = arrival(target, e[j], e[j] + dt * ve);
      if (arrive && *arrive * dt <= first) {
        active[j] = false;
        play.evaders[j] = {TeamOutcome::attack, t + *arrive * dt, {}, e[j] + *arrive * dt * ve};
      } else if (by >= 0) {
        active[j] = false;
        captured = true;
        play.evaders[j] = {TeamOutcome::captured, t + first, {by}, e[j] + first * ve};
      }
    }
    for (std::size_t i = 0; i < np; ++i) p[i] += dt * vp[i];
    for (std::size_t j = 0; j < ne; ++j) e[j] = active[j] ? Vec2(e[j] + dt * game.evaders[j].speed * ue[j]) : play.evaders[j].final;
    t = static_cast<double>(step + 1) * dt;
    if (captured && options.reassign == Reassign::events) assignment = assignment_now(target, game, p, e, active, options.team);
  }
  for (std::size_t j = 0; j < ne; ++j) {
    if (active[j]) play.evaders[j] = {TeamOutcome::timeout, t, {}, e[j]};
  }
  play.pursuers_final = p;
  play.t_final = t;
  return play;
}

}  // namespace tptdg::team
