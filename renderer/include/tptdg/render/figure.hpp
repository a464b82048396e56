#pragma once
/// \file
/// Figures: a grid of panels (each a scene with axes, ticks, a title and a legend) and a caption,
/// laid out in points with equal aspect ratio, nice ticks, a legend placed clear of the data and
/// no overlapping texts. The layout is plain data; a canvas (cairo_canvas.hpp) draws it.

#include <optional>
#include <string>
#include <vector>

#include "tptdg/render/scene.hpp"
#include "tptdg/render/style.hpp"

namespace tptdg::render {

/// Where a panel's legend goes. `automatic` tries the inside positions in the order listed
/// (upper_right first) and takes the first whose box touches no drawn geometry; if none is free
/// it goes outside: below the plot when the figure height is automatic; with a fixed height,
/// right of the plot or below it, whichever leaves the data drawn larger. A legend right of a
/// plot lower than itself goes below instead (also when asked for with outside_right).
enum class LegendPosition {
  automatic, none,
  upper_right, upper_left, lower_left, lower_right,
  center_right, center_left, lower_center, upper_center,
  outside_right, outside_below
};

/// One plot: a scene plus its axes and labels. Texts are Pango markup ("<i>x</i>").
struct Panel {
  Scene scene;          ///< what to draw, in world coordinates
  std::string title;    ///< e.g. "(a) Optimal play"; above or below per the style
  std::string x_label;  ///< e.g. "<i>x</i>"
  std::string y_label;  ///< e.g. "<i>y</i>"
  /// World bounds to show; nullopt fits everything drawn (including marker and text extents)
  /// with the style's data margin. Either way the bounds are padded to the plot's aspect ratio,
  /// never distorted: one world unit is the same length in x and y.
  std::optional<Rect> bounds;
  bool axes = true;  ///< frame, ticks, tick labels and axis labels
  LegendPosition legend = LegendPosition::automatic;
  /// Rows the legend shows instead of the scene's own (Scene::legend_entries()): an animation
  /// keeps the same rows on every frame, whatever each frame happens to draw.
  std::optional<std::vector<LegendEntry>> legend_rows;
};

/// One or more panels in a grid, and a caption under them.
struct Figure {
  std::vector<Panel> panels;  ///< row-major in the grid
  int columns = 0;       ///< panels per row; 0 puts all panels in one row
  std::string caption;   ///< Pango markup, wrapped to the figure width; empty for none (also
                         ///< left out when the style says page.caption: none)
  /// One legend for all panels, centred under them (each label once, in the look it first
  /// appears with); the panels then draw none of their own.
  bool shared_legend = false;
  std::string size;      ///< a size name of the style ("column"); empty is the style's default
  double width_pt = 0.0;   ///< overrides the size's width when > 0
  double height_pt = 0.0;  ///< overrides the size's height when > 0 (the size's may be automatic)
};

/// A text placed on the page: its logical box in page points (origin top-left, y down).
struct TextBlock {
  std::string markup;     ///< Pango markup
  double size_pt = 0.0;   ///< font size
  Rect box;               ///< page points, y down; for a rotated text, the rotated box
  bool rotated = false;   ///< reads bottom-up (a y-axis label)
  double wrap_width_pt = 0.0;  ///< > 0: wrapped at this width (the caption)
  bool centered = false;  ///< lines centred in the box (else left-aligned)
  Color color{};          ///< text colour
  /// > 0: an outline of the page background this wide is drawn under the glyphs, so a label
  /// that no place keeps clear of lines stays legible where it crosses one.
  double halo_pt = 0.0;

  bool operator==(const TextBlock&) const = default;
};

/// A placed legend: the box, and per entry the sample rectangle and the label.
struct LegendLayout {
  LegendPosition position = LegendPosition::none;  ///< the resolved position
  Rect box;  ///< page points
  /// One entry: its samples are drawn in `sample`, its label in `label`.
  struct Row {
    LegendEntry entry;
    Rect sample;
    TextBlock label;

    bool operator==(const Row&) const = default;
  };
  std::vector<Row> rows;  ///< in legend order (row-major over columns)

  bool operator==(const LegendLayout&) const = default;
};

/// A placed axis tick.
struct Tick {
  double value = 0.0;      ///< world coordinate
  double position_pt = 0.0;  ///< page x (x axis) or page y (y axis)
  TextBlock label;         ///< placed beside the axis

  bool operator==(const Tick&) const = default;
};

/// A placed panel.
struct PanelLayout {
  Rect cell;        ///< the grid cell, page points
  Rect plot;        ///< the plot area (inside the frame), page points
  Rect world;       ///< the world rectangle shown in `plot` (equal aspect)
  double scale = 1.0;  ///< page points per world unit, the same in x and y
  std::vector<Tick> x_ticks;         ///< along the bottom edge
  std::vector<Tick> y_ticks;         ///< along the left edge
  std::optional<TextBlock> x_label;  ///< under the x tick labels
  std::optional<TextBlock> y_label;  ///< left of the y tick labels
  std::optional<TextBlock> title;    ///< above or below, per the style
  std::vector<TextBlock> scene_texts;  ///< the scene's text items, in items() order
  /// The size each marker item is drawn at (items() order; 0 for other items): a marker whose
  /// centre lies on a marker drawn before it is drawn smaller, so the one under it shows round it.
  std::vector<double> marker_sizes_pt;
  std::optional<LegendLayout> legend;  ///< this panel's legend, if it has one

  bool operator==(const PanelLayout&) const = default;

  /// World point to page point (y flips).
  Vec2 to_page(const Vec2& world_point) const;
};

/// A laid-out figure: everything a canvas needs except the scenes' geometry.
struct FigureLayout {
  double width_pt = 0.0;   ///< page width
  double height_pt = 0.0;  ///< page height (computed when automatic)
  std::vector<PanelLayout> panels;  ///< in Figure::panels order
  std::optional<LegendLayout> legend;  ///< the shared legend (Figure::shared_legend)
  std::optional<TextBlock> caption;  ///< under everything

  bool operator==(const FigureLayout&) const = default;

  /// Boxes of every text outside the plots (ticks, axis labels, titles, legends, caption).
  std::vector<Rect> text_boxes() const;
};

/// Lays out `figure` with `style`. `width_pt`/`height_pt` > 0 override the figure's size (a
/// canvas passes them for pixel sizes). Throws tptdg::Error for bad markup, bad explicit bounds,
/// an unknown size name, or a figure too small for its labels (naming the panel and the fix).
FigureLayout layout_figure(const Figure& figure, const Style& style, double width_pt = 0.0,
                           double height_pt = 0.0);

/// The 1-2-5 step nearest above `raw_step` (> 0): 1, 2 or 5 times a power of ten.
double nice_step(double raw_step);

/// The multiples of `step` in [lo, hi] (inclusive within a tolerance), snapped so 0 is exact.
std::vector<double> ticks_in(double lo, double hi, double step);

/// The label of tick `value` on an axis with `step`: just enough decimals for the step, no
/// "-0", a true minus sign (U+2212), and "m×10<sup>e</sup>" beyond 1e5 or below 1e-4.
std::string format_tick(double value, double step);

}  // namespace tptdg::render
