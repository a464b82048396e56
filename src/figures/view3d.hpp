#pragma once
// A 3-D view as a figure: an OSMesa render of a GlScene inside a matplotlib-style axes box, under
// 2-D labels drawn by the Cairo canvas in the style's fonts (tick labels, axis titles, a colour
// bar, a legend, the title and the caption). Shared by the value landscape (landscape.hpp), the
// barrier tube (tube.hpp) and the game in space (game3d.hpp); they build the 3-D content, this
// lays it out and renders it.

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tptdg/render/cairo_canvas.hpp"
#include "tptdg/render/figure.hpp"
#include "tptdg/render/gl_camera.hpp"
#include "tptdg/render/gl_canvas.hpp"
#include "tptdg/render/gl_scene.hpp"
#include "tptdg/render/style.hpp"

namespace tptdg::figures {

/// How a 3-D view is looked at and captioned.
struct View3dOptions {
  /// Camera azimuth, degrees counter-clockwise from +x about +z (matplotlib's view_init); finite.
  double azimuth_deg = -60.0;
  /// Camera elevation above the x-y plane, degrees, in [-90, 90] (90: straight down).
  double elevation_deg = 30.0;
  /// Fit the box's bounding sphere, with label margins wide enough for every azimuth at this
  /// elevation (probed every 30 degrees), so the scale and framing are the same for every
  /// azimuth: for turning-camera animations. false: the box and its labels fill the image as
  /// tightly as they fit at this angle.
  bool steady = false;
  /// Panel title (Pango markup); empty: none.
  std::string title;
  /// Figure caption (Pango markup); unset: the view's default (the scenario line); "": none.
  std::optional<std::string> caption;
  /// A size name of the style for the physical width the labels are laid out at ("column");
  /// empty: the style's default size. Narrower when that would show text below
  /// render::k_min_text_px at the image's width (render::legible_width_pt), unless the larger
  /// text then leaves no room for the box.
  std::string size;
};

/// Throws tptdg::Error unless the azimuth is finite and the elevation is finite and in [-90, 90]
/// (naming --azimuth / --elevation).
void validate(const View3dOptions& options);

/// A vertical colour bar right of the box: the colour map over [min, max], ticked, with a label
/// above and one below (e.g. which player wins at each end).
struct ColorBar3d {
  std::vector<render::GlColorStop> stops;  ///< as for GlMesh::colormap
  double min = 0.0;                        ///< value at the bottom; < max
  double max = 1.0;                        ///< value at the top
  std::string top_label;                   ///< markup above the bar; may be empty
  std::string bottom_label;                ///< markup below the bar; may be empty
};

/// One legend row: its label (markup) and what its sample shows, in the 2-D look `look`.
struct LegendEntry3d {
  std::string label;
  render::Look look;
  render::SampleKind kind = render::SampleKind::line;
};

/// What a 3-D view shows, in world coordinates, before a camera is chosen.
struct View3dContent {
  render::GlScene scene;       ///< the data (meshes, lines, markers); the axes box is added
  render::GlBox box;           ///< the axes box: frames the view, carries ticks; min < max
  /// Relative extents of the box as drawn (matplotlib's set_box_aspect).
  render::Vec3 box_aspect = render::Vec3(1.0, 1.0, 0.6);
  /// Axis titles (markup): x, y, z.
  std::array<std::string, 3> axis_titles;
  std::optional<ColorBar3d> colorbar;
  /// Rows of a legend at the upper right (right of the box); empty: no legend.
  std::vector<LegendEntry3d> legend;
  /// The caption used when View3dOptions::caption is unset (markup).
  std::string caption;
  /// Called with the final scene (axes included) and view just before rendering, e.g. to sort a
  /// translucent mesh's triangles back to front for this camera; may be empty.
  std::function<void(render::GlScene&, const render::GlView&)> prepare;
};

/// A 3-D view laid out and rendered at one pixel size.
struct Figure3d {
  /// One panel without 2-D axes: the 3-D render as a raster layer under the labels. Draw it with
  /// render_image / render_file and `output` (PNG; SVG and PDF embed the raster under vector text).
  render::Figure figure;
  /// The pixel size (both width_px and height_px set).
  render::RenderOptions output;
  /// World to output-image pixels: the projection the 3-D layer was rendered with, in the
  /// coordinates of the final image (the raster covers the whole image, 1:1).
  render::GlView view;
};

/// The pixel size of a 3-D view: width and height as given; only one: the other at 4:3; neither:
/// the style size's width at `output.dpi` (default the style's page dpi), 4:3. Throws
/// tptdg::Error for a size outside 1..16384 px.
std::pair<int, int> view3d_pixel_size(const render::Style& style, const std::string& size,
                                      const render::RenderOptions& output);

/// Lays out and renders `content` at width x height pixels. The labels sit beside the box's edges
/// where the camera sees them; ticks are thinned until their labels do not collide, axis titles
/// pushed out until they clear the tick labels, and the margins grown until every label lies in
/// the image. An axis seen end-on (z from straight above) gets no labels. Deterministic. `canvas`
/// (may be null: a temporary one) is reused across frames. Throws tptdg::Error for bad options,
/// a bad size, or an image too small for its labels.
Figure3d compose_view3d(const View3dContent& content, const render::Style& style,
                        const View3dOptions& options, int width, int height,
                        render::GlCanvas* canvas = nullptr);

/// A 2-D look that strokes in `color` at `width_pt` and fills nothing.
render::Look stroke_look(const std::optional<render::Color>& color, double width_pt);

/// Markers drawn in 3-D are this much larger than the style's 2-D markers (they sit on busier
/// ground); legend samples of them use the same factor.
inline constexpr double k_marker_scale_3d = 1.4;

/// A GL marker at `at` in a style's marker look (a circle, or a square for square looks; size and
/// outline in points, as View3dContent wants).
render::GlMarkers gl_marker(const render::Vec3& at, const render::Look& look, render::GlDepth depth);

/// The legend look of a gl_marker: the shape as drawn (circle or square), the size as drawn.
render::Look legend_marker(render::Look look);

/// Orders the triangles of every translucent mesh of `scene` (not a backdrop, not colour-mapped,
/// with its colour's or some vertex colour's alpha below 1) back to front for `view`, so that
/// blending shows the far wall through the near one (the canvas blends translucent meshes after
/// the opaque ones, without depth writes); for View3dContent::prepare.
void sort_translucent_meshes(render::GlScene& scene, const render::GlView& view);

/// A style colour as a GL colour.
render::GlColor gl_color(const render::Color& color);

}  // namespace tptdg::figures
