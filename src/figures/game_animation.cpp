#include "game_animation.hpp"

#include <cmath>

#include "game_panel.hpp"
#include "tptdg/error.hpp"
#include "tptdg/limits.hpp"
#include "tptdg/format.hpp"
#include "tptdg/render/cairo_canvas.hpp"

namespace tptdg::figures {
namespace {

using render::Anchor;
using render::Look;

// Game time over which a trail fades from full strength to a faint tail.
constexpr double k_trail_seconds_of_video = 1.5;
constexpr int k_trail_pieces = 12;

std::vector<Vec2> positions_until(const SimulationResult& sim, double t, bool pursuer) {
  std::vector<Vec2> out;
  for (const auto& row : sim.trajectory) {
    if (row.t > t) break;
    out.push_back(pursuer ? row.state.pursuer : row.state.evader);
  }
  const GameState now = state_at(sim, t);
  out.push_back(pursuer ? now.pursuer : now.evader);
  return out;
}

Look faded(Look look, double alpha) {
  if (look.stroke) look.stroke = look.stroke->with_alpha(look.stroke->a * alpha);
  return look;
}

// The trail as pieces of rising opacity: old motion faint, the last stretch solid.
void add_trail(render::Scene& scene, const std::vector<Vec2>& path, const Look& look, std::size_t recent,
               const std::string& legend) {
  if (path.size() < 2) return;
  const std::size_t start_recent = path.size() > recent ? path.size() - recent : 0;
  if (start_recent > 0) {
    scene.add_path({path.begin(), path.begin() + static_cast<long>(start_recent) + 1}, false, faded(look, 0.2), {"", 3});
  }
  const std::size_t span = path.size() - start_recent;
  for (int k = 0; k < k_trail_pieces; ++k) {
    const std::size_t a = start_recent + span * k / k_trail_pieces;
    const std::size_t b = std::min(path.size() - 1, start_recent + span * (k + 1) / k_trail_pieces);
    if (b <= a) continue;
    const double alpha = 0.2 + 0.8 * (k + 1.0) / k_trail_pieces;
    scene.add_path({path.begin() + static_cast<long>(a), path.begin() + static_cast<long>(b) + 1}, false,
                   faded(look, alpha), {k + 1 == k_trail_pieces ? legend : "", 3});
  }
}

}  // namespace

double FrameClock::time_of(int frame) const {
  return frame + 1 >= frames ? t_final : std::min(t_final, frame * game_time_per_frame);
}

FrameClock make_frame_clock(const SimulationResult& simulation, const AnimationTiming& timing) {
  if (!(std::isfinite(timing.fps) && timing.fps > 0.0)) {
    throw Error("--fps " + format_number(timing.fps) + ": the frame rate must be a finite number > 0, e.g. 30");
  }
  if (timing.duration && timing.speed) throw Error("give --duration or --speed, not both");
  if (timing.duration && !(std::isfinite(*timing.duration) && *timing.duration > 0.0)) {
    throw Error("--duration " + format_number(*timing.duration) + ": the video must last a positive time in seconds");
  }
  if (timing.speed && !(std::isfinite(*timing.speed) && *timing.speed > 0.0)) {
    throw Error("--speed " + format_number(*timing.speed) + ": use a positive game time per second of video");
  }
  if (!(simulation.t_final > 0.0)) {
    throw Error(std::string("nothing to animate: the simulation ends at t = 0 (") + to_string(simulation.outcome) +
                (simulation.outcome == Outcome::attack ? ": the evader starts inside the target" : "") +
                "); start the evader outside the target and away from the pursuer");
  }
  FrameClock c;
  c.t_final = simulation.t_final;
  c.fps = timing.fps;
  const double seconds = timing.duration ? *timing.duration : simulation.t_final / timing.speed.value_or(1.0);
  // Checked as doubles before the frame count is cast: --duration 1e9 overflows an int.
  limits::check(limits::animation_seconds, seconds, timing.duration ? "--duration" : "video length (t_final / --speed)",
                "a shorter video: lower --duration or raise --speed");
  const double frames = std::max(2.0, std::ceil(seconds * timing.fps - 1e-9) + 1.0);
  limits::check(limits::animation_frames, frames, "animation frames", "lower --fps or --duration");
  c.frames = static_cast<int>(frames);
  c.game_time_per_frame = simulation.t_final / (c.frames - 1);
  return c;
}

GameAnimation::GameAnimation(std::shared_ptr<const GamePlay> play, render::Style style, FrameClock clock,
                             Layers layers, int width, int height)
    : play_(std::move(play)), style_(std::move(style)), clock_(clock), layers_(layers), width_(width), height_(height) {
  // Steady bounds: everything any frame draws. The barrier curve and the Apollonius circle move
  // with the players, so take them at several times (they are largest early on).
  render::Rect box = game_panel(*play_, style_, layers_).scene.bounds();
  for (int k = 1; k <= 8; ++k) {
    const GameState s = state_at(play_->simulation, clock_.t_final * k / 8.0);
    if (has(layers_, Layer::barrier)) {
      for (const auto& loop : barrier_curve(*play_->target, s.pursuer, play_->speeds.gamma(), 100).loops) {
        for (const Vec2& p : loop) box.add(p);
      }
    }
  }
  const double margin = 0.03 * std::max(box.width(), box.height());
  bounds_ = box.expanded(margin);
  // The layout pads the bounds to the plot's aspect; pin what it shows, so labels anchored at the
  // corners of bounds_ sit at the corners of the plot.
  bounds_ = render::resolve_render(frame_figure(0), style_, {width_, height_, std::nullopt}).first.panels.front().world;
}

render::Figure GameAnimation::frame_figure(int index) const {
  const GamePlay& g = *play_;
  const double t = clock_.time_of(index);
  const bool last = index + 1 >= clock_.frames;
  const GameState now = last ? g.simulation.final_state : state_at(g.simulation, t);
  const double gamma = g.speeds.gamma();

  render::Panel panel;
  panel.bounds = bounds_;
  panel.legend = has(layers_, Layer::legend) ? render::LegendPosition::outside_right : render::LegendPosition::none;
  panel.x_label = "<i>x</i>";
  panel.y_label = "<i>y</i>";
  render::Scene& s = panel.scene;
  const GameSolution sol = solve_game(*g.target, now, g.speeds, {AttackSolver::newton});
  if (has(layers_, Layer::dominance)) s.add_circle(sol.apollonius.center, sol.apollonius.radius, style_.role("dominance"), {"", -20});
  if (has(layers_, Layer::target)) {
    bool first = true;
    for (const auto& curve : g.target->boundary()) {
      std::vector<Vec2> ring;
      for (const auto& r : curve->reference()) ring.push_back(r.point);
      s.add_path(std::move(ring), true, style_.role("target"), {first ? "Target" : "", 0});
      first = false;
    }
  }
  if (has(layers_, Layer::barrier)) {
    bool first = true;
    for (const auto& loop : barrier_curve(*g.target, now.pursuer, gamma, k_frame_barrier_points).loops) {
      s.add_path(loop, true, style_.role("barrier"), {first ? "Barrier now" : "", 1});
      first = false;
    }
  }
  if (has(layers_, Layer::apollonius)) {
    s.add_circle(sol.apollonius.center, sol.apollonius.radius, style_.role("apollonius"), {"Apollonius circle", 2});
  }
  if (has(layers_, Layer::trajectories)) {
    // Simulation steps in the last k_trail_seconds_of_video of video.
    const double dt = g.simulation.trajectory[1].t - g.simulation.trajectory[0].t;
    const auto recent = static_cast<std::size_t>(
        std::max(2.0, k_trail_seconds_of_video * clock_.game_time_per_frame * clock_.fps / dt));
    add_trail(s, positions_until(g.simulation, t, true), style_.role("pursuer_path"), recent, "Pursuer");
    add_trail(s, positions_until(g.simulation, t, false), style_.role("evader_path"), recent, "Evader");
    s.add_marker(g.start.pursuer, style_.role("pursuer_start"), {"", 5});
    s.add_marker(g.start.evader, style_.role("evader_start"), {"", 5});
    s.add_marker(now.pursuer, style_.role("pursuer_final"), {"Pursuer", 6});
    s.add_marker(now.evader, style_.role("evader_final"), {"Evader", 6});
  }
  if (has(layers_, Layer::projection) && !sol.projection.inside) {
    s.add_marker(sol.projection.point, style_.role("projection"), {"Proj(<i>C</i>)", 9});
  }
  if (!last && sol.game == GameKind::capture && has(layers_, Layer::capture_point)) {
    s.add_marker(sol.point, style_.role("capture_point"), {"<i>x</i>* now", 10});
  }
  if (!last && sol.game == GameKind::attack && has(layers_, Layer::attack_point)) {
    s.add_marker(sol.point, style_.role("attack_point"), {"<i>x</i><sup>†</sup> now", 10});
  }
  const auto& ts = g.simulation.t_switch;
  if (has(layers_, Layer::crossing) && ts && t >= *ts) {
    const Vec2 at = state_at(g.simulation, *ts).evader;
    // A flash for the first frames after the crossing, then a marker that stays.
    const double since = (t - *ts) / clock_.game_time_per_frame;
    if (since < 8) {
      Look ring = style_.role("crossing");
      ring.fill.reset();
      ring.marker_size_pt *= 4.0 - 0.3 * since;
      ring.width_pt *= 2.0;
      s.add_marker(at, ring, {"", 11});
    }
    s.add_marker(at, style_.role("crossing"), {"Barrier crossed", 11});
  }
  if (has(layers_, Layer::labels)) {
    std::string status = "<i>t</i> = " + format_number(t, 3) + "   <i>B</i> = " + format_number(sol.barrier, 3) + "   " +
                         (sol.game == GameKind::capture ? "capture game, <i>V</i><sub>c</sub> = "
                                                        : "attack game, <i>V</i><sub>a</sub> = ") +
                         format_number(sol.value, 3);
    if (ts && t >= *ts) status += "   crossed at <i>t</i><sub>s</sub> = " + format_number(*ts, 3);
    s.add_text({{bounds_.min.x(), bounds_.max.y()}, status, {6.0, -6.0}, Anchor::north_west}, 20);
    if (last) {
      const std::string outcome = std::string("<b>") + (g.simulation.outcome == Outcome::capture ? "Captured" :
                                  g.simulation.outcome == Outcome::attack ? "Target reached" : "Time out") +
                                  " at <i>t</i> = " + format_number(g.simulation.t_final, 3) + "</b>";
      s.add_text({{0.5 * (bounds_.min.x() + bounds_.max.x()), bounds_.min.y()}, outcome, {0.0, 8.0}, Anchor::south, 0.0}, 20);
    }
  }
  render::Figure fig;
  fig.panels.push_back(std::move(panel));
  if (has(layers_, Layer::labels)) fig.caption = scenario_caption(g);
  return fig;
}

void GameAnimation::draw(int index, render::Image& out) const {
  out = render::render_image(frame_figure(index), style_, {width_, height_, std::nullopt});
}

}  // namespace tptdg::figures
