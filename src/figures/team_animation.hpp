#pragma once
// Frames of a played team scenario: at every frame the players move along the team play, and
// each evader's lens and the assignment are recomputed for the current positions.

#include <memory>
#include <optional>
#include <vector>

#include "game_animation.hpp"
#include "team_panel.hpp"

namespace tptdg::figures {

/// The moment at time t of the play: interpolated positions, the evaders still in the game (an
/// evader leaves at its capture or arrival), and the assignment recomputed over them at those
/// positions (solve_team with the play's largest group).
TeamMoment team_moment_at(const TeamGamePlay& play, double t);

/// Draws frame after frame, as GameAnimation does for two players: steady bounds framing the
/// paths and the target (lenses are clipped, not fitted), a legend outside the plot with the
/// same rows on every frame, fading trails, a flash then a marker at each capture or arrival, a
/// status line and, on the last frames, the outcome.
class TeamAnimation {
 public:
  /// Computes every frame's moment (the assignment at each) up front: the legend needs to know
  /// which rows any frame draws.
  TeamAnimation(std::shared_ptr<const TeamGamePlay> play, render::Style style, FrameClock clock, Layers layers,
                int width, int height, std::optional<render::Rect> bounds = std::nullopt, bool caption = true);

  int frame_count() const { return clock_.frames; }
  render::Figure frame_figure(int index) const;
  void draw(int index, render::Image& out) const;

 private:
  std::shared_ptr<const TeamGamePlay> play_;
  render::Style style_;
  FrameClock clock_;
  Layers layers_;
  int width_, height_;
  bool caption_;
  // The target, the axes, the legend and the caption are drawn once for all frames.
  render::FrameRenderer frames_;
  std::vector<TeamMoment> moments_;
  render::Rect bounds_;
  std::vector<render::LegendEntry> legend_rows_;

  render::Figure figure_of(int index, const TeamMoment& moment) const;
  render::FigureLayout layout(const render::Figure& figure) const;
  std::vector<render::LegendEntry> legend_rows() const;
};

}  // namespace tptdg::figures
