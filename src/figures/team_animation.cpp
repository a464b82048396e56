#include "team_animation.hpp"

#include <cmath>

#include "game_panel.hpp"
#include "tptdg/format.hpp"
#include "tptdg/render/cairo_canvas.hpp"
#include "tptdg/render/legible_text.hpp"

namespace tptdg::figures {
namespace {


bool left_by(const team::TeamEvaderResult& e, double t) { return e.outcome != team::TeamOutcome::timeout && t >= e.t; }

}  // namespace

TeamMoment team_moment_at(const TeamGamePlay& g, double t) {
  TeamMoment m;
  m.positions = team_positions_at(g, t);
  const std::size_t np = g.game.pursuers.size(), ne = g.game.evaders.size();
  m.active.resize(ne);
  team::TeamGame now;
  std::vector<int> index;  // evaders of `now` by their index in the play
  for (std::size_t i = 0; i < np; ++i) now.pursuers.push_back({g.game.pursuers[i].name, m.positions[i], g.game.pursuers[i].speed});
  for (std::size_t j = 0; j < ne; ++j) {
    m.active[j] = !left_by(g.result.evaders[j], t);
    if (!m.active[j]) continue;
    now.evaders.push_back({g.game.evaders[j].name, m.positions[np + j], g.game.evaders[j].speed});
    index.push_back(static_cast<int>(j));
  }
  if (now.evaders.empty()) return m;
  for (team::Group group : team::solve_team(*g.target, now, {g.max_group}).assignment) {
    group.evader = index[group.evader];
    m.assignment.push_back(std::move(group));
  }
  return m;
}

TeamAnimation::TeamAnimation(std::shared_ptr<const TeamGamePlay> play, render::Style style, FrameClock clock,
                             Layers layers, int width, int height, std::optional<render::Rect> bounds, bool caption)
    : play_(std::move(play)), style_(std::move(style)), clock_(clock), layers_(layers), width_(width), height_(height),
      caption_(caption), frames_(style_, {width_, height_, std::nullopt}) {
  for (int i = 0; i < clock_.frames; ++i) moments_.push_back(team_moment_at(*play_, clock_.time_of(i)));
  legend_rows_ = legend_rows();
  if (bounds) {
    bounds_ = *bounds;
  } else {
    // The players' paths and the target; not the lenses, which for a fast evader far out are
    // many times larger and would squeeze the game into a corner.
    render::Rect action;
    for (const auto& row : play_->rows) {
      for (const Vec2& p : row) action.add(p);
    }
    if (has(layers_, Layer::target)) {
      for (const auto& curve : play_->target->boundary()) {
        for (const auto& r : curve->reference()) action.add(r.point);
      }
    }
    bounds_ = framed_bounds(action, style_, [&](const render::Rect& b) {
      bounds_ = b;
      return layout(frame_figure(0)).panels.front().scale;
    });
  }
  bounds_ = layout(frame_figure(0)).panels.front().world;  // pinned to what the plot shows
}

render::FigureLayout TeamAnimation::layout(const render::Figure& figure) const {
  return render::resolve_render(figure, style_, {width_, height_, std::nullopt}).first;
}

std::vector<render::LegendEntry> TeamAnimation::legend_rows() const {
  const TeamGamePlay& g = *play_;
  bool grouped = false, free = false;
  for (const TeamMoment& m : moments_) {
    std::vector<bool> in_group(m.active.size(), false);
    for (const team::Group& group : m.assignment) in_group[group.evader] = true;
    for (std::size_t j = 0; j < m.active.size(); ++j) {
      grouped |= m.active[j] && in_group[j];
      free |= m.active[j] && !in_group[j];
    }
  }
  bool captured = false, attacked = false;
  for (const team::TeamEvaderResult& e : g.result.evaders) {
    captured |= e.outcome == team::TeamOutcome::captured;
    attacked |= e.outcome == team::TeamOutcome::attack;
  }
  render::Scene rows;
  const std::vector<Vec2> line{{0.0, 0.0}, {1.0, 0.0}};
  const Vec2 at{0.0, 0.0};
  if (has(layers_, Layer::target)) rows.add_path(line, false, style_.role("target"), {"Target"});
  if (has(layers_, Layer::dominance) && grouped) rows.add_path(line, true, style_.role("lens"), {k_lens_group});
  if (has(layers_, Layer::dominance) && free) rows.add_path(line, true, style_.role("free_lens"), {k_lens_free});
  if (has(layers_, Layer::assignment) && grouped) rows.add_path(line, false, style_.role("assignment"), {k_assignment});
  if (has(layers_, Layer::trajectories)) rows.add_path(line, false, style_.role("pursuer_path"), {k_team_pursuers});
  rows.add_marker(at, style_.role("team_pursuer"), {k_team_pursuers});
  if (has(layers_, Layer::trajectories)) rows.add_path(line, false, style_.role("evader_path"), {k_team_evaders});
  rows.add_marker(at, style_.role("team_evader"), {k_team_evaders});
  if (has(layers_, Layer::capture_point) && captured) rows.add_marker(at, style_.role("capture_event"), {k_capture_event});
  if (has(layers_, Layer::attack_point) && attacked) rows.add_marker(at, style_.role("attack_event"), {k_attack_event});
  return rows.legend_entries();
}

render::Figure TeamAnimation::frame_figure(int index) const { return figure_of(index, moments_[index]); }

render::Figure TeamAnimation::figure_of(int index, const TeamMoment& m) const {
  const TeamGamePlay& g = *play_;
  const double t = clock_.time_of(index);
  const bool last = index + 1 >= clock_.frames;
  const std::size_t np = g.game.pursuers.size(), ne = g.game.evaders.size();
  render::Panel panel;
  panel.bounds = bounds_;
  panel.legend = has(layers_, Layer::legend) ? render::LegendPosition::outside_right : render::LegendPosition::none;
  panel.legend_rows = legend_rows_;
  panel.x_label = "<i>x</i>";
  panel.y_label = "<i>y</i>";
  render::Scene& s = panel.scene;
  if (has(layers_, Layer::target)) {
    for (const auto& curve : g.target->boundary()) s.add_path(boundary_points(*curve), true, style_.role("target"), {"", 0, true});
  }
  if (has(layers_, Layer::trajectories)) {
    const double recent = k_trail_seconds_of_video * clock_.game_time_per_frame * clock_.fps;
    for (std::size_t k = 0; k < np + ne; ++k) {
      const double until = k < np || !left_by(g.result.evaders[k - np], t) ? t : g.result.evaders[k - np].t;
      add_trail(s, [&](double a, double b) { return team_path(g, k, a, b); }, until, recent,
                style_.role(k < np ? "pursuer_path" : "evader_path"));
    }
  }
  add_team_moment(s, g, m, style_, layers_, false);
  int captured = 0, attacked = 0;
  for (std::size_t j = 0; j < ne; ++j) {
    const team::TeamEvaderResult& e = g.result.evaders[j];
    if (!left_by(e, t)) continue;
    const bool capture = e.outcome == team::TeamOutcome::captured;
    (capture ? captured : attacked) += 1;
    if (!has(layers_, capture ? Layer::capture_point : Layer::attack_point)) continue;
    const render::Look& look = style_.role(capture ? "capture_event" : "attack_event");
    // A flash for the first frames after the event, then a marker that stays.
    if (const double since = (t - e.t) / clock_.game_time_per_frame; since < 8) {
      render::Look ring = look;
      ring.fill.reset();
      ring.marker = render::Marker::circle;
      ring.marker_size_pt *= 4.0 - 0.3 * since;
      ring.width_pt *= 1.5;
      s.add_marker(e.final, ring, {"", 11});
    }
    s.add_marker(e.final, look, {"", 11});
  }
  if (has(layers_, Layer::labels)) {
    const int in_game = static_cast<int>(ne) - captured - attacked;
    // Two short lines: at 640x360 the legible text size leaves little room beside the legend.
    const std::string status = "<i>t</i> = " + format_number(t, 3) + "   " + std::to_string(in_game) + " of " +
                               std::to_string(ne) + " evaders in the game\n" + std::to_string(m.assignment.size()) +
                               " stopped now, " + std::to_string(captured) + " captured, " + std::to_string(attacked) +
                               " at the target";
    const std::string outcome = !last ? "" : "<b>" + std::to_string(captured) + " captured, " + std::to_string(attacked) +
                                " reached the target at <i>t</i> = " + format_number(g.result.t_final, 3) + "</b>";
    add_frame_texts(s, bounds_, status, outcome);
  }
  const bool captioned = caption_ && has(layers_, Layer::labels);
  return frame_figure_of(std::move(panel), captioned ? std::optional(team_caption(g)) : std::nullopt, style_, width_);
}

void TeamAnimation::draw(int index, render::Image& out) const { frames_.draw(frame_figure(index), out); }

}  // namespace tptdg::figures
