#pragma once
/// \file
/// Draws figures with Cairo (text with Pango) to PNG, SVG, PDF or EPS files or to in-memory images.
/// Output is deterministic: the same figure and style give the same bytes in every run, after
/// any other drawing in the process, and from any thread.

#include <optional>
#include <string>
#include <string_view>

#include "tptdg/render/figure.hpp"
#include "tptdg/render/image.hpp"
#include "tptdg/render/style.hpp"

namespace tptdg::render {

/// File formats the 2-D canvases write: Cairo's raster and vector formats (EPS: Encapsulated
/// PostScript with the fonts embedded), and PGF and TikZ (pgf_canvas.hpp) for LaTeX documents.
enum class OutputFormat { png, svg, pdf, eps, pgf, tikz };

/// The format for a path's extension (.png, .svg, .pdf, .eps, .pgf, .tikz, any case); throws
/// tptdg::Error naming the extension and the supported ones.
OutputFormat format_from_path(const std::string& path);

/// Output size, and the form of SVG text. The figure is laid out at its physical size (the style's size or the figure's
/// own); a pixel size scales that layout (text stays in proportion) rather than re-flowing it.
/// Giving both width_px and height_px fixes the aspect: the layout height becomes
/// width * height_px / width_px. Without pixel sizes, the raster scale is dpi / 72 px per pt.
/// Vector outputs (SVG, PDF, EPS) are always at the physical size in points.
struct RenderOptions {
  std::optional<int> width_px;   ///< 1..16384
  std::optional<int> height_px;  ///< 1..16384
  std::optional<double> dpi;     ///< > 0; default the style's page.dpi
  /// SVG only: texts as <text> elements in the style's fonts (svg_text_canvas.hpp), editable in
  /// Inkscape, instead of glyph outlines. Any other format with it is an error.
  bool svg_text = false;
};

/// The sizes a render resolves to.
struct RenderSize {
  double width_pt = 0.0;
  double height_pt = 0.0;
  int width_px = 0;
  int height_px = 0;
  double px_per_pt = 1.0;

  bool operator==(const RenderSize&) const = default;
};

/// The layout and the sizes `options` give for `figure`; throws tptdg::Error for a size of zero
/// or over k_max_image_side px, or a bad dpi.
std::pair<FigureLayout, RenderSize> resolve_render(const Figure& figure, const Style& style,
                                                   const RenderOptions& options = {});

/// Draws `figure` into a new image (for animation frames and tests).
Image render_image(const Figure& figure, const Style& style, const RenderOptions& options = {});

/// Encodes `figure` as PNG, SVG, PDF, EPS, PGF or TikZ bytes.
std::string render_bytes(const Figure& figure, const Style& style, OutputFormat format,
                         const RenderOptions& options = {});

/// Writes `figure` to `path`, the format chosen by its extension, atomically (a complete file or
/// none). Throws tptdg::Error for an unknown extension, a missing or unwritable directory, a bad
/// size, or svg_text for a format other than SVG, before drawing anything.
void render_file(const Figure& figure, const Style& style, const std::string& path,
                 const RenderOptions& options = {});

/// Renumbers the ids of a Cairo SVG document (surfaceN, glyphN-M, clipN, imageN, ...) in order
/// of first appearance, updating every reference (href="#id", xlink:href="#id", url(#id)), so
/// the text no longer depends on process-wide counters. Ids become <letters><n>, n from 1.
std::string renumber_svg_ids(std::string_view svg);

}  // namespace tptdg::render
