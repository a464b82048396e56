#pragma once
// Private: the one walk over a laid-out figure that every 2-D canvas shares. It turns panels,
// frames, ticks, grids, legends, markers and arrows into a few drawing primitives (a Pen) in page
// points (origin top-left, y down); the Cairo canvas and the PGF canvas only implement the Pen.

#include <string>
#include <vector>

#include "detail/text_engine.hpp"
#include "tptdg/render/figure.hpp"
#include "tptdg/render/style.hpp"

namespace tptdg::render::detail {

/// Drawing primitives in page points (y down). A path is built with move_to/line_to/close_path/
/// circle/box and consumed by draw(); save()/restore() bracket clips and state.
class Pen {
 public:
  virtual ~Pen() = default;
  /// Fills the whole page.
  virtual void paint(const Color& color) = 0;
  virtual void save() = 0;
  virtual void restore() = 0;
  /// Clips what follows (until restore()) to `r`.
  virtual void clip(const Rect& r) = 0;
  virtual void move_to(const Vec2& p) = 0;
  virtual void line_to(const Vec2& p) = 0;
  virtual void close_path() = 0;
  /// A closed circle as a sub-path of its own.
  virtual void circle(const Vec2& center, double radius) = 0;
  /// An axis-aligned square or rectangle from its top-left corner (marker squares).
  virtual void box(const Vec2& top_left, double width, double height) = 0;
  /// Fills the current path with look.fill (if any), strokes it with look.stroke (if any) in the
  /// look's width and dash, then starts a new path. `round_joins`: round joins (and round caps
  /// for solid lines), else miter joins and butt caps.
  virtual void draw(const Look& look, bool round_joins) = 0;
  /// A text block; `anchor` says which point of its box stays fixed when a canvas typesets the
  /// text in other fonts than the layout measured (a tick label hangs from its top centre).
  virtual void text(const TextBlock& block, Anchor anchor) = 0;
  /// A raster layer stretched from `top_left` to `bottom_right`.
  virtual void raster(const RasterShape& shape, const Vec2& top_left, const Vec2& bottom_right) = 0;

 protected:
  /// paint() for a pen that writes paths: the page, `width_pt` x `height_pt`, as a filled box.
  void fill_page(const Color& color, double width_pt, double height_pt);
};

/// Which parts of a figure a walk draws: all of it, or the layers of a FrameRenderer
/// (frame_renderer.cpp). The moving items are those not marked ItemOptions::still; everything
/// else (background, grid, still items, frame, ticks, labels, titles, legends, caption) is static.
struct WalkParts {
  enum class Mode {
    all,            ///< everything
    still,          ///< everything but the moving items
    before_moving,  ///< what the walk draws before its first moving item
    from_moving,    ///< the first moving item and everything the walk draws after it
  };
  Mode mode = Mode::all;
  /// With from_moving: page rectangles the caller clips to. A plot frame, a text or a legend
  /// whose marks (a frame widened by its ticks and stroke, a text's ink box by its halo, a legend's
  /// box by its border and a font size for marker samples) meet none of them is skipped.
  /// Empty: nothing is skipped.
  std::vector<Rect> near;
};

/// Draws `figure` as laid out by `layout` in `style` with `pen`, the parts `parts` selects.
void walk_figure(const Figure& figure, const FigureLayout& layout, const Style& style, Pen& pen,
                 const WalkParts& parts = {});

/// The point of `box` (page points, y down) that `anchor` names.
Vec2 anchor_point(const Rect& box, Anchor anchor);

/// The Pango layout of a text block, set exactly as the figure layout measured it.
LayoutPtr block_layout(const TextBlock& block, const Style& style);

/// Where a canvas that sets `block` with Pango puts the layout's origin so its logical box (of
/// extent `e`) is block.box: page points, or for a rotated block, points in the frame translated
/// to the box's bottom-left corner and turned by -90 degrees.
Vec2 block_origin(const TextBlock& block, const TextExtent& e);

/// `v` with `decimals` fixed decimals, trailing zeros dropped, never "-0": the same number is
/// always the same text (for the PGF and SVG writers).
std::string fixed_number(double v, int decimals);

}  // namespace tptdg::render::detail
