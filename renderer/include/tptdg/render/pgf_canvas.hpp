#pragma once
/// \file
/// Draws figures as PGF basic-layer commands (.pgf) or TikZ commands (.tikz) that \input into a
/// LaTeX document loading only pgf (or tikz): paths with the style's widths, dashes and
/// opacities, markers as paths, clipping to the axes, and every text as LaTeX (the style's
/// latex: labels, else converted from its markup) placed with anchors, so the document's own
/// fonts typeset it. Output is deterministic: numbers are written with fixed precision.

#include <string>
#include <vector>

#include "tptdg/render/cairo_canvas.hpp"
#include "tptdg/render/figure.hpp"
#include "tptdg/render/polyline.hpp"
#include "tptdg/render/style.hpp"

namespace tptdg::render {

/// How far, in points at the output size, a thinned polyline may stray from the original: each
/// point dropped lies within this distance of the polyline that is written. Coordinates are
/// then rounded to 0.001 pt, adding at most 0.0008 pt more.
inline constexpr double k_pgf_thinning_pt = 0.05;

/// The figure as a pgfpicture (OutputFormat::pgf) or tikzpicture (OutputFormat::tikz), laid out
/// at its physical size (or the aspect `options` gives). Throws tptdg::Error for a text with no
/// LaTeX form, or a raster layer (PGF output holds vectors only).
std::string render_pgf(const Figure& figure, const Style& style, OutputFormat format,
                       const RenderOptions& options = {});

/// The preamble lines a document needs to \input the PGF or TikZ output of `style`: pgf (or
/// tikz) and the style's latex.preamble lines, with comments saying which is for what.
std::string latex_preamble(const Style& style);

}  // namespace tptdg::render
