#pragma once
// Private: the Cairo canvas's raster drawing, for render_image and the frame renderer's layers.

#include <vector>

#include "detail/figure_walk.hpp"
#include "tptdg/render/cairo_canvas.hpp"
#include "tptdg/render/figure.hpp"
#include "tptdg/render/image.hpp"
#include "tptdg/render/style.hpp"

namespace tptdg::render::detail {

/// Pixel rows [y0, y1) and columns [x0, x1) of an image.
struct PixelBox {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

/// Throws tptdg::Error unless `size` is a drawable image within the pixel budget.
void check_render_size(const RenderSize& size);

/// Draws the parts of `figure` (laid out as `layout`) that `parts` selects over the pixels
/// `image` holds, at `px_per_pt` pixels per point; with `clip` non-empty, inside those boxes only.
void paint_image(Image& image, double px_per_pt, const Figure& figure, const Style& style,
                 const FigureLayout& layout, const WalkParts& parts = {},
                 const std::vector<PixelBox>& clip = {});

}  // namespace tptdg::render::detail
