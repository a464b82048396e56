#pragma once
/// \file
/// The backend-neutral drawing list: items in world coordinates (y up) with looks in points, a
/// z-order, legend labels, and world bounds. A canvas draws it; the figure layout places it.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "tptdg/render/image.hpp"
#include "tptdg/vec2.hpp"

namespace tptdg::render {

/// A colour with straight (not premultiplied) alpha, each channel in [0, 1].
struct Color {
  double r = 0.0;
  double g = 0.0;
  double b = 0.0;
  double a = 1.0;

  /// The same colour with its alpha multiplied by `alpha` (clamped to [0, 1]).
  Color with_alpha(double alpha) const;
  bool operator==(const Color&) const = default;
};

/// Parses "black" (and the other names listed by color_names()), "#rrggbb" or "#rrggbbaa".
/// Throws tptdg::Error "bad colour 'X': ..." naming the accepted forms; "none" is not a colour.
Color parse_color(std::string_view text);

/// The colour names parse_color() accepts, comma-separated, for messages and documentation.
std::string_view color_names();

/// Shapes of point markers.
enum class Marker { square, circle, triangle, diamond, cross, plus };

/// Parses "square", "circle", "triangle", "diamond", "cross" or "plus"; throws tptdg::Error.
Marker parse_marker(std::string_view text);

/// How an item is drawn; every length is in points (1/72 in), whatever the world scale.
struct Look {
  std::optional<Color> stroke = Color{};  ///< outline colour; nullopt draws no outline
  double width_pt = 1.0;                  ///< stroke width
  std::vector<double> dash_pt;            ///< on/off lengths; empty is a solid line
  std::optional<Color> fill;              ///< fill colour with its alpha; nullopt: no fill
  Marker marker = Marker::circle;  ///< shape used by markers
  double marker_size_pt = 4.0;               ///< marker width (a circle's diameter)
  double arrow_size_pt = 5.0;                ///< arrow head length

  bool operator==(const Look&) const = default;
};

/// Half the width of the square a marker of this look covers, stroke included, in points.
double marker_half_extent(const Look& look);

/// Circumradius of a triangle marker and half-diagonal of a diamond, per unit of marker size:
/// a little larger than a square's so every shape looks the same weight.
inline constexpr double k_triangle_radius = 0.62;
inline constexpr double k_diamond_radius = 0.62;

/// An axis-aligned rectangle; `empty()` until something is added.
struct Rect {
  Vec2 min{1.0, 1.0};
  Vec2 max{-1.0, -1.0};

  bool operator==(const Rect&) const = default;

  /// A rectangle from two corners in any order.
  static Rect from_corners(const Vec2& a, const Vec2& b);
  /// True until a point is added (min > max).
  bool empty() const { return !(min.x() <= max.x() && min.y() <= max.y()); }
  /// Extent in x; 0 when empty.
  double width() const { return empty() ? 0.0 : max.x() - min.x(); }
  /// Extent in y; 0 when empty.
  double height() const { return empty() ? 0.0 : max.y() - min.y(); }
  /// The midpoint.
  Vec2 center() const { return (min + max) / 2.0; }
  /// Grows to contain `p`.
  void add(const Vec2& p);
  /// Grows to contain `r` (an empty `r` changes nothing).
  void add(const Rect& r);
  /// True when the closed rectangles share a point (empty rectangles intersect nothing).
  bool intersects(const Rect& r) const;
  /// True when `r` lies inside this rectangle (within `tolerance`).
  bool contains(const Rect& r, double tolerance = 0.0) const;
  /// True when `p` lies inside (closed).
  bool contains(const Vec2& p) const;
  /// This rectangle grown by `d` on every side.
  Rect expanded(double d) const;
};

/// Where a text's box sits relative to its anchor point, TikZ style: `south_west` puts the
/// box's lower-left corner on the point, so the text extends up and to the right.
enum class Anchor {
  center, north, south, east, west, north_east, north_west, south_east, south_west
};

/// A polyline or polygon through world points.
struct PathShape {
  std::vector<Vec2> points;  ///< world points, at least 2
  bool closed = false;       ///< joins the last point to the first; only closed paths fill

  bool operator==(const PathShape&) const = default;
};

/// A true circle (kept as a circle in SVG and PDF).
struct CircleShape {
  Vec2 center;          ///< world point
  double radius = 0.0;  ///< world units, > 0

  bool operator==(const CircleShape&) const = default;
};

/// A point marker; shape, size, stroke and fill come from the item's look.
struct MarkerShape {
  Vec2 at;  ///< world point

  bool operator==(const MarkerShape&) const = default;
};

/// A filled arrow head at `at` pointing along `direction`; size from the look or `head_pt`.
struct ArrowShape {
  Vec2 at;         ///< world point the head is centred on
  Vec2 direction;  ///< unit world direction it points to
  double head_pt = 0.0;  ///< head length; 0 uses the look's arrow_size_pt

  bool operator==(const ArrowShape&) const = default;
};

/// Text (Pango markup) anchored at a world point, moved by `offset_pt` (x right, y up).
struct TextShape {
  Vec2 at;                        ///< world anchor point
  std::string markup;             ///< Pango markup
  Vec2 offset_pt = Vec2::Zero();  ///< moves the anchor, in points (x right, y up)
  Anchor anchor = Anchor::center; ///< which point of the text box sits on the anchor
  double size_pt = 0.0;      ///< font size; 0 uses the style's base size
  Color color{};             ///< text colour
  /// A label beside a point: the layout tries the eight places around `at` (as far from it as
  /// `offset_pt` says, the one `anchor` and `offset_pt` give first, then its neighbours) and takes
  /// the first inside the plot that covers no drawn geometry, else the one covering least.
  bool avoid_data = false;

  bool operator==(const TextShape&) const = default;
};

/// A raster image stretched over the world rectangle `where` (row 0 at the top, at max.y).
struct RasterShape {
  std::shared_ptr<const Image> image;  ///< shared, never copied
  Rect where;                          ///< world rectangle it fills

  bool operator==(const RasterShape&) const = default;
};

/// One drawable thing.
using Shape =
    std::variant<PathShape, CircleShape, MarkerShape, ArrowShape, TextShape, RasterShape>;

/// Options shared by every item: a legend label (Pango markup; empty for none), a z-order
/// (higher draws later; equal z keeps insertion order), and whether it stays the same on every
/// frame of an animation.
struct ItemOptions {
  std::string legend;  ///< legend label (Pango markup); empty: not in the legend
  int z = 0;           ///< drawing order
  /// The same on every frame: a FrameRenderer (frame_renderer.hpp) draws it once with the axes
  /// and the legend instead of on each frame. Still images ignore it.
  bool still = false;

  bool operator==(const ItemOptions&) const = default;
};

/// One entry of the drawing list.
struct Item {
  Shape shape;          ///< what to draw
  Look look;            ///< how
  ItemOptions options;  ///< legend label and z

  bool operator==(const Item&) const = default;
};

/// What a legend sample draws for one part of an entry.
enum class SampleKind { line, patch, marker, arrow };

/// One legend row: the label and the samples drawn over each other, in the items' looks.
struct LegendEntry {
  std::string label;  ///< Pango markup
  /// One sample: what kind, in whose look.
  struct Sample {
    SampleKind kind;
    Look look;

    bool operator==(const Sample&) const = default;
  };
  std::vector<Sample> samples;  ///< drawn patch first, then lines, arrows, markers

  bool operator==(const LegendEntry&) const = default;
};

/// A drawing list in world coordinates (y up). Adding validates its input and throws
/// tptdg::Error for non-finite points, negative sizes or empty text.
class Scene {
 public:
  /// A polyline (or polygon if `closed`) through `points` (at least 2).
  void add_path(std::vector<Vec2> points, bool closed, const Look& look, ItemOptions options = {});
  /// A circle of `radius` > 0 world units about `center`.
  void add_circle(const Vec2& center, double radius, const Look& look, ItemOptions options = {});
  /// A marker at `at`, in the look's shape and size.
  void add_marker(const Vec2& at, const Look& look, ItemOptions options = {});
  /// An arrow head at `at` pointing along `direction` (non-zero); `head_pt` 0 uses the look's.
  void add_arrow(const Vec2& at, const Vec2& direction, const Look& look, double head_pt = 0.0,
                 ItemOptions options = {});
  /// An arrow head on a polyline at `fraction` (0..1) of its arc length, pointing along it.
  void add_arrow_along(const std::vector<Vec2>& path, double fraction, const Look& look,
                       double head_pt = 0.0, ItemOptions options = {});
  /// Text in Pango markup (e.g. "<i>x</i><sub>P</sub>"); it has no legend sample.
  void add_text(TextShape text, int z = 0);
  /// A raster layer over the world rectangle `where`; it has no legend sample.
  void add_image(std::shared_ptr<const Image> image, const Rect& where, int z = -100);

  /// Every item in insertion order.
  const std::vector<Item>& items() const { return items_; }
  /// Indices into items() in drawing order (z ascending, then insertion order).
  std::vector<std::size_t> draw_order() const;
  /// The world rectangle covering all geometry (text anchors count as points, markers as their
  /// centres); empty for an empty scene.
  Rect bounds() const;
  /// Legend rows in order of first appearance of each label; items with the same label share a
  /// row (e.g. a trajectory's line and its start marker).
  std::vector<LegendEntry> legend_entries() const;
  /// True when nothing was added.
  bool empty() const { return items_.empty(); }

 private:
  void push(Shape shape, const Look& look, ItemOptions options);
  std::vector<Item> items_;
};

/// The point at `fraction` (clamped to 0..1) of a polyline's arc length and the unit tangent
/// there; throws tptdg::Error for fewer than 2 points or a zero-length path.
std::pair<Vec2, Vec2> point_along(const std::vector<Vec2>& path, double fraction);

}  // namespace tptdg::render
