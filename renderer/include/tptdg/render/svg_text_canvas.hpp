#pragma once
/// \file
/// Draws figures as SVG whose texts are real <text> elements (`render --svg-text`), for editing
/// in Inkscape: each text keeps its words, font family, size, style and weight, placed where
/// Pango set it (a run of sub- or superscript is a <tspan> at its own baseline). The geometry is
/// the same walk as the Cairo canvas' (paths, dashes, opacities, clips). A viewer without the
/// style's fonts shows the texts in another font; Cairo's SVG (glyph outlines) never changes.
/// Output is deterministic: numbers are written with fixed precision.

#include <string>

#include "tptdg/render/cairo_canvas.hpp"
#include "tptdg/render/figure.hpp"
#include "tptdg/render/style.hpp"

namespace tptdg::render {

/// The figure as an SVG document with <text> elements, at its physical size in points (or the
/// aspect `options` gives). Throws tptdg::Error for a raster layer (this SVG holds vectors only).
std::string render_svg_text(const Figure& figure, const Style& style, const RenderOptions& options = {});

}  // namespace tptdg::render
