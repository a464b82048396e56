#pragma once
// Frames of the game in space (animate of a 3-D scenario): the simulated play from the start to
// its end, the game solved again and the barrier surface recomputed at every frame, with an
// optional turning camera.

#include <optional>

#include "game3d.hpp"
#include "game_animation.hpp"
#include "tptdg/render/gl_canvas.hpp"
#include "tptdg/render/image.hpp"

namespace tptdg::figures {

/// The clock of the play from data's start to its end (make_frame_clock of the simulation's
/// t_final). Throws tptdg::Error as make_frame_clock does, also for a play that ends at t = 0.
FrameClock game3d_frame_clock(const Game3dData& data, const AnimationTiming& timing);

class Game3dAnimation {
 public:
  /// `orbit`: one full turn of the camera over the animation, from the view's azimuth; the
  /// elevation is the view's default unless given. The box and the framing are the same on every
  /// frame (the box holds the barrier surfaces of 9 times along the play).
  Game3dAnimation(Game3dData data, render::Style style, FrameClock clock, int width, int height, bool orbit,
                  std::optional<double> elevation_deg = std::nullopt);

  int frame_count() const { return clock_.frames; }
  /// Draws frame `index`; call from one thread at a time (the GL canvas is reused).
  void draw(int index, render::Image& out);

 private:
  Game3dData data_;
  render::Style style_;
  FrameClock clock_;
  int width_, height_;
  bool orbit_;
  View3dOptions options_;
  render::GlBox box_;
  render::GlCanvas canvas_;
};

}  // namespace tptdg::figures
