#pragma once
/// \file
/// A matplotlib-style 3-D axes box: the three back panes (the ones behind the data for this
/// view) with grid lines, the three axis edges with tick marks, and the world anchors where 2-D
/// tick and axis labels go (the canvas draws no text; project the anchors with GlView::project).

#include <array>
#include <vector>

#include "tptdg/render/gl_camera.hpp"
#include "tptdg/render/gl_scene.hpp"

namespace tptdg::render {

/// Tick values per axis, world units; values outside the box are ignored.
struct GlAxisTicks {
  std::vector<double> x;
  std::vector<double> y;
  std::vector<double> z;
};

/// Looks of the axes box.
struct GlAxesStyle {
  /// Fill the back panes (flat, unlit).
  bool panes = true;
  GlColor pane_color = GlColor::rgb(0xF2F2F2);
  /// Outlines of the back panes.
  GlColor pane_edge_color = GlColor::rgb(0xB0B0B0);
  double pane_edge_width_px = 0.8;
  GlColor grid_color = GlColor::rgb(0xD6D6D6);
  double grid_width_px = 0.8;
  /// The three axis edges and their tick marks.
  GlColor axis_color = GlColor::rgb(0x000000);
  double axis_width_px = 1.0;
  /// Tick mark length as a fraction of the scaled box's largest side.
  double tick_length = 0.025;
  /// Tick label anchors sit this many tick lengths out from the axis edge.
  double label_offset = 2.5;
  /// Axis title anchors sit this many tick lengths out from the middle of the axis edge.
  double title_offset = 7.0;
};

/// One tick of an axis: its value, the point on the axis edge, and where its label goes.
struct GlTickAnchor {
  double value = 0.0;
  Vec3 position = Vec3::Zero();
  /// Out from the edge, away from the box; a label's nearest side or corner goes at
  /// project(label_position) (right-align it if that lies left of project(position), etc.).
  Vec3 label_position = Vec3::Zero();
};

/// The edge an axis is drawn on, its ticks and its title anchor.
struct GlAxisGuide {
  Vec3 edge_start = Vec3::Zero();
  Vec3 edge_end = Vec3::Zero();
  std::vector<GlTickAnchor> ticks;
  /// Where the axis title goes (beyond the tick labels, at the middle of the edge).
  Vec3 title_position = Vec3::Zero();
};

/// Panes, lines and label anchors of an axes box; add them to a scene with add_axes(). Panes and
/// lines are backdrop (GlMesh::backdrop, GlDepth::backdrop): back panes lie behind everything in
/// the box, so they are drawn first and never hide data or show through it.
struct GlAxes {
  std::vector<GlMesh> panes;
  std::vector<GlPolyline> lines;
  /// x, y and z.
  std::array<GlAxisGuide, 3> guides;
};

/// Builds the axes box of `box` for `view` (make it with GlCamera::bounds = box so the box, not the
/// data, sets the framing; the axes then do not move it). Which panes are at the back and which
/// vertical edge carries z (the leftmost in the image) follow from the view. Throws tptdg::Error if
/// the box is not finite with min < max on every axis, or a style width or length is not > 0.
GlAxes make_axes_box(const GlBox& box, const GlAxisTicks& ticks, const GlView& view,
                     const GlAxesStyle& style = {});

/// Puts the panes before the scene's meshes (drawn first) and appends the lines.
void add_axes(GlScene& scene, const GlAxes& axes);

}  // namespace tptdg::render
