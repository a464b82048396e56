#include "game_panel.hpp"

#include "tptdg/dispersal_curve.hpp"
#include "tptdg/format.hpp"

namespace tptdg::figures {
namespace {

using render::Anchor;
using render::ItemOptions;
using render::Scene;

// Pango markup for the paper's symbols.
const char* k_capture_point = "<i>x</i>*(<i>t</i><sub>0</sub>)";
const char* k_attack_point = "<i>x</i><sup>†</sup>(<i>t</i><sub>0</sub>)";
const char* k_projection = "Proj(<i>C</i>(<b><i>x</i></b><sub>0</sub>))";

}  // namespace

std::vector<Vec2> boundary_points(const BoundaryCurve& curve) {
  std::vector<Vec2> out;
  for (const auto& s : curve.reference()) out.push_back(s.point);
  return out;
}

std::string with_minus_signs(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '-') out += "\u2212";
    else out += c;
  }
  return out;
}

const std::vector<std::string>& game_roles() {
  static const std::vector<std::string> roles{
      "target", "barrier", "dispersal", "apollonius", "dominance", "pursuer_path", "evader_path", "pursuer_start",
      "evader_start", "pursuer_final", "evader_final", "capture_point", "projection", "attack_point", "crossing",
      // Team figures (team_panel.hpp).
      "team_pursuer", "team_evader", "lens", "free_lens", "assignment", "team_barrier", "capture_event", "attack_event",
      // 3-D scenes (game3d.hpp).
      "target_surface", "barrier_surface", "apollonius_surface"};
  return roles;
}

std::string describe_strategy(const std::string& name) {
  if (name == "pure-pursuit") return "pure pursuit";
  if (name == "pure-evasion") return "pure evasion";
  if (name.rfind("straight:", 0) == 0) return "straight to (" + with_minus_signs(name.substr(9)) + ")";
  return name;
}

render::Panel game_panel(const GamePlay& g, const render::Style& style, const Layers& layers,
                         const std::string& title) {
  render::Panel panel;
  panel.title = title;
  panel.x_label = "<i>x</i>";
  panel.y_label = "<i>y</i>";
  if (!has(layers, Layer::legend)) panel.legend = render::LegendPosition::none;
  Scene& s = panel.scene;
  const GameSolution& sol = g.solution;

  // With a capture radius the evader's region is the oval |z - xE| <= gamma (|z - xP| - l)
  // (docs/math.md, "Capture radius"), drawn in place of the Apollonius circle.
  const bool oval = sol.capture_radius > 0.0;
  const auto region = [&] { return dominance_oval_points(sol, g.start); };
  if (has(layers, Layer::dominance)) {
    if (oval) s.add_path(region(), true, style.role("dominance"), {"", -20});
    else s.add_circle(sol.apollonius.center, sol.apollonius.radius, style.role("dominance"), {"", -20});
  }
  if (has(layers, Layer::target)) {
    bool first = true;
    for (const auto& curve : g.target->boundary()) {
      s.add_path(boundary_points(*curve), true, style.role("target"), {first ? "Target" : "", 0});
      first = false;
    }
  }
  if (has(layers, Layer::barrier)) {
    bool first = true;
    for (const auto& loop : g.barrier.loops) {
      s.add_path(loop, true, style.role("barrier"), {first ? "Barrier at <i>t</i><sub>0</sub>" : "", 1});
      first = false;
    }
  }
  if (has(layers, Layer::apollonius)) {
    if (oval) s.add_path(region(), true, style.role("apollonius"), {"Dominance oval (capture radius)", 2});
    else s.add_circle(sol.apollonius.center, sol.apollonius.radius, style.role("apollonius"), {"Apollonius circle", 2});
  }
  std::vector<Vec2> pursuer, evader;
  for (const auto& row : g.simulation.trajectory) {
    pursuer.push_back(row.state.pursuer);
    evader.push_back(row.state.evader);
  }
  if (has(layers, Layer::trajectories)) {
    const bool moved = pursuer.size() >= 2;
    if (moved) {
      s.add_path(pursuer, false, style.role("pursuer_path"), {"Pursuer", 3});
      s.add_path(evader, false, style.role("evader_path"), {"Evader", 3});
      s.add_arrow_along(pursuer, 0.5, style.role("pursuer_path"), 0.0, {"", 4});
      s.add_arrow_along(evader, 0.5, style.role("evader_path"), 0.0, {"", 4});
    }
    s.add_marker(g.start.pursuer, style.role("pursuer_start"), {moved ? "Pursuer" : "Pursuer start", 5});
    s.add_marker(g.start.evader, style.role("evader_start"), {moved ? "Evader" : "Evader start", 5});
  }
  if (has(layers, Layer::labels)) {
    // Labels first on the side away from the other player, so they do not sit on the paths; the
    // layout moves one round its point where it would cover a curve.
    const Vec2 d = g.start.evader - g.start.pursuer;
    const bool evader_right = d.x() >= 0.0;
    render::TextShape pursuer_label{g.start.pursuer, "<i>x</i><sub>P</sub>(0)",
                                    {evader_right ? -4.0 : 4.0, 0.0}, evader_right ? Anchor::east : Anchor::west};
    render::TextShape evader_label{g.start.evader, "<i>x</i><sub>E</sub>(0)",
                                   {evader_right ? 4.0 : -4.0, 0.0}, evader_right ? Anchor::west : Anchor::east};
    pursuer_label.avoid_data = evader_label.avoid_data = true;
    s.add_text(std::move(pursuer_label), 6);
    s.add_text(std::move(evader_label), 6);
  }
  if (has(layers, Layer::final_positions) && g.simulation.trajectory.size() >= 2) {
    s.add_marker(g.simulation.final_state.pursuer, style.role("pursuer_final"),
                 {"Pursuer at <i>t</i><sub>f</sub>", 7});
  }
  if (has(layers, Layer::crossing) && g.simulation.t_switch) {
    s.add_marker(state_at(g.simulation, *g.simulation.t_switch).evader, style.role("crossing"),
                 {"Evader at <i>t</i><sub>s</sub> (barrier crossed)", 8});
  }
  if (has(layers, Layer::projection)) {
    s.add_marker(sol.projection.point, style.role("projection"), {k_projection, 9});
  }
  if (sol.game == GameKind::capture && has(layers, Layer::capture_point)) {
    s.add_marker(sol.point, style.role("capture_point"), {k_capture_point, 10});
  }
  if (sol.game == GameKind::attack && has(layers, Layer::attack_point)) {
    s.add_marker(sol.point, style.role("attack_point"), {k_attack_point, 10});
  }
  if (has(layers, Layer::dispersal) && !g.target->is_convex() && !oval) {
    // The curve runs off to infinity: drawn over the rest of the scene, a twentieth beyond it.
    // (With a capture radius there is no Apollonius centre, and no dispersal curve of it.)
    const render::Rect r = s.bounds();
    const Vec2 margin = 0.05 * Vec2(r.width(), r.height());
    bool first = true;
    for (const auto& branch : dispersal_curve(*g.target, g.start.pursuer, g.speeds.gamma(), r.min - margin,
                                              r.max + margin, k_figure_dispersal_points).branches) {
      s.add_path(branch, false, style.role("dispersal"), {first ? "Dispersal curve at <i>t</i><sub>0</sub>" : "", 1});
      first = false;
    }
  }
  return panel;
}

std::string scenario_caption(const GamePlay& g) {
  const GameSolution& s = g.solution;
  std::string out = "<i>v</i><sub>P</sub> = " + format_number(g.speeds.pursuer, 4) + ", <i>v</i><sub>E</sub> = " +
                    format_number(g.speeds.evader, 4) + " (γ = " + format_number(s.gamma, 4) + "); " +
                    "<i>x</i><sub>P</sub>(0) = " + with_minus_signs(format_point(g.start.pursuer, 4)) +
                    ", <i>x</i><sub>E</sub>(0) = " + with_minus_signs(format_point(g.start.evader, 4)) + "; " +
                    (s.capture_radius > 0.0 ? "capture radius <i>l</i> = " + format_number(s.capture_radius, 4) +
                                                  ", <i>B</i><sub><i>l</i></sub>"
                                            : std::string("<i>B</i>")) +
                    "(<b><i>x</i></b><sub>0</sub>) = " + with_minus_signs(format_number(s.barrier, 3)) +
                    " (" + (s.game == GameKind::capture ? "capture" : "attack") + " set); pursuer " +
                    describe_strategy(g.pursuer_strategy) + ", evader " + describe_strategy(g.evader_strategy) + "; " +
                    to_string(g.simulation.outcome) + " at <i>t</i> = " + format_number(g.simulation.t_final, 3);
  if (g.simulation.t_switch) out += ", barrier crossed at <i>t</i><sub>s</sub> = " + format_number(*g.simulation.t_switch, 3);
  return out + ".";
}

}  // namespace tptdg::figures
