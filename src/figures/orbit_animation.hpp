#pragma once
// A turning camera around a 3-D view of a played scenario (animate --view landscape|tube --orbit):
// the expensive data are computed once, then each frame only moves the camera.

#include <memory>
#include <optional>

#include "landscape.hpp"
#include "tube.hpp"
#include "tptdg/render/gl_canvas.hpp"

namespace tptdg::figures {

enum class View3d { landscape, tube };

/// Parses "landscape" or "tube"; anything else is a tptdg::Error naming the choices.
View3d parse_view3d(const std::string& name);

class OrbitAnimation {
 public:
  /// One full turn of the camera over `frames` frames, at the view's default elevation unless
  /// given, starting from its default azimuth. `grid` is the landscape's grid size.
  OrbitAnimation(View3d view, const GamePlay& play, render::Style style, int frames, int width, int height,
                 std::optional<double> elevation_deg = std::nullopt, int grid = k_landscape_default_grid);

  int frame_count() const { return frames_; }
  /// Draws frame `index`; call from one thread at a time (the GL canvas is reused).
  void draw(int index, render::Image& out);

 private:
  render::Style style_;
  int frames_, width_, height_;
  View3dOptions options_;
  double start_azimuth_ = 0.0;
  std::optional<LandscapeData> landscape_;
  std::optional<TubeData> tube_;
  render::GlCanvas canvas_;
};

}  // namespace tptdg::figures
