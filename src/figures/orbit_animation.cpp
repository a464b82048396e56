#include "orbit_animation.hpp"

#include "tptdg/error.hpp"
#include "tptdg/format.hpp"

namespace tptdg::figures {

View3d parse_view3d(const std::string& name) {
  if (name == "landscape") return View3d::landscape;
  if (name == "tube") return View3d::tube;
  throw Error("unknown --view " + quote_input(name) + "; use plane, landscape or tube");
}

OrbitAnimation::OrbitAnimation(View3d view, const GamePlay& play, render::Style style, int frames, int width,
                               int height, std::optional<double> elevation_deg, int grid)
    : style_(std::move(style)), frames_(frames), width_(width), height_(height) {
  if (frames < 2) throw Error("an orbit needs at least 2 frames; raise --duration or --fps");
  options_ = view == View3d::landscape ? landscape_view_defaults() : tube_view_defaults();
  options_.steady = true;  // the same framing at every azimuth
  if (elevation_deg) options_.elevation_deg = *elevation_deg;
  validate(options_);
  start_azimuth_ = options_.azimuth_deg;
  if (view == View3d::landscape) landscape_ = compute_landscape(play, grid);
  else tube_ = compute_tube(play);
}

void OrbitAnimation::draw(int index, render::Image& out) {
  options_.azimuth_deg = start_azimuth_ + 360.0 * index / frames_;
  out = landscape_ ? render_landscape(*landscape_, style_, options_, width_, height_, &canvas_)
                   : render_tube(*tube_, style_, options_, width_, height_, &canvas_);
}

}  // namespace tptdg::figures
