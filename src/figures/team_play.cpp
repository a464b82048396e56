#include "team_play.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "tptdg/error.hpp"
#include "tptdg/format.hpp"
#include "tptdg/render/scene.hpp"
#include "tptdg/team/team_game.hpp"

namespace tptdg::figures {

TeamGamePlay play_team(const Scenario& scenario, std::shared_ptr<const Target> target, const TeamFigureOptions& options) {
  scenario.require_complete_team();
  TeamGamePlay g;
  g.target = std::move(target);
  g.game = team::team_game_of(scenario);
  g.max_group = options.max_group;
  g.title = scenario.title;
  team::TeamSimulationOptions sim = team::team_simulation_options_of(scenario);
  sim.team.max_group = options.max_group;
  team::validate_team_simulation(g.game, sim);
  g.evader_strategies = sim.evader_strategies;
  g.dt = sim.simulation.dt;
  g.region_speed = 0.0;
  for (const team::Player& e : g.game.evaders) g.region_speed = std::max(g.region_speed, e.speed);
  if (options.region_speed) g.region_speed = *options.region_speed;
  for (const team::Player& p : g.game.pursuers) {
    if (!(std::isfinite(g.region_speed) && g.region_speed > 0.0 && g.region_speed < p.speed)) {
      throw Error("region speed " + format_shortest(g.region_speed) + ": the winning region is drawn for an evader slower than every pursuer (" +
                  p.name + " has speed " + format_shortest(p.speed) + "); give a positive --region-speed below it");
    }
  }
  g.solution = team::solve_team(*g.target, g.game, sim.team);

  double size = g.target->size();
  render::Rect spread;
  for (const auto* side : {&g.game.pursuers, &g.game.evaders}) {
    for (const team::Player& p : *side) spread.add(p.position);
  }
  size = std::max({size, spread.max.x() - spread.min.x(), spread.max.y() - spread.min.y()});
  const double spacing = k_team_path_spacing * size;
  double last_t = 0.0;
  bool pending = false;  // the latest step was not kept
  std::vector<Vec2> latest;
  g.result = team::simulate_team(*g.target, g.game, sim, [&](const team::TeamStep& s) {
    latest.assign(s.pursuers.begin(), s.pursuers.end());
    latest.insert(latest.end(), s.evaders.begin(), s.evaders.end());
    last_t = s.t;
    bool moved = g.rows.empty();
    for (std::size_t k = 0; k < latest.size() && !moved; ++k) moved = (latest[k] - g.rows.back()[k]).norm() >= spacing;
    pending = !moved;
    if (moved) {
      g.times.push_back(s.t);
      g.rows.push_back(latest);
    }
  });
  if (pending) {
    g.times.push_back(last_t);
    g.rows.push_back(latest);
  }
  return g;
}

std::vector<Vec2> team_positions_at(const TeamGamePlay& g, double t) {
  if (t <= g.times.front()) return g.rows.front();
  if (t >= g.times.back()) return g.rows.back();
  const std::size_t b = static_cast<std::size_t>(std::upper_bound(g.times.begin(), g.times.end(), t) - g.times.begin());
  const double f = (t - g.times[b - 1]) / (g.times[b] - g.times[b - 1]);
  std::vector<Vec2> out(g.rows[b].size());
  for (std::size_t k = 0; k < out.size(); ++k) out[k] = g.rows[b - 1][k] + f * (g.rows[b][k] - g.rows[b - 1][k]);
  return out;
}

std::vector<Vec2> team_path(const TeamGamePlay& g, std::size_t k, double from, double to) {
  std::vector<Vec2> out{team_positions_at(g, from)[k]};
  for (std::size_t r = 0; r < g.times.size() && g.times[r] < to; ++r) {
    if (g.times[r] > from && g.rows[r][k] != out.back()) out.push_back(g.rows[r][k]);
  }
  const Vec2 end = team_positions_at(g, to)[k];
  if (end != out.back()) out.push_back(end);
  return out;
}

team::Lens evader_lens(const team::TeamGame& game, const std::vector<Vec2>& positions, int j,
                       const std::vector<int>& group) {
  const std::size_t np = game.pursuers.size();
  const team::Player evader{game.evaders[j].name, positions[np + j], game.evaders[j].speed};
  std::vector<team::Disk> disks;
  const auto add = [&](std::size_t i) {
    disks.push_back(team::apollonius_disk({game.pursuers[i].name, positions[i], game.pursuers[i].speed}, evader));
  };
  if (group.empty()) {
    for (std::size_t i = 0; i < np; ++i) add(i);
  } else {
    for (const int i : group) add(static_cast<std::size_t>(i));
  }
  return team::Lens(disks);
}

std::vector<Vec2> lens_outline(const team::Lens& lens, double step) {
  // Each arc sampled from end to end; all the samples sorted by their angle about a point inside
  // (the mean of the arcs' ends and midpoints: the lens is convex).
  std::vector<Vec2> points;
  for (const team::LensArc& a : lens.arcs()) {
    const team::Disk& d = lens.disks()[a.disk];
    const int n = std::max(4, static_cast<int>(std::ceil((a.to - a.from) / step)));
    const bool whole = a.to - a.from >= 2.0 * std::numbers::pi;
    for (int k = 0; k < (whole ? n : n + 1); ++k) {
      const double angle = a.from + (a.to - a.from) * k / n;
      points.push_back(d.center + d.radius * Vec2(std::cos(angle), std::sin(angle)));
    }
  }
  Vec2 inner = Vec2::Zero();
  for (const Vec2& p : points) inner += p;
  inner /= static_cast<double>(points.size());
  std::vector<std::pair<double, Vec2>> sorted;
  for (const Vec2& p : points) sorted.emplace_back(std::atan2(p.y() - inner.y(), p.x() - inner.x()), p);
  std::stable_sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Vec2> out;
  for (const auto& [angle, p] : sorted) {
    if (out.empty() || (p - out.back()).norm() > 0.0) out.push_back(p);
  }
  return out;
}

}  // namespace tptdg::figures
