#include "landscape.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <mutex>
#include <thread>

#include "game_panel.hpp"
#include "target3d.hpp"
#include "tptdg/apollonius.hpp"
#include "tptdg/error.hpp"
#include "tptdg/render/cairo_canvas.hpp"

namespace tptdg::figures {
namespace {

using render::Vec3;

constexpr double k_nan = std::numeric_limits<double>::quiet_NaN();
// On top: a start marker sits on the surface, which would half hide it where it is steep.
constexpr render::GlDepth k_start_depth = render::GlDepth::on_top;

// RdBu (ColorBrewer): deep colours far from the barrier, light ones next to it, so the sign step
// at 0 stays a clear change of hue.
constexpr render::GlColor k_attack_far = render::GlColor::rgb(0xB2182B);
constexpr render::GlColor k_attack_near = render::GlColor::rgb(0xF4A582);
constexpr render::GlColor k_capture_near = render::GlColor::rgb(0x92C5DE);
constexpr render::GlColor k_capture_far = render::GlColor::rgb(0x2166AC);
// The target seen through its hole in the surface, on the floor of the box.
constexpr render::GlColor k_target_fill = render::GlColor::rgb(0xC8C8C8);

bool in_box(const Vec3& p, const render::GlBox& box) {
  return p.x() >= box.min.x() && p.x() <= box.max.x() && p.y() >= box.min.y() && p.y() <= box.max.y();
}

// Keeps what lies over the grid (a scenario's `figure: bounds` may cut the barrier or the
// target): points outside break the line; false if nothing is left.
bool clip_to_box(render::GlPolyline& line, const render::GlBox& box) {
  bool any = false;
  bool all = true;
  for (Vec3& p : line.points) {
    if (in_box(p, box)) {
      any = true;
    } else {
      all = false;
      p = Vec3::Constant(k_nan);
    }
  }
  if (!all && line.closed) {
    // An open line now: start it just after a gap so the pieces join up in order.
    const auto gap = std::find_if(line.points.begin(), line.points.end(),
                                  [](const Vec3& p) { return !std::isfinite(p.x()); });
    std::rotate(line.points.begin(), gap, line.points.end());
    line.closed = false;
  }
  return any;
}

}  // namespace

render::Rect landscape_extent(const GamePlay& play) {
  render::Rect r;
  for (const Vec2& p : play.barrier.points()) r.add(p);
  const auto& box = play.target->bounding_box();
  r.add(box.first);
  r.add(box.second);
  r.add(play.start.pursuer);
  r.add(play.start.evader);
  const double margin = 0.12 * std::max(r.width(), r.height());
  return r.expanded(margin);
}

LandscapeData compute_landscape(const GamePlay& play, int grid,
                                const std::optional<render::Rect>& extent, int threads) {
  if (grid < k_landscape_min_grid || grid > k_landscape_max_grid) {
    throw Error("--grid " + std::to_string(grid) + ": the value grid needs " +
                std::to_string(k_landscape_min_grid) + " to " +
                std::to_string(k_landscape_max_grid) + " nodes per side");
  }
  const render::Rect r = extent.value_or(landscape_extent(play));
  if (!(std::isfinite(r.min.x()) && std::isfinite(r.min.y()) && std::isfinite(r.max.x()) &&
        std::isfinite(r.max.y()) && r.min.x() < r.max.x() && r.min.y() < r.max.y())) {
    throw Error("landscape: the extent must be finite with xmin < xmax and ymin < ymax");
  }
  LandscapeData d;
  d.target = play.target;
  d.pursuer = play.start.pursuer;
  d.evader = play.start.evader;
  d.gamma = play.speeds.gamma();
  d.barrier = play.barrier;
  d.caption = scenario_caption(play);
  d.title = play.title;
  d.grid = render::GlGrid{r.min.x(), r.max.x(), r.min.y(), r.max.y(), grid, grid, {}};
  const std::size_t n = static_cast<std::size_t>(grid) * static_cast<std::size_t>(grid);
  d.grid.z.assign(n, k_nan);
  d.h.assign(n, k_nan);

  const Target& target = *play.target;
  const double gamma = d.gamma;
  const Vec2 xp = d.pursuer;
  const render::GlGrid& g = d.grid;
  std::atomic<int> next_row{0};
  std::atomic<int> failed{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  // Rows are handed out one at a time (attack rows cost more than capture rows); each node is
  // computed on its own, so the values do not depend on which thread did which row.
  auto work = [&] {
    try {
      int my_failed = 0;
      for (int j = next_row++; j < grid; j = next_row++) {
        const double y = g.y_min + (g.y_max - g.y_min) * j / (grid - 1);
        for (int i = 0; i < grid; ++i) {
          const double x = g.x_min + (g.x_max - g.x_min) * i / (grid - 1);
          const std::size_t k = static_cast<std::size_t>(j) * grid + i;
          const Vec2 xe(x, y);
          d.h[k] = target.h(xe);
          if (!(d.h[k] > 0.0)) continue;
          bool ok = true;
          d.grid.z[k] = signed_value(target, xp, xe, gamma, &ok);
          my_failed += ok ? 0 : 1;
        }
      }
      failed += my_failed;
    } catch (...) {
      std::lock_guard<std::mutex> lock(error_mutex);
      if (!error) error = std::current_exception();
      next_row = grid;
    }
  };
  int count = threads > 0 ? threads : static_cast<int>(std::thread::hardware_concurrency());
  count = std::clamp(count, 1, grid);
  std::vector<std::thread> pool;
  for (int t = 1; t < count; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);

  d.failed_cells = failed;
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (std::size_t k = 0; k < n; ++k) {
    if (!(d.h[k] > 0.0)) ++d.inside_cells;
    if (std::isfinite(d.grid.z[k])) {
      lo = std::min(lo, d.grid.z[k]);
      hi = std::max(hi, d.grid.z[k]);
    }
  }
  if (!std::isfinite(lo)) throw Error("landscape: no grid node lies outside the target; widen the extent");
  d.min_value = lo;
  d.max_value = hi;
  d.start_value = signed_value(target, xp, d.evader, gamma);
  return d;
}

render::GlMesh landscape_mesh(const LandscapeData& d) {
  const render::GlGrid& g = d.grid;
  const int nx = g.nx;
  const int ny = g.ny;
  const std::size_t n = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);
  if (nx < 2 || ny < 2 || g.z.size() != n || d.h.size() != n) {
    throw Error("landscape mesh: the grid and its h values do not match");
  }
  render::GlMesh mesh;
  auto node_xy = [&](std::size_t k) {
    const int i = static_cast<int>(k % static_cast<std::size_t>(nx));
    const int j = static_cast<int>(k / static_cast<std::size_t>(nx));
    return Vec2(g.x_min + (g.x_max - g.x_min) * i / (nx - 1),
                g.y_min + (g.y_max - g.y_min) * j / (ny - 1));
  };
  auto add_vertex = [&](const Vec2& p, double z) {
    mesh.positions.emplace_back(p.x(), p.y(), z);
    mesh.values.push_back(z);
    return static_cast<std::uint32_t>(mesh.positions.size() - 1);
  };
  constexpr std::uint32_t k_none = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> node_vertex(n, k_none);
  // Cut points, one per grid edge: along +x, along +y and along the cell diagonal from node k.
  std::vector<std::uint32_t> cut_x(n, k_none), cut_y(n, k_none), cut_d(n, k_none);
  const std::size_t sx = 1;
  const std::size_t sy = static_cast<std::size_t>(nx);
  auto vertex_of = [&](std::size_t k) {
    if (node_vertex[k] == k_none) node_vertex[k] = add_vertex(node_xy(k), g.z[k]);
    return node_vertex[k];
  };
  const Target& target = *d.target;
  // The boundary between an inside node a and an outside node b, by bisection on h along the
  // edge; the evader there has reached the target, so the value is -|xE - xP| (Va = |x† - xP|
  // with x† = xE).
  auto cut_of = [&](std::size_t a, std::size_t b) {
    const std::size_t lo = std::min(a, b);
    const std::size_t hi = std::max(a, b);
    std::vector<std::uint32_t>& table = hi - lo == sx ? cut_x : hi - lo == sy ? cut_y : cut_d;
    if (table[lo] != k_none) return table[lo];
    const Vec2 pa = node_xy(a);
    const Vec2 pb = node_xy(b);
    double t_in = 0.0;
    double t_out = 1.0;
    for (int it = 0; it < 40; ++it) {
      const double t = 0.5 * (t_in + t_out);
      if (target.h(pa + t * (pb - pa)) > 0.0) {
        t_out = t;
      } else {
        t_in = t;
      }
    }
    const Vec2 p = pa + t_out * (pb - pa);
    table[lo] = add_vertex(p, -(p - d.pursuer).norm());
    return table[lo];
  };
  auto inside = [&](std::size_t k) { return !(d.h[k] > 0.0); };
  auto failed = [&](std::size_t k) { return !inside(k) && !std::isfinite(g.z[k]); };
  auto triangle = [&](std::size_t a, std::size_t b, std::size_t c) {
    const std::size_t v[3] = {a, b, c};
    if (failed(a) || failed(b) || failed(c)) return;
    std::uint32_t poly[4];
    int count = 0;
    // Sutherland-Hodgman against h > 0: keep outside corners, add the cut on each crossing edge.
    for (int e = 0; e < 3; ++e) {
      const std::size_t p = v[e];
      const std::size_t q = v[(e + 1) % 3];
      if (!inside(p)) poly[count++] = vertex_of(p);
      if (inside(p) != inside(q)) poly[count++] = inside(p) ? cut_of(p, q) : cut_of(q, p);
    }
    for (int k = 1; k + 1 < count; ++k) {
      mesh.triangles.insert(mesh.triangles.end(), {poly[0], poly[k], poly[k + 1]});
    }
  };
  for (int j = 0; j + 1 < ny; ++j) {
    for (int i = 0; i + 1 < nx; ++i) {
      const std::size_t k00 = static_cast<std::size_t>(j) * sy + static_cast<std::size_t>(i);
      const std::size_t k10 = k00 + sx;
      const std::size_t k01 = k00 + sy;
      const std::size_t k11 = k01 + sx;
      triangle(k00, k10, k11);
      triangle(k00, k11, k01);
    }
  }
  if (mesh.triangles.empty()) throw Error("landscape mesh: no cell lies outside the target");
  return mesh;
}

std::vector<render::GlColorStop> landscape_colormap(double min_value, double max_value) {
  const double lo = std::min(min_value, -1e-9);
  const double hi = std::max(max_value, 1e-9);
  return {{lo, k_attack_far}, {0.0, k_attack_near}, {0.0, k_capture_near}, {hi, k_capture_far}};
}

render::GlPolyline landscape_contours(const render::GlMesh& mesh, const std::vector<double>& levels) {
  render::GlPolyline out;
  const double nan = k_nan;
  for (double level : levels) {
    for (std::size_t t = 0; t + 2 < mesh.triangles.size(); t += 3) {
      Vec3 cut[3];
      int count = 0;
      for (int e = 0; e < 3; ++e) {
        const std::uint32_t a = mesh.triangles[t + static_cast<std::size_t>(e)];
        const std::uint32_t b = mesh.triangles[t + static_cast<std::size_t>((e + 1) % 3)];
        const double va = mesh.values[a] - level;
        const double vb = mesh.values[b] - level;
        // Half-open test (>= 0 is "above"), so a vertex exactly at the level is counted once.
        if ((va >= 0.0) == (vb >= 0.0)) continue;
        const double f = va / (va - vb);
        cut[count++] = mesh.positions[a] + f * (mesh.positions[b] - mesh.positions[a]);
      }
      if (count == 2) {
        out.points.push_back(cut[0]);
        out.points.push_back(cut[1]);
        out.points.emplace_back(nan, nan, nan);
      }
    }
  }
  return out;
}

View3dOptions landscape_view_defaults() {
  View3dOptions o;
  o.azimuth_deg = -125.0;
  o.elevation_deg = 40.0;
  return o;
}

View3dContent landscape_content(const LandscapeData& d, const render::Style& style) {
  View3dContent c;
  render::GlMesh surface = landscape_mesh(d);
  double z_lo = std::numeric_limits<double>::infinity();
  double z_hi = -z_lo;
  for (const Vec3& p : surface.positions) {
    z_lo = std::min(z_lo, p.z());
    z_hi = std::max(z_hi, p.z());
  }
  z_lo = std::min(z_lo, 0.0);
  z_hi = std::max(z_hi, 0.0);
  const double z_pad = 0.02 * std::max(z_hi - z_lo, 1e-9);
  c.box.min = Vec3(d.grid.x_min, d.grid.y_min, z_lo - z_pad);
  c.box.max = Vec3(d.grid.x_max, d.grid.y_max, z_hi + z_pad);
  const double wx = d.grid.x_max - d.grid.x_min;
  const double wy = d.grid.y_max - d.grid.y_min;
  c.box_aspect = Vec3(wx, wy, 0.6 * std::max(wx, wy));
  surface.colormap = landscape_colormap(z_lo, z_hi);
  surface.material.specular = 0.12f;
  // Thin level lines (not at 0: the barrier is drawn exactly) give the surface's shape.
  {
    const double step = render::nice_step((z_hi - z_lo) / 8.0);
    std::vector<double> levels;
    for (double v : render::ticks_in(z_lo, z_hi, step)) {
      if (v != 0.0) levels.push_back(v);
    }
    render::GlPolyline contours = landscape_contours(surface, levels);
    if (!contours.points.empty()) {
      contours.color = render::GlColor{0.0f, 0.0f, 0.0f, 0.35f};
      contours.width_px = 0.35;
      c.scene.lines.push_back(std::move(contours));
    }
  }
  // The surface's outer edge.
  {
    render::GlPolyline edge;
    const render::GlGrid& g = d.grid;
    auto node = [&](int i, int j) {
      const double z = g.z[static_cast<std::size_t>(j) * static_cast<std::size_t>(g.nx) + static_cast<std::size_t>(i)];
      edge.points.emplace_back(g.x_min + (g.x_max - g.x_min) * i / (g.nx - 1),
                               g.y_min + (g.y_max - g.y_min) * j / (g.ny - 1), std::isfinite(z) ? z : k_nan);
    };
    for (int i = 0; i < g.nx; ++i) node(i, 0);
    for (int j = 1; j < g.ny; ++j) node(g.nx - 1, j);
    for (int i = g.nx - 2; i >= 0; --i) node(i, g.ny - 1);
    for (int j = g.ny - 2; j >= 0; --j) node(0, j);
    edge.color = render::GlColor{0.2f, 0.2f, 0.2f, 1.0f};
    edge.width_px = 0.5;
    c.scene.lines.push_back(std::move(edge));
  }
  c.scene.meshes.push_back(std::move(surface));

  // The barrier curve where the surface crosses zero. Where a fold of the surface hides it, it
  // shows faded, so the whole curve reads.
  const render::Look& barrier = style.role("target");
  for (const auto& loop : d.barrier.loops) {
    render::GlPolyline line;
    for (const Vec2& p : loop) line.points.emplace_back(p.x(), p.y(), 0.0);
    line.closed = true;
    line.color = gl_color(barrier.stroke.value_or(render::Color{}));
    line.width_px = 1.4 * barrier.width_pt;
    render::GlColor faded = line.color;
    faded.a = 0.35f;
    line.hidden_color = faded;
    if (clip_to_box(line, c.box)) c.scene.lines.push_back(std::move(line));
  }
  const render::Look& target = style.role("target");
  for (auto& line : target_outlines(*d.target, c.box.min.z(), style)) {
    line.hidden_color.reset();  // the surface is opaque: what it covers stays covered
    if (clip_to_box(line, c.box)) c.scene.lines.push_back(std::move(line));
  }
  {
    render::GlMesh patch = target_patch(*d.target, c.box.min.z(), k_target_fill);
    std::vector<std::uint32_t> kept;
    for (std::size_t t = 0; t + 2 < patch.triangles.size(); t += 3) {
      if (in_box(patch.positions[patch.triangles[t]], c.box) && in_box(patch.positions[patch.triangles[t + 1]], c.box) &&
          in_box(patch.positions[patch.triangles[t + 2]], c.box)) {
        kept.insert(kept.end(), patch.triangles.begin() + static_cast<std::ptrdiff_t>(t),
                    patch.triangles.begin() + static_cast<std::ptrdiff_t>(t + 3));
      }
    }
    patch.triangles = std::move(kept);
    if (!patch.triangles.empty()) c.scene.meshes.push_back(std::move(patch));
  }
  const render::Look& pursuer = style.role("pursuer_start");
  const render::Look& evader = style.role("evader_start");
  // The pursuer where the evader would stand on it (the tip of the value's cone there).
  const double at_pursuer = signed_value(*d.target, d.pursuer, d.pursuer, d.gamma);
  const Vec3 pursuer_at(d.pursuer.x(), d.pursuer.y(), std::isfinite(at_pursuer) ? at_pursuer : c.box.min.z());
  const bool show_pursuer = in_box(pursuer_at, c.box);
  if (show_pursuer) c.scene.markers.push_back(gl_marker(pursuer_at, pursuer, k_start_depth));
  const Vec3 evader_at(d.evader.x(), d.evader.y(), d.start_value);
  const bool show_evader = std::isfinite(d.start_value) && in_box(evader_at, c.box);
  if (show_evader) c.scene.markers.push_back(gl_marker(evader_at, evader, k_start_depth));

  c.axis_titles = {"<i>x</i>", "<i>y</i>", "±<i>V</i>"};
  ColorBar3d bar;
  bar.stops = landscape_colormap(z_lo, z_hi);
  bar.min = c.box.min.z();
  bar.max = c.box.max.z();
  bar.top_label = "capture: +<i>V</i><sub>c</sub>";
  bar.bottom_label = "attack: −<i>V</i><sub>a</sub>";
  c.colorbar = bar;

  const render::Look line_look = stroke_look(barrier.stroke, 1.4 * barrier.width_pt);
  c.legend.push_back({"Barrier (<i>B</i> = 0)", line_look, render::SampleKind::line});
  c.legend.push_back({"Target (at the base)", target, render::SampleKind::line});
  if (show_pursuer) c.legend.push_back({"<i>x</i><sub>P</sub>(0)", legend_marker(pursuer), render::SampleKind::marker});
  if (show_evader) c.legend.push_back({"<i>x</i><sub>E</sub>(0)", legend_marker(evader), render::SampleKind::marker});
  c.caption = d.caption;
  return c;
}

Figure3d landscape_figure(const LandscapeData& data, const render::Style& style,
                          const View3dOptions& options, int width, int height,
                          render::GlCanvas* canvas) {
  return compose_view3d(landscape_content(data, style), style, options, width, height, canvas);
}

render::Image render_landscape(const LandscapeData& data, const render::Style& style,
                               const View3dOptions& options, int width, int height,
                               render::GlCanvas* canvas) {
  const Figure3d f = landscape_figure(data, style, options, width, height, canvas);
  return render::render_image(f.figure, style, f.output);
}

}  // namespace tptdg::figures
