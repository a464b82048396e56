#pragma once
// Sample scenes for the renderer tests: the kind of figure the game's figure builders make (a
// target, a barrier, an Apollonius circle with its shaded disk, two trajectories with start
// markers and arrows, special points, labels), built from a style's roles.

#include <cmath>
#include <string>
#include <vector>

#include "tptdg/render/figure.hpp"
#include "tptdg/render/style.hpp"

namespace tptdg::render::samples {

/// The roles the figure builders draw with; every shipped style defines exactly these.
inline const std::vector<std::string> k_roles{
    "target",        "barrier",       "dispersal",     "apollonius",    "dominance",     "pursuer_path",
    "evader_path",   "pursuer_start", "evader_start",  "pursuer_final", "evader_final",
    "capture_point", "projection",    "attack_point",  "crossing",      "team_pursuer",  "team_evader",
    "lens",          "free_lens",     "assignment",    "team_barrier",  "capture_event", "attack_event",
    "target_surface", "barrier_surface", "apollonius_surface"};

inline Style style(const std::string& name) { return find_style(name, k_roles); }

inline std::vector<Vec2> ellipse(const Vec2& c, double a, double b, int n = 200) {
  std::vector<Vec2> pts;
  for (int i = 0; i < n; ++i) {
    const double t = 2.0 * M_PI * i / n;
    pts.emplace_back(c.x() + a * std::cos(t), c.y() + b * std::sin(t));
  }
  return pts;
}

/// A game-like panel. `variant` moves the Apollonius circle; `labels` false drops every legend
/// label (same geometry, no legend).
inline Panel game_panel(const Style& s, int variant = 0, bool labels = true) {
  auto L = [&](const char* text) { return labels ? std::string(text) : std::string(); };
  Panel p;
  Scene& sc = p.scene;
  sc.add_path(ellipse(Vec2(0, 0), 1.2, 0.8), true, s.role("target"), {L("Target"), 1});
  std::vector<Vec2> barrier;
  for (int i = 0; i <= 100; ++i) {
    const double x = -3.0 + 6.0 * i / 100;
    barrier.emplace_back(x, 1.5 + 0.25 * x * x);
  }
  sc.add_path(barrier, false, s.role("barrier"), {L("Barrier"), 1});
  const Vec2 c(variant == 0 ? -1.0 : 1.5, 2.6);
  sc.add_circle(c, 0.9, s.role("dominance"), {"", 0});
  sc.add_circle(c, 0.9, s.role("apollonius"), {L("Apollonius circle"), 1});
  std::vector<Vec2> pp, ep;
  for (int i = 0; i <= 50; ++i) {
    const double t = i / 50.0;
    pp.emplace_back(2.5 - 2.0 * t, 4.0 - 2.3 * t + 0.3 * std::sin(3 * t));
    ep.emplace_back(-2.5 + 1.7 * t, 4.2 - 1.6 * t);
  }
  sc.add_path(pp, false, s.role("pursuer_path"), {L("Pursuer"), 2});
  sc.add_arrow_along(pp, 0.5, s.role("pursuer_path"), 0.0, {"", 2});
  sc.add_marker(pp.front(), s.role("pursuer_start"), {L("Pursuer"), 3});
  sc.add_path(ep, false, s.role("evader_path"), {L("Evader"), 2});
  sc.add_arrow_along(ep, 0.5, s.role("evader_path"), 0.0, {"", 2});
  sc.add_marker(ep.front(), s.role("evader_start"), {L("Evader"), 3});
  sc.add_marker(pp.back(), s.role("capture_point"), {L("Capture point"), 4});
  sc.add_marker(Vec2(0.4, 0.77), s.role("projection"), {L("Projection"), 4});
  sc.add_marker(Vec2(-0.6, 0.69), s.role("attack_point"), {L("Attack point"), 4});
  sc.add_marker(Vec2(-1.9, 2.4), s.role("crossing"), {L("Crossing"), 4});
  sc.add_text({Vec2(2.5, 4.0), "<i>x</i><sub>P</sub>(0)", Vec2(4, 0), Anchor::west}, 5);
  sc.add_text({Vec2(-2.5, 4.2), "<i>x</i><sub>E</sub>(0)", Vec2(-4, 0), Anchor::east}, 5);
  p.x_label = "<i>x</i>";
  p.y_label = "<i>y</i>";
  p.title = variant == 0 ? "(a) Optimal play" : "(b) Suboptimal pursuer";
  return p;
}

/// One game panel with a caption.
inline Figure one_panel(const Style& s) {
  Figure f;
  f.panels.push_back(game_panel(s, 0));
  f.caption = "Fig. 1. Optimal play from <i>x</i><sub>P</sub>(0) and <i>x</i><sub>E</sub>(0).";
  return f;
}

/// Two game panels side by side, one shared legend, a caption long enough to wrap.
inline Figure two_panels(const Style& s) {
  Figure f;
  f.panels.push_back(game_panel(s, 0));
  f.panels.push_back(game_panel(s, 1));
  f.shared_legend = true;
  f.caption =
      "Fig. 2. (a) Optimal play and (b) a suboptimal pursuer: the evader starts at "
      "<i>x</i><sub>E</sub>(0), the pursuer at <i>x</i><sub>P</sub>(0); squares mark the capture "
      "point, its projection on the target and the attack point.";
  return f;
}

}  // namespace tptdg::render::samples
