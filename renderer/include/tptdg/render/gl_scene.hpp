#pragma once
/// \file
/// What the 3-D (OSMesa) canvas draws: triangle meshes, wide polylines and markers in world
/// coordinates. Plain data, no OpenGL; build it, frame it with make_view() (gl_camera.hpp) and
/// render it with GlCanvas (gl_canvas.hpp). The canvas draws no text: place labels in 2-D at
/// GlView::project() of their anchor points.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

namespace tptdg::render {

/// A point or direction in 3-D world coordinates (scenario length units; z is often a value or
/// time).
using Vec3 = Eigen::Vector3d;

/// Straight (not premultiplied) RGBA, each component in [0, 1]; out-of-range values are clamped
/// when drawn, NaN is an error.
struct GlColor {
  float r = 0.0f;
  float g = 0.0f;
  float b = 0.0f;
  float a = 1.0f;

  /// An opaque colour from 0xRRGGBB.
  static constexpr GlColor rgb(std::uint32_t hex) {
    return {static_cast<float>((hex >> 16) & 0xFFu) / 255.0f,
            static_cast<float>((hex >> 8) & 0xFFu) / 255.0f,
            static_cast<float>(hex & 0xFFu) / 255.0f, 1.0f};
  }
  friend bool operator==(const GlColor&, const GlColor&) = default;
};

/// Blinn-Phong coefficients of a lit mesh: colour * (ambient + diffuse * max(n.l, 0)) + specular
/// * max(n.h, 0)^shininess, with the light at the camera (a headlight).
struct GlMaterial {
  float ambient = 0.45f;
  float diffuse = 0.55f;
  float specular = 0.1f;
  float shininess = 40.0f;
};

/// A colour-map stop: `color` at `value`.
struct GlColorStop {
  double value = 0.0;
  GlColor color;
};

/// Largest number of stops a colour map may have.
inline constexpr int k_max_color_stops = 16;

/// An indexed triangle mesh. Lit meshes are two-sided: both faces get the same lighting.
/// Meshes are drawn in order with depth test and depth write (backdrop meshes first, without);
/// translucent ones (alpha < 1) are blended but not sorted, so put them last.
struct GlMesh {
  /// Vertex positions, world coordinates; all finite.
  std::vector<Vec3> positions;
  /// Per-vertex normals in world coordinates (any length); empty: computed when drawn, area
  /// weighted, in the scaled space the camera shows (so z_scale and box_aspect shade right).
  std::vector<Vec3> normals;
  /// Per-vertex colours; empty: `color` everywhere.
  std::vector<GlColor> colors;
  /// The colour used when `colors` is empty.
  GlColor color = GlColor::rgb(0xB0B0B0);
  /// Per-vertex scalars, coloured per pixel through `colormap` (so a colour boundary such as the
  /// zero level of a value function is sharp and lies exactly where the linear interpolant
  /// crosses it); when set, `colors` and `color` are not used. E.g. the positions' z.
  std::vector<double> values;
  /// Stops for `values`: 2 to k_max_color_stops, values non-decreasing; linear between stops,
  /// clamped outside, and two stops at one value make a step (red below 0, blue above:
  /// {{-1, red}, {0, red}, {0, blue}, {1, blue}}).
  std::vector<GlColorStop> colormap;
  /// Three vertex indices per triangle; must not be empty.
  std::vector<std::uint32_t> triangles;
  /// false: flat, unlit colours (background panes, colour patches).
  bool lit = true;
  /// true: part of the backdrop (like the axes box's back panes): drawn first, in order, without
  /// depth test or depth write, so all other geometry covers it.
  bool backdrop = false;
  /// Lighting coefficients when `lit`.
  GlMaterial material;
};

/// How a line or marker meets the depth buffer.
enum class GlDepth {
  /// Hidden behind nearer geometry. Surfaces are pushed back by a polygon offset of about half the
  /// widest line's width, so a line lying on a surface stays visible.
  tested,
  /// Drawn over everything, after all depth-tested geometry, in scene order.
  on_top,
  /// Part of the backdrop (grid lines on back panes): drawn right after the backdrop meshes,
  /// before everything else, without depth test, so all other geometry covers it.
  backdrop,
};

/// A polyline of constant width in pixels, with mitred joins and butt ends. A non-finite point
/// breaks it into separate pieces (a NaN-separated list of contours draws as several lines).
struct GlPolyline {
  /// Vertices, world coordinates; consecutive duplicates are ignored.
  std::vector<Vec3> points;
  /// true: the last point joins the first (only when no point is non-finite).
  bool closed = false;
  GlColor color = GlColor::rgb(0x000000);
  /// Full width in output pixels; > 0.
  double width_px = 1.5;
  GlDepth depth = GlDepth::tested;
  /// For GlDepth::tested: if set, the parts hidden behind other geometry are drawn in this colour
  /// (e.g. a faded or translucent copy), so a curve inside a tube still shows; unset: not drawn.
  std::optional<GlColor> hidden_color = std::nullopt;
};

/// Marker shapes; both are polygons, so MSAA smooths their edges.
enum class GlMarkerShape { disc, square };

/// Screen-aligned markers of one style at several points.
struct GlMarkers {
  /// Centres, world coordinates; all finite.
  std::vector<Vec3> points;
  GlMarkerShape shape = GlMarkerShape::disc;
  /// Diameter (disc) or side (square) in output pixels; > 0.
  double size_px = 6.0;
  GlColor color = GlColor::rgb(0x000000);
  /// Outline colour, centred on the marker's edge; used when edge_width_px > 0.
  GlColor edge_color = GlColor::rgb(0xFFFFFF);
  /// Outline width in output pixels; 0: no outline.
  double edge_width_px = 0.0;
  GlDepth depth = GlDepth::on_top;
};

/// An axis-aligned box in world coordinates.
struct GlBox {
  Vec3 min = Vec3::Zero();
  Vec3 max = Vec3::Zero();
};

/// Everything one 3-D image shows.
struct GlScene {
  std::vector<GlMesh> meshes;
  std::vector<GlPolyline> lines;
  std::vector<GlMarkers> markers;
  /// Where nothing is drawn; alpha 0 gives a transparent background to composite on.
  GlColor background = GlColor::rgb(0xFFFFFF);
  /// Direction toward the light in camera coordinates (x right, y up, z toward the viewer), any
  /// non-zero length: the default is a headlight moved a little up and to the left, so that
  /// surfaces facing the camera still show their shape; (0, 0, 1) is a pure headlight.
  Vec3 light = Vec3(-0.4, 0.5, 1.0);
};

/// Bounding box of every finite point of the scene; throws tptdg::Error if there is none.
GlBox scene_bounds(const GlScene& scene);

/// Throws tptdg::Error (naming the item, e.g. "gl scene: mesh 2: ...") unless every mesh has
/// finite positions, triangles, in-range indices and matching normal/colour counts, every colour
/// is non-NaN, and every width and size is positive and finite.
void validate_scene(const GlScene& scene);

}  // namespace tptdg::render
