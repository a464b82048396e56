#include "team_panel.hpp"

#include <algorithm>

#include "game_panel.hpp"
#include "tptdg/format.hpp"

namespace tptdg::figures {
namespace {

using render::Anchor;

std::string label_if(bool legend, const std::string& label) { return legend ? label : ""; }

// The action a team figure frames: the players' paths, the target and the events. Not the
// lenses: a fast evader's lens against one pursuer far off is many times larger and would squeeze
// the game into a corner, so the plot clips it.
render::Rect action_box(const TeamGamePlay& g) {
  render::Rect box;
  for (const auto& row : g.rows) {
    for (const Vec2& p : row) box.add(p);
  }
  for (const auto& curve : g.target->boundary()) {
    for (const Vec2& p : boundary_points(*curve)) box.add(p);
  }
  for (const team::TeamEvaderResult& e : g.result.evaders) box.add(e.final);
  return box;
}

double grown(const render::Rect& r, double fraction) { return fraction * std::max(r.width(), r.height()); }

}  // namespace

std::string markup_text(const std::string& name) {
  std::string out;
  for (const char c : name) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else out += c;
  }
  return out;
}

std::string team_region_label(const TeamGamePlay& g) {
  return "<i>B</i><sub>all</sub> = 0 for <i>v</i><sub>E</sub> = " + format_number(g.region_speed, 4);
}

TeamMoment team_start(const TeamGamePlay& g) {
  TeamMoment m;
  for (const auto* side : {&g.game.pursuers, &g.game.evaders}) {
    for (const team::Player& p : *side) m.positions.push_back(p.position);
  }
  m.active.assign(g.game.evaders.size(), true);
  for (std::size_t j = 0; j < g.game.evaders.size(); ++j) {
    if (g.result.evaders[j].outcome == team::TeamOutcome::attack && g.result.evaders[j].t == 0.0) m.active[j] = false;
  }
  m.assignment = g.solution.assignment;
  return m;
}

void add_team_moment(render::Scene& s, const TeamGamePlay& g, const TeamMoment& m, const render::Style& style,
                     const Layers& layers, bool legend) {
  const std::size_t np = g.game.pursuers.size(), ne = g.game.evaders.size();
  std::vector<const team::Group*> group_of(ne, nullptr);
  for (const team::Group& group : m.assignment) group_of[group.evader] = &group;
  if (has(layers, Layer::dominance)) {
    for (std::size_t j = 0; j < ne; ++j) {
      if (!m.active[j]) continue;
      const bool free = group_of[j] == nullptr;
      const team::Lens lens = evader_lens(g.game, m.positions, static_cast<int>(j), free ? std::vector<int>{} : group_of[j]->pursuers);
      if (lens.empty()) continue;
      s.add_path(lens_outline(lens), true, style.role(free ? "free_lens" : "lens"),
                 {label_if(legend, free ? k_lens_free : k_lens_group), -20});
    }
  }
  if (has(layers, Layer::assignment)) {
    for (const team::Group& group : m.assignment) {
      if (!m.active[group.evader]) continue;
      for (const int i : group.pursuers) {
        const Vec2 a = m.positions[i], b = m.positions[np + group.evader];
        if (a != b) s.add_path({a, b}, false, style.role("assignment"), {label_if(legend, k_assignment), 2});
      }
    }
  }
  for (std::size_t i = 0; i < np; ++i) {
    s.add_marker(m.positions[i], style.role("team_pursuer"), {label_if(legend, k_team_pursuers), 5});
  }
  for (std::size_t j = 0; j < ne; ++j) {
    if (m.active[j]) s.add_marker(m.positions[np + j], style.role("team_evader"), {label_if(legend, k_team_evaders), 5});
  }
  if (has(layers, Layer::labels)) {
    // Names beside their markers, first to the upper right; the layout moves one round its
    // point where it would cover a curve, a marker or another name.
    for (std::size_t k = 0; k < np + ne; ++k) {
      if (k >= np && !m.active[k - np]) continue;
      const team::Player& p = k < np ? g.game.pursuers[k] : g.game.evaders[k - np];
      render::TextShape name{m.positions[k], markup_text(p.name), {3.0, 3.0}, Anchor::south_west};
      name.avoid_data = true;
      s.add_text(std::move(name), 6);
    }
  }
}

render::Panel team_panel(const TeamGamePlay& g, const render::Style& style, const Layers& layers, const std::string& title,
                         const std::optional<render::Rect>& bounds) {
  render::Panel panel;
  panel.title = title;
  panel.x_label = "<i>x</i>";
  panel.y_label = "<i>y</i>";
  panel.bounds = bounds;
  if (!has(layers, Layer::legend)) panel.legend = render::LegendPosition::none;
  render::Scene& s = panel.scene;
  const std::size_t np = g.game.pursuers.size(), ne = g.game.evaders.size();
  if (has(layers, Layer::target)) {
    bool first = true;
    for (const auto& curve : g.target->boundary()) {
      s.add_path(boundary_points(*curve), true, style.role("target"), {first ? "Target" : "", 0});
      first = false;
    }
  }
  add_team_moment(s, g, team_start(g), style, layers, true);
  const double t_final = g.times.back();
  if (has(layers, Layer::trajectories) && t_final > 0.0) {
    for (std::size_t k = 0; k < np + ne; ++k) {
      const std::vector<Vec2> path = team_path(g, k, 0.0, t_final);
      if (path.size() < 2) continue;
      const render::Look& look = style.role(k < np ? "pursuer_path" : "evader_path");
      s.add_path(path, false, look, {k < np ? k_team_pursuers : k_team_evaders, 3});
      s.add_arrow_along(path, 0.5, look, 0.0, {"", 4});
    }
  }
  if (has(layers, Layer::final_positions) && t_final > 0.0) {
    // A capturing pursuer ends on its capture, which the capture marker shows.
    std::vector<bool> captured(np, false);
    for (const team::TeamEvaderResult& e : g.result.evaders) {
      for (const int i : e.by) captured[i] = true;
    }
    for (std::size_t i = 0; i < np; ++i) {
      if (captured[i] && has(layers, Layer::capture_point)) continue;
      s.add_marker(g.result.pursuers_final[i], style.role("pursuer_final"), {"Pursuers at <i>t</i><sub>f</sub>", 7});
    }
  }
  for (std::size_t j = 0; j < ne; ++j) {
    const team::TeamEvaderResult& e = g.result.evaders[j];
    if (e.outcome == team::TeamOutcome::captured && has(layers, Layer::capture_point)) {
      s.add_marker(e.final, style.role("capture_event"), {k_capture_event, 10});
    }
    if (e.outcome == team::TeamOutcome::attack && has(layers, Layer::attack_point)) {
      s.add_marker(e.final, style.role("attack_event"), {k_attack_event, 10});
    }
  }
  // Unless bounds are given, the plot shows the action and the winning region's closed loops
  // (traced over a box twice the action's size), with a margin.
  const render::Rect action = action_box(g);
  render::Rect view = action;
  if (has(layers, Layer::barrier)) {
    // Over the bounds asked for, grown so the plot's padding to its aspect stays covered.
    const render::Rect box = bounds ? bounds->expanded(grown(*bounds, 0.25)) : action.expanded(grown(action, 0.5));
    const team::WinningRegion region =
        team::team_winning_region(*g.target, g.game.pursuers, g.region_speed, box.min, box.max, k_region_nodes);
    bool first = true;
    for (const team::RegionCurve& c : region.curves) {
      if (c.points.size() < 2) continue;
      s.add_path(c.points, c.closed, style.role("team_barrier"), {first ? team_region_label(g) : "", 1});
      first = false;
      if (!c.closed) continue;
      for (const Vec2& p : c.points) view.add(p);
    }
  }
  if (!bounds) panel.bounds = view.expanded(grown(view, 0.06));
  return panel;
}

namespace {

// The caption's counts when the players are too many to list: speeds as ranges, the groups and the
// outcomes counted.
std::string team_summary(const TeamGamePlay& g) {
  const auto side = [](const std::vector<team::Player>& players, const char* what) {
    double lo = INFINITY, hi = 0.0;
    for (const team::Player& p : players) lo = std::min(lo, p.speed), hi = std::max(hi, p.speed);
    return std::to_string(players.size()) + " " + what + " (speeds " + format_number(lo, 3) +
           (hi > lo ? "–" + format_number(hi, 3) : std::string()) + ")";
  };
  int captured = 0, attacked = 0;
  for (const team::TeamEvaderResult& e : g.result.evaders) {
    captured += e.outcome == team::TeamOutcome::captured;
    attacked += e.outcome == team::TeamOutcome::attack;
  }
  double smallest = INFINITY;
  for (const team::Group& group : g.solution.assignment) smallest = std::min(smallest, group.barrier);
  std::string out = side(g.game.pursuers, "pursuers") + " against " + side(g.game.evaders, "evaders") +
                    "; groups of at most " + std::to_string(g.max_group) + " stop " +
                    std::to_string(g.solution.assignment.size()) + " of " + std::to_string(g.game.evaders.size()) + " evaders";
  if (!g.solution.assignment.empty()) out += " (smallest <i>B</i> = " + with_minus_signs(format_number(smallest, 3)) + ")";
  const int free = static_cast<int>(g.game.evaders.size()) - captured - attacked;
  return out + "; play: " + std::to_string(captured) + " captured, " + std::to_string(attacked) + " reached the target" +
         (free > 0 ? ", " + std::to_string(free) + " still free" : std::string()) + " by <i>t</i> = " +
         format_number(g.result.t_final, 3) + ".";
}

}  // namespace

std::string team_caption(const TeamGamePlay& g) {
  // Every player, group and outcome by name for a small game; counts for a large one.
  if (g.game.pursuers.size() + g.game.evaders.size() > k_caption_players) return team_summary(g);
  const auto names = [&](const std::vector<int>& group) {
    std::string out;
    for (const int i : group) out += (out.empty() ? "" : ", ") + markup_text(g.game.pursuers[i].name);
    return out;
  };
  const auto players = [&](const std::vector<team::Player>& side) {
    std::string list, speeds;
    for (const team::Player& p : side) {
      list += (list.empty() ? "" : ", ") + markup_text(p.name);
      speeds += (speeds.empty() ? "" : ", ") + format_number(p.speed, 4);
    }
    return list + " (speed" + (side.size() == 1 ? " " : "s ") + speeds + ")";
  };
  std::string out = players(g.game.pursuers) + " against " + players(g.game.evaders) + "; groups of at most " +
                    std::to_string(g.max_group) + ": ";
  if (g.solution.assignment.empty()) out += "none stops an evader";
  for (std::size_t k = 0; k < g.solution.assignment.size(); ++k) {
    const team::Group& group = g.solution.assignment[k];
    out += (k > 0 ? ", " : "") + std::string("{") + names(group.pursuers) + "} stop" + (group.pursuers.size() == 1 ? "s " : " ") +
           markup_text(g.game.evaders[group.evader].name) + " (<i>B</i> = " + with_minus_signs(format_number(group.barrier, 3)) + ")";
  }
  out += "; play: ";
  for (std::size_t j = 0; j < g.game.evaders.size(); ++j) {
    const team::TeamEvaderResult& e = g.result.evaders[j];
    out += (j > 0 ? ", " : "") + markup_text(g.game.evaders[j].name) + " " +
           (e.outcome == team::TeamOutcome::captured ? "captured by " + names(e.by)
            : e.outcome == team::TeamOutcome::attack ? std::string("reaches the target")
                                                     : std::string("still free")) +
           " at <i>t</i> = " + format_number(e.t, 3);
  }
  return out + ".";
}

}  // namespace tptdg::figures
