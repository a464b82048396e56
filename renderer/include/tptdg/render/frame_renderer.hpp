#pragma once
/// \file
/// Animation frames drawn incrementally: what stays the same from frame to frame is drawn once.

#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "tptdg/render/cairo_canvas.hpp"
#include "tptdg/render/figure.hpp"
#include "tptdg/render/image.hpp"
#include "tptdg/render/style.hpp"

namespace tptdg::render {

namespace detail {
struct FrameStaticPart;  // what a frame's static part depends on, and where frames draw
}

/// Draws a sequence of frames, each a Figure, with the same pixels as render_image but faster.
/// A frame's static part is everything but its moving items (those not marked
/// ItemOptions::still): background, grids, still items, frames, ticks, axis labels, titles,
/// legends and the caption. It is drawn into two cached images: all of it, and what is drawn
/// before the first moving item. A frame copies them, then draws, inside the plots that hold
/// moving items only, the moving items and whatever is drawn after them (a still item above a
/// moving one, the plot's frame, a legend inside the plot): draw order is kept. The caches are
/// drawn again whenever a frame's static part (its layout and still items) differs from the last
/// frame's, so a figure that marks too much as still is still drawn right, only slower.
/// draw() may be called from several threads; calls are serialised.
class FrameRenderer {
 public:
  FrameRenderer(Style style, RenderOptions options);

  /// Draws `figure` into `out`, reusing its pixel buffer when it has the frame's size. Throws
  /// tptdg::Error as render_image does.
  void draw(const Figure& figure, Image& out) const;

  /// How many times the static part has been drawn so far (1 when it never changed).
  int static_draws() const;

 private:
  Style style_;
  RenderOptions options_;
  mutable std::mutex mutex_;
  mutable std::shared_ptr<const detail::FrameStaticPart> part_;  // of the cached images
  mutable Image all_;     // the whole static part
  mutable Image under_;   // the static part drawn before the first moving item
  mutable int static_draws_ = 0;
};

}  // namespace tptdg::render
