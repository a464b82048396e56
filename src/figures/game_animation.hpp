#pragma once
// Frames of a played scenario for headless animation: at every frame the state moves along the
// simulation, and the Apollonius circle, the barrier curve and the capture or attack point are
// recomputed for the current positions.

#include <functional>
#include <memory>
#include <string>
#include <optional>

#include "game_play.hpp"
#include "tptdg/barrier_curve.hpp"
#include "layers.hpp"
#include "tptdg/render/figure.hpp"
#include "tptdg/render/frame_renderer.hpp"
#include "tptdg/render/image.hpp"
#include "tptdg/render/style.hpp"

namespace tptdg::figures {

struct AnimationTiming {
  double fps = 30.0;              ///< frames per second of video
  std::optional<double> duration; ///< seconds of video for the whole game
  std::optional<double> speed;    ///< game time per second of video (default 1)
};

/// Frame count and game time per frame; throws tptdg::Error for fps <= 0, a duration or speed
/// <= 0 or non-finite, both given, or a game that ends at t = 0 (nothing to animate).
struct FrameClock {
  int frames = 0;
  double fps = 30.0;
  double game_time_per_frame = 0.0;
  double t_final = 0.0;
  double time_of(int frame) const;
};
FrameClock make_frame_clock(const SimulationResult& simulation, const AnimationTiming& timing);
/// The same for any play lasting t_final; `nothing_to_animate` is the error when it is not > 0.
FrameClock make_frame_clock(double t_final, const AnimationTiming& timing, const std::string& nothing_to_animate);

/// A player's trail up to time t as pieces of rising opacity: the motion before the last `recent`
/// of game time faint, that last stretch in pieces of equal time, ever more solid.
/// `path_between(a, b)` gives the player's path over the times [a, b].
void add_trail(render::Scene& scene, const std::function<std::vector<Vec2>(double, double)>& path_between, double t,
               double recent, const render::Look& look);

/// Steady bounds for an animation: `action` with a margin and room above and below for the status
/// line and the outcome, in points at the plot's scale, which `scale_at(bounds)` gives (a layout).
render::Rect framed_bounds(const render::Rect& action, const render::Style& style,
                           const std::function<double(const render::Rect&)>& scale_at);

/// Game time shown in a trail: its last seconds of video.
inline constexpr double k_trail_seconds_of_video = 1.5;

/// Points on each frame's barrier curve.
inline constexpr int k_frame_barrier_points = 400;
/// How far, in pixels, a frame's target curve may stray from the boundary's reference samples
/// (two or more per pixel at 1280x720): thinned to this, it is drawn at a fraction of the cost
/// with pixels within 3 levels of the full curve's (tests/test_animate.cpp).
inline constexpr double k_frame_thinning_px = 0.01;

/// Draws frame after frame. The plot bounds and the legend are fixed for the whole animation, so
/// nothing jumps between frames: the bounds frame the action (both paths, the target, the
/// barrier curves, the terminal point; the Apollonius circle is clipped, not fitted), the legend
/// sits outside the plot with the same rows on every frame (every row any frame draws). Frames
/// with few pixels are laid out narrower so that no text is below render::k_min_text_px.
/// A frame's labels, shared by the two-player and the team animation: `status` (markup) at the
/// upper left of `bounds` and, when `outcome` is non-empty (the last frame), `outcome` centred at
/// its bottom.
void add_frame_texts(render::Scene& scene, const render::Rect& bounds, const std::string& status,
                     const std::string& outcome);

/// A frame's figure: `panel`, then `caption` when given, laid out narrower than the style's size
/// when the frame has few pixels (`width_px`), so text stays legible.
render::Figure frame_figure_of(render::Panel panel, const std::optional<std::string>& caption,
                               const render::Style& style, int width_px);

class GameAnimation {
 public:
  /// `bounds`: the world rectangle to show instead of the action's (padded to the frame's aspect).
  /// `caption`: the scenario line under the plot (with Layer::labels); a report captions the
  /// video itself and passes false.
  GameAnimation(std::shared_ptr<const GamePlay> play, render::Style style, FrameClock clock, Layers layers,
                int width, int height, std::optional<render::Rect> bounds = std::nullopt, bool caption = true);

  int frame_count() const { return clock_.frames; }
  /// The figure of one frame (for tests and single-frame output).
  render::Figure frame_figure(int index) const;
  /// Draws frame `index` into `out` (resized as needed).
  void draw(int index, render::Image& out) const;

 private:
  std::shared_ptr<const GamePlay> play_;
  render::Style style_;
  FrameClock clock_;
  Layers layers_;
  int width_, height_;
  bool caption_;
  // The target, the axes, the legend and the caption are drawn once for all frames.
  render::FrameRenderer frames_;
  // Each frame's barrier curve starts from the previous frame's (the same points, fewer projections).
  mutable BarrierWarmStart barrier_warm_;
  render::Rect bounds_;
  std::vector<render::LegendEntry> legend_rows_;
  // The target's boundary curves as frames draw them: thinned to k_frame_thinning_px once the
  // frames' scale is known (a frame redraws them over a moving shaded region).
  std::vector<std::vector<Vec2>> target_points_;

  render::FigureLayout layout(const render::Figure& figure) const;
  render::Rect action_box() const;
  std::vector<render::LegendEntry> legend_rows() const;
};

}  // namespace tptdg::figures
