#include "game3d_animation.hpp"

#include "tptdg/error.hpp"
#include "tptdg/format.hpp"

namespace tptdg::figures {

FrameClock game3d_frame_clock(const Game3dData& data, const AnimationTiming& timing) {
  return make_frame_clock(data.simulation.t_final, timing,
                          std::string("nothing to animate: the play ends at t = 0 (") + to_string(data.simulation.outcome) +
                              "); start the evader outside the target and away from the pursuer");
}

Game3dAnimation::Game3dAnimation(Game3dData data, render::Style style, FrameClock clock, int width, int height,
                                 bool orbit, std::optional<double> elevation_deg)
    : data_(std::move(data)), style_(std::move(style)), clock_(clock), width_(width), height_(height), orbit_(orbit) {
  options_ = game3d_view_defaults();
  options_.steady = true;  // the same framing on every frame, turning or not
  if (elevation_deg) options_.elevation_deg = *elevation_deg;
  validate(options_);
  options_.caption = data_.caption;
  box_ = game3d_box(data_);
  for (int k = 1; k <= 8; ++k) {
    const render::GlBox b = game3d_box(game3d_at(data_, clock_.t_final * k / 8.0));
    box_.min = box_.min.cwiseMin(b.min);
    box_.max = box_.max.cwiseMax(b.max);
  }
}

void Game3dAnimation::draw(int index, render::Image& out) {
  const double t = clock_.time_of(index);
  View3dOptions options = options_;
  if (orbit_) options.azimuth_deg += 360.0 * index / clock_.frames;
  options.title = "<i>t</i> = " + format_number(t, 3);
  const Figure3d f = compose_view3d(game3d_content(game3d_at(data_, t), style_, box_), style_, options, width_, height_, &canvas_);
  out = render::render_image(f.figure, style_, f.output);
}

}  // namespace tptdg::figures
