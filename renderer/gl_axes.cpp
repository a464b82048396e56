#include "tptdg/render/gl_axes.hpp"

#include <cmath>
#include <string>

#include "tptdg/error.hpp"

namespace tptdg::render {
namespace {

GlPolyline segment(const Vec3& a, const Vec3& b, const GlColor& color, double width_px) {
  GlPolyline line;
  line.points = {a, b};
  line.color = color;
  line.width_px = width_px;
  line.depth = GlDepth::backdrop;
  return line;
}

bool inside(double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; }

// A flat quad in the plane `axis` = `at`, spanning the box on the other two axes.
GlMesh pane(const GlBox& box, int axis, double at, const GlColor& color) {
  const int u = (axis + 1) % 3;
  const int v = (axis + 2) % 3;
  GlMesh mesh;
  for (int k = 0; k < 4; ++k) {
    Vec3 p;
    p[axis] = at;
    p[u] = (k == 1 || k == 2) ? box.max[u] : box.min[u];
    p[v] = (k >= 2) ? box.max[v] : box.min[v];
    mesh.positions.push_back(p);
  }
  mesh.triangles = {0, 1, 2, 0, 2, 3};
  mesh.color = color;
  mesh.lit = false;
  mesh.backdrop = true;
  return mesh;
}

}  // namespace

GlAxes make_axes_box(const GlBox& box, const GlAxisTicks& ticks, const GlView& view,
                     const GlAxesStyle& style) {
  if (!(box.min.allFinite() && box.max.allFinite() && (box.min.array() < box.max.array()).all())) {
    throw Error("gl axes: box must be finite with min < max on every axis");
  }
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(style.pane_edge_width_px) || !positive(style.grid_width_px) ||
      !positive(style.axis_width_px) || !positive(style.tick_length) ||
      !std::isfinite(style.label_offset) || !std::isfinite(style.title_offset)) {
    throw Error("gl axes: style widths and tick_length must be > 0, offsets finite");
  }
  const Vec3& lo = box.min;
  const Vec3& hi = box.max;
  const Vec3 centre = 0.5 * (lo + hi);
  const Vec3& s = view.scale();
  const double tick_model = style.tick_length * s.cwiseProduct(hi - lo).maxCoeff();
  // A tick mark along +-axis i, in world units: the same length on screen whatever the scaling.
  auto tick_vector = [&](int i, double sign) {
    Vec3 t = Vec3::Zero();
    t[i] = sign * tick_model / s[i];
    return t;
  };
  // For each axis, the pane farther from the camera is at the back; the near side is the front.
  Vec3 back;
  Vec3 front;
  for (int i = 0; i < 3; ++i) {
    // Seen exactly along an axis (a top view), put the axes at the low sides, like a 2-D plot.
    const bool camera_high = view.eye_position()[i] - centre[i] > 1e-9 * (hi[i] - lo[i]);
    back[i] = camera_high ? lo[i] : hi[i];
    front[i] = camera_high ? hi[i] : lo[i];
  }
  const std::array<const std::vector<double>*, 3> values{&ticks.x, &ticks.y, &ticks.z};

  GlAxes axes;
  for (int axis = 0; axis < 3; ++axis) {
    if (style.panes) axes.panes.push_back(pane(box, axis, back[axis], style.pane_color));
    // Grid lines across the pane, one per tick of each in-plane axis.
    for (int other : {(axis + 1) % 3, (axis + 2) % 3}) {
      const int third = 3 - axis - other;
      for (double value : *values[static_cast<std::size_t>(other)]) {
        if (!inside(value, lo[other], hi[other])) continue;
        Vec3 a;
        a[axis] = back[axis];
        a[other] = value;
        a[third] = lo[third];
        Vec3 b = a;
        b[third] = hi[third];
        axes.lines.push_back(segment(a, b, style.grid_color, style.grid_width_px));
      }
    }
    GlPolyline outline;
    for (const Vec3& p : pane(box, axis, back[axis], style.pane_color).positions) {
      outline.points.push_back(p);
    }
    outline.closed = true;
    outline.color = style.pane_edge_color;
    outline.width_px = style.pane_edge_width_px;
    outline.depth = GlDepth::backdrop;
    axes.lines.push_back(outline);
  }

  // x and y run along the floor (the back z pane) on its front edges; ticks point outward.
  auto make_guide = [&](int axis, const Vec3& start, const Vec3& tick) {
    GlAxisGuide guide;
    guide.edge_start = start;
    guide.edge_end = start;
    guide.edge_end[axis] = hi[axis];
    axes.lines.push_back(segment(guide.edge_start, guide.edge_end, style.axis_color,
                                 style.axis_width_px));
    for (double value : *values[static_cast<std::size_t>(axis)]) {
      if (!inside(value, lo[axis], hi[axis])) continue;
      GlTickAnchor anchor;
      anchor.value = value;
      anchor.position = start;
      anchor.position[axis] = value;
      anchor.label_position = anchor.position + style.label_offset * tick;
      axes.lines.push_back(segment(anchor.position, anchor.position + tick, style.axis_color,
                                   style.axis_width_px));
      guide.ticks.push_back(anchor);
    }
    guide.title_position = 0.5 * (guide.edge_start + guide.edge_end) + style.title_offset * tick;
    return guide;
  };
  axes.guides[0] = make_guide(0, Vec3(lo.x(), front.y(), back.z()),
                              tick_vector(1, front.y() > back.y() ? 1.0 : -1.0));
  axes.guides[1] = make_guide(1, Vec3(front.x(), lo.y(), back.z()),
                              tick_vector(0, front.x() > back.x() ? 1.0 : -1.0));
  // z runs up the vertical edge that is leftmost in the image; its ticks point out along x or y,
  // whichever goes more to the left on screen.
  Vec3 z_start;
  double leftmost = 1e300;
  for (int k = 0; k < 4; ++k) {
    const Vec3 p((k & 1) ? hi.x() : lo.x(), (k & 2) ? hi.y() : lo.y(), lo.z());
    const double x = view.project(Vec3(p.x(), p.y(), centre.z())).x;
    if (x < leftmost - 1e-9) {
      leftmost = x;
      z_start = p;
    }
  }
  const Vec3 tx = tick_vector(0, z_start.x() == hi.x() ? 1.0 : -1.0);
  const Vec3 ty = tick_vector(1, z_start.y() == hi.y() ? 1.0 : -1.0);
  const Vec3 mid(z_start.x(), z_start.y(), centre.z());
  const bool use_x = view.project(mid + tx).x <= view.project(mid + ty).x;
  axes.guides[2] = make_guide(2, z_start, use_x ? tx : ty);
  return axes;
}

void add_axes(GlScene& scene, const GlAxes& axes) {
  scene.meshes.insert(scene.meshes.begin(), axes.panes.begin(), axes.panes.end());
  scene.lines.insert(scene.lines.end(), axes.lines.begin(), axes.lines.end());
}

}  // namespace tptdg::render
