#include "game_animation.hpp"

#include <cmath>

#include "game_panel.hpp"
#include "tptdg/error.hpp"
#include "tptdg/limits.hpp"
#include "tptdg/format.hpp"
#include "tptdg/render/cairo_canvas.hpp"
#include "tptdg/render/polyline.hpp"
#include "tptdg/render/legible_text.hpp"

namespace tptdg::figures {
namespace {

using render::Anchor;
using render::Look;

// Pieces of a trail's recent stretch, each more solid than the last.
constexpr int k_trail_pieces = 12;
// Room above the plotted action for the status line and below it for the outcome, in font
// heights of the page font plus their offsets from the plot's edge.
constexpr double k_text_room_fonts = 2.7;
constexpr double k_text_room_pt = 10.0;

// Legend labels; the legend is the same on every frame (GameAnimation::legend_rows_).
const char* const k_target = "Target";
const char* const k_barrier = "Barrier now";
const char* const k_apollonius = "Apollonius circle";
const char* const k_oval = "Dominance oval";
const char* const k_pursuer = "Pursuer";
const char* const k_evader = "Evader";
const char* const k_projection = "Proj(<i>C</i>)";
const char* const k_capture_point = "<i>x</i>* now";
const char* const k_attack_point = "<i>x</i><sup>†</sup> now";
const char* const k_crossed = "Barrier crossed";

// One player's path over the times [from, to]: the samples inside, and the interpolated
// positions at both ends.
std::vector<Vec2> path_between(const SimulationResult& sim, double from, double to, bool pursuer) {
  const auto position = [&](const GameState& s) { return pursuer ? s.pursuer : s.evader; };
  std::vector<Vec2> out{position(state_at(sim, from))};
  for (const auto& row : sim.trajectory) {
    if (row.t >= to) break;
    if (row.t > from) out.push_back(position(row.state));
  }
  out.push_back(position(state_at(sim, to)));
  return out;
}

Look faded(Look look, double alpha) {
  if (look.stroke) look.stroke = look.stroke->with_alpha(look.stroke->a * alpha);
  return look;
}

}  // namespace

void add_trail(render::Scene& scene, const std::function<std::vector<Vec2>(double, double)>& path_between, double t,
               double recent, const Look& look) {
  if (!(t > 0.0)) return;
  // A player standing still over a piece (an evader that left the game) has a path of one point.
  const auto add = [&](std::vector<Vec2> path, double alpha) {
    if (path.size() >= 2) scene.add_path(std::move(path), false, faded(look, alpha), {"", 3});
  };
  const double start_recent = std::max(0.0, t - recent);
  if (start_recent > 0.0) add(path_between(0.0, start_recent), 0.2);
  for (int k = 0; k < k_trail_pieces; ++k) {
    const double a = start_recent + (t - start_recent) * k / k_trail_pieces;
    const double b = start_recent + (t - start_recent) * (k + 1) / k_trail_pieces;
    add(path_between(a, b), 0.2 + 0.8 * (k + 1.0) / k_trail_pieces);
  }
}

render::Rect framed_bounds(const render::Rect& action, const render::Style& style,
                           const std::function<double(const render::Rect&)>& scale_at) {
  // The plot's scale (pt per world unit) is known only after a layout, and the room changes it
  // a little: a few passes settle it.
  const double extent = std::max(action.width(), action.height());
  const double margin = 0.03 * extent;
  const double room_pt = k_text_room_fonts * style.page.font_size_pt + k_text_room_pt;
  render::Rect bounds = action.expanded(margin);
  for (int pass = 0; pass < 4; ++pass) {
    // A plot shorter than twice the texts' room has no fixed point (more room, smaller scale,
    // more room: a paper-style frame with its legend below grew to 500 units for a game of 10):
    // the room stops at half the action's extent, and the texts may then overlap the play.
    const double room = std::min(room_pt / scale_at(bounds), 0.5 * extent);
    bounds = render::Rect::from_corners(action.min - Vec2(margin, margin + room), action.max + Vec2(margin, margin + room));
  }
  return bounds;
}

double FrameClock::time_of(int frame) const {
  return frame + 1 >= frames ? t_final : std::min(t_final, frame * game_time_per_frame);
}

FrameClock make_frame_clock(const SimulationResult& simulation, const AnimationTiming& timing) {
  return make_frame_clock(simulation.t_final, timing,
                          std::string("nothing to animate: the simulation ends at t = 0 (") + to_string(simulation.outcome) +
                              (simulation.outcome == Outcome::attack ? ": the evader starts inside the target" : "") +
                              "); start the evader outside the target and away from the pursuer");
}

FrameClock make_frame_clock(double t_final, const AnimationTiming& timing, const std::string& nothing_to_animate) {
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
  if (!(t_final > 0.0)) throw Error(nothing_to_animate);
  FrameClock c;
  c.t_final = t_final;
  c.fps = timing.fps;
  const double seconds = timing.duration ? *timing.duration : t_final / timing.speed.value_or(1.0);
  // Checked as doubles before the frame count is cast: --duration 1e9 overflows an int.
  limits::check(limits::animation_seconds, seconds, timing.duration ? "--duration" : "video length (t_final / --speed)",
                "a shorter video: lower --duration or raise --speed");
  const double frames = std::max(2.0, std::ceil(seconds * timing.fps - 1e-9) + 1.0);
  limits::check(limits::animation_frames, frames, "animation frames", "lower --fps or --duration");
  c.frames = static_cast<int>(frames);
  c.game_time_per_frame = t_final / (c.frames - 1);
  return c;
}

GameAnimation::GameAnimation(std::shared_ptr<const GamePlay> play, render::Style style, FrameClock clock,
                             Layers layers, int width, int height, std::optional<render::Rect> bounds,
                             bool caption)
    : play_(std::move(play)), style_(std::move(style)), clock_(clock), layers_(layers), width_(width), height_(height),
      caption_(caption), frames_(style_, {width_, height_, std::nullopt}) {
  for (const auto& curve : play_->target->boundary()) target_points_.push_back(boundary_points(*curve));
  legend_rows_ = legend_rows();
  if (bounds) {
    bounds_ = *bounds;
  } else {
    // Steady bounds framed on the action, with room for the status line above it and the outcome
    // below it.
    bounds_ = framed_bounds(action_box(), style_, [&](const render::Rect& b) {
      bounds_ = b;
      return layout(frame_figure(0)).panels.front().scale;
    });
  }
  // The layout pads the bounds to the plot's aspect; pin what it shows, so labels anchored at the
  // corners of bounds_ sit at the corners of the plot.
  const auto [pinned, size] = render::resolve_render(frame_figure(0), style_, {width_, height_, std::nullopt});
  bounds_ = pinned.panels.front().world;
  const double px_per_world = pinned.panels.front().scale * size.px_per_pt;
  for (auto& points : target_points_) points = render::thin_polyline(points, k_frame_thinning_px / px_per_world);
}

render::FigureLayout GameAnimation::layout(const render::Figure& figure) const {
  return render::resolve_render(figure, style_, {width_, height_, std::nullopt}).first;
}

render::Rect GameAnimation::action_box() const {
  // The players' paths, the target, the terminal point foreseen at the start, and the barrier
  // curve, which moves with the pursuer (largest early on), at several times. Not the Apollonius
  // circle: near gamma = 1 it is huge and would squeeze the game into a corner; frames clip it.
  const GamePlay& g = *play_;
  render::Rect box;
  for (const auto& row : g.simulation.trajectory) {
    box.add(row.state.pursuer);
    box.add(row.state.evader);
  }
  if (has(layers_, Layer::target)) {
    for (const auto& curve : g.target->boundary()) {
      for (const auto& r : curve->reference()) box.add(r.point);
    }
  }
  if (has(layers_, Layer::capture_point) || has(layers_, Layer::attack_point)) box.add(g.solution.point);
  if (has(layers_, Layer::barrier)) {
    for (int k = 0; k <= 8; ++k) {
      const GameState s = state_at(g.simulation, clock_.t_final * k / 8.0);
      const double l = g.solution.capture_radius;
      for (const auto& loop : barrier_curve(*g.target, s.pursuer, g.speeds.gamma(), 100, l).loops) {
        for (const Vec2& p : loop) box.add(p);
      }
    }
  }
  return box;
}

std::vector<render::LegendEntry> GameAnimation::legend_rows() const {
  // Every row that any frame draws, in a fixed order, each with the samples of its fullest
  // frame (a player's trail and its marker): what the legend shows on every frame.
  const GamePlay& g = *play_;
  bool projection = false, capture_point = false, attack_point = false;
  for (int i = 0; i < clock_.frames; ++i) {
    const bool last = i + 1 >= clock_.frames;
    const GameState now = last ? g.simulation.final_state : state_at(g.simulation, clock_.time_of(i));
    const GameSolution sol = solve_game(*g.target, now, g.speeds, later_solve_options(g, now));
    projection |= !sol.projection.inside;
    capture_point |= !last && sol.game == GameKind::capture;
    attack_point |= !last && sol.game == GameKind::attack;
  }
  render::Scene rows;
  const std::vector<Vec2> line{{0.0, 0.0}, {1.0, 0.0}};
  const Vec2 at{0.0, 0.0};
  if (has(layers_, Layer::target)) rows.add_path(line, false, style_.role("target"), {k_target});
  if (has(layers_, Layer::barrier)) rows.add_path(line, false, style_.role("barrier"), {k_barrier});
  if (has(layers_, Layer::apollonius)) {
    rows.add_circle(at, 1.0, style_.role("apollonius"), {g.solution.capture_radius > 0.0 ? k_oval : k_apollonius});
  }
  if (has(layers_, Layer::trajectories)) {
    rows.add_path(line, false, style_.role("pursuer_path"), {k_pursuer});
    rows.add_marker(at, style_.role("pursuer_final"), {k_pursuer});
    rows.add_path(line, false, style_.role("evader_path"), {k_evader});
    rows.add_marker(at, style_.role("evader_final"), {k_evader});
  }
  if (has(layers_, Layer::projection) && projection) rows.add_marker(at, style_.role("projection"), {k_projection});
  if (has(layers_, Layer::capture_point) && capture_point) {
    rows.add_marker(at, style_.role("capture_point"), {k_capture_point});
  }
  if (has(layers_, Layer::attack_point) && attack_point) {
    rows.add_marker(at, style_.role("attack_point"), {k_attack_point});
  }
  if (has(layers_, Layer::crossing) && g.simulation.t_switch) {
    rows.add_marker(at, style_.role("crossing"), {k_crossed});
  }
  return rows.legend_entries();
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
  panel.legend_rows = legend_rows_;
  panel.x_label = "<i>x</i>";
  panel.y_label = "<i>y</i>";
  render::Scene& s = panel.scene;
  const GameSolution sol = solve_game(*g.target, now, g.speeds, later_solve_options(g, now));
  const bool oval = sol.capture_radius > 0.0;  // docs/math.md, "Capture radius"
  if (has(layers_, Layer::dominance)) {
    if (oval) s.add_path(dominance_oval_points(sol, now), true, style_.role("dominance"), {"", -20});
    else s.add_circle(sol.apollonius.center, sol.apollonius.radius, style_.role("dominance"), {"", -20});
  }
  if (has(layers_, Layer::target)) {
    for (const auto& points : target_points_) s.add_path(points, true, style_.role("target"), {"", 0, true});
  }
  if (has(layers_, Layer::barrier)) {
    const double l = g.solution.capture_radius;
    for (const auto& loop : barrier_curve(*g.target, now.pursuer, gamma, k_frame_barrier_points, l, barrier_warm_).loops) {
      s.add_path(loop, true, style_.role("barrier"), {"", 1});
    }
  }
  if (has(layers_, Layer::apollonius)) {
    if (oval) s.add_path(dominance_oval_points(sol, now), true, style_.role("apollonius"), {"", 2});
    else s.add_circle(sol.apollonius.center, sol.apollonius.radius, style_.role("apollonius"), {"", 2});
  }
  if (has(layers_, Layer::trajectories)) {
    // The game time shown in the last k_trail_seconds_of_video of video.
    const double recent = k_trail_seconds_of_video * clock_.game_time_per_frame * clock_.fps;
    for (const bool pursuer : {true, false}) {
      add_trail(s, [&](double a, double b) { return path_between(g.simulation, a, b, pursuer); }, t, recent,
                style_.role(pursuer ? "pursuer_path" : "evader_path"));
    }
    s.add_marker(g.start.pursuer, style_.role("pursuer_start"), {"", 5, true});
    s.add_marker(g.start.evader, style_.role("evader_start"), {"", 5, true});
    s.add_marker(now.pursuer, style_.role("pursuer_final"), {"", 6});
    s.add_marker(now.evader, style_.role("evader_final"), {"", 6});
  }
  if (has(layers_, Layer::projection) && !sol.projection.inside) {
    s.add_marker(sol.projection.point, style_.role("projection"), {"", 9});
  }
  if (!last && sol.game == GameKind::capture && has(layers_, Layer::capture_point)) {
    s.add_marker(sol.point, style_.role("capture_point"), {"", 10});
  }
  if (!last && sol.game == GameKind::attack && has(layers_, Layer::attack_point)) {
    s.add_marker(sol.point, style_.role("attack_point"), {"", 10});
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
    s.add_marker(at, style_.role("crossing"), {"", 11});
  }
  if (has(layers_, Layer::labels)) {
    // Two lines: at 640x360 the legible text size leaves no room for one beside the legend.
    std::string status = "<i>t</i> = " + format_number(t, 3) + "   <i>B</i> = " + format_number(sol.barrier, 3) + "\n" +
                         (sol.game == GameKind::capture ? "capture game, <i>V</i><sub>c</sub> = "
                                                        : "attack game, <i>V</i><sub>a</sub> = ") +
                         format_number(sol.value, 3);
    if (ts && t >= *ts) status += "   crossed at <i>t</i><sub>s</sub> = " + format_number(*ts, 3);
    const std::string outcome = !last ? "" : std::string("<b>") + (g.simulation.outcome == Outcome::capture ? "Captured" :
                                g.simulation.outcome == Outcome::attack ? "Target reached" : "Time out") +
                                " at <i>t</i> = " + format_number(g.simulation.t_final, 3) + "</b>";
    add_frame_texts(s, bounds_, with_minus_signs(status), outcome);
  }
  const bool captioned = caption_ && has(layers_, Layer::labels);
  return frame_figure_of(std::move(panel), captioned ? std::optional(scenario_caption(g)) : std::nullopt, style_, width_);
}

void add_frame_texts(render::Scene& scene, const render::Rect& bounds, const std::string& status,
                     const std::string& outcome) {
  scene.add_text({{bounds.min.x(), bounds.max.y()}, status, {6.0, -6.0}, Anchor::north_west}, 20);
  if (!outcome.empty()) {
    scene.add_text({{0.5 * (bounds.min.x() + bounds.max.x()), bounds.min.y()}, outcome, {0.0, 8.0}, Anchor::south, 0.0}, 20);
  }
}

render::Figure frame_figure_of(render::Panel panel, const std::optional<std::string>& caption,
                               const render::Style& style, int width_px) {
  render::Figure fig;
  fig.panels.push_back(std::move(panel));
  if (caption) fig.caption = *caption;
  fig.width_pt = render::legible_width_pt(style, style.size(fig.size).width_pt, width_px);
  return fig;
}

void GameAnimation::draw(int index, render::Image& out) const { frames_.draw(frame_figure(index), out); }

}  // namespace tptdg::figures
