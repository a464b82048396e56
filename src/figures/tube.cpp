#include "tube.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <mutex>
#include <thread>

#include "game_panel.hpp"
#include "target3d.hpp"
#include "tptdg/error.hpp"
#include "tptdg/render/cairo_canvas.hpp"

namespace tptdg::figures {
namespace {

using render::Vec3;

// Opacity of the tube: enough to read its shape, little enough to see the lines inside.
constexpr float k_tube_alpha = 0.30f;

double signed_area(const std::vector<Vec2>& loop) {
  double a = 0.0;
  for (std::size_t i = 0; i < loop.size(); ++i) a += cross(loop[i], loop[(i + 1) % loop.size()]);
  return 0.5 * a;
}

// Where the ray from `centre` along +x leaves a closed loop (the crossing with the largest x):
// segment index and fraction along it; if the loop misses the ray, its point of largest x.
std::pair<std::size_t, double> ray_exit(const std::vector<Vec2>& loop, const Vec2& centre) {
  const std::size_t n = loop.size();
  std::pair<std::size_t, double> best{0, 0.0};
  double best_x = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = loop[i];
    const Vec2& b = loop[(i + 1) % n];
    const double da = a.y() - centre.y();
    const double db = b.y() - centre.y();
    if ((da < 0.0) == (db < 0.0) || da == db) continue;
    const double t = da / (da - db);
    const double x = a.x() + t * (b.x() - a.x());
    if (x > centre.x() && x > best_x) {
      best_x = x;
      best = {i, t};
    }
  }
  if (std::isfinite(best_x)) return best;
  for (std::size_t i = 0; i < n; ++i) {
    if (loop[i].x() > best_x) {
      best_x = loop[i].x();
      best = {i, 0.0};
    }
  }
  return best;
}

// The outer loop (largest area) of a barrier curve, counter-clockwise.
std::vector<Vec2> outer_loop(const BarrierCurve& curve) {
  const std::vector<Vec2>* outer = nullptr;
  double best = -1.0;
  for (const auto& loop : curve.loops) {
    const double a = std::abs(signed_area(loop));
    if (loop.size() >= 3 && a > best) {
      best = a;
      outer = &loop;
    }
  }
  if (!outer) throw Error("tube: a barrier curve has no loop of 3 or more points");
  std::vector<Vec2> loop = *outer;
  if (signed_area(loop) < 0.0) std::reverse(loop.begin(), loop.end());
  return loop;
}

// The barrier curve of a pursuer as a ring of `count` points, counter-clockwise, starting where
// the ray from `centre` along +x leaves it, so the rings of consecutive times are parametrised
// alike and the tube does not twist. A curve of one loop keeps barrier_curve's exact points
// (equal arc length, |B| <= 1e-9), turned to start at the point nearest the ray's exit; the outer
// loop of several is resampled at equal arc length from a denser curve.
std::vector<Vec2> ring_of(const Target& target, const Vec2& pursuer, double gamma, int count,
                          const Vec2& centre) {
  const BarrierCurve exact = barrier_curve(target, pursuer, gamma, count);
  if (exact.loops.size() == 1 && exact.loops[0].size() == static_cast<std::size_t>(count)) {
    const std::vector<Vec2> loop = outer_loop(exact);
    const auto [seg, t] = ray_exit(loop, centre);
    const std::size_t start = t < 0.5 ? seg : (seg + 1) % loop.size();
    std::vector<Vec2> out;
    out.reserve(loop.size());
    for (std::size_t k = 0; k < loop.size(); ++k) out.push_back(loop[(start + k) % loop.size()]);
    return out;
  }
  const std::vector<Vec2> loop = outer_loop(barrier_curve(target, pursuer, gamma, 8 * count));
  const std::size_t n = loop.size();
  const auto [seg, t] = ray_exit(loop, centre);
  std::vector<Vec2> path;
  path.reserve(n + 2);
  const Vec2 first = loop[seg] + t * (loop[(seg + 1) % n] - loop[seg]);
  path.push_back(first);
  for (std::size_t k = 1; k <= n; ++k) path.push_back(loop[(seg + k) % n]);
  path.push_back(first);
  std::vector<double> arc(path.size(), 0.0);
  for (std::size_t k = 1; k < path.size(); ++k) arc[k] = arc[k - 1] + (path[k] - path[k - 1]).norm();
  const double length = arc.back();
  std::vector<Vec2> out;
  out.reserve(static_cast<std::size_t>(count));
  std::size_t j = 1;
  for (int i = 0; i < count; ++i) {
    const double s = length * i / count;
    while (j + 1 < arc.size() && arc[j] < s) ++j;
    const double span = arc[j] - arc[j - 1];
    const double f = span > 0.0 ? (s - arc[j - 1]) / span : 0.0;
    out.push_back(path[j - 1] + f * (path[j] - path[j - 1]));
  }
  return out;
}

render::GlPolyline path_line(const std::vector<Vec3>& points, const render::Look& look) {
  render::GlPolyline line;
  line.points = points;
  line.color = gl_color(look.stroke.value_or(render::Color{}));
  line.width_px = 1.6 * look.width_pt;
  render::GlColor faded = line.color;
  faded.a = 0.55f;
  line.hidden_color = faded;
  return line;
}

}  // namespace

TubeData compute_tube(const GamePlay& play, int rings, int points, int threads) {
  if (rings < k_tube_min_rings || rings > k_tube_max_rings) {
    throw Error("tube: rings must be " + std::to_string(k_tube_min_rings) + " to " +
                std::to_string(k_tube_max_rings));
  }
  if (points < k_tube_min_points || points > k_tube_max_points) {
    throw Error("tube: points per ring must be " + std::to_string(k_tube_min_points) + " to " +
                std::to_string(k_tube_max_points));
  }
  const SimulationResult& sim = play.simulation;
  if (!(sim.t_final > 0.0) || sim.trajectory.size() < 2) {
    throw Error("tube: the game ends at t = 0 (" + std::string(to_string(sim.outcome)) +
                "), so there is nothing to stack in time");
  }
  TubeData d;
  d.target = play.target;
  d.gamma = play.speeds.gamma();
  d.outcome = sim.outcome;
  d.t_final = sim.t_final;
  d.t_switch = sim.t_switch;
  d.caption = scenario_caption(play);
  d.title = play.title;
  for (int k = 0; k < rings; ++k) d.times.push_back(sim.t_final * k / (rings - 1));
  if (sim.t_switch) {
    const double ts = *sim.t_switch;
    auto it = std::lower_bound(d.times.begin(), d.times.end(), ts);
    const double tol = 1e-9 * sim.t_final;
    if (it != d.times.end() && std::abs(*it - ts) <= tol) {
      *it = ts;
    } else if (it != d.times.begin() && std::abs(*(it - 1) - ts) <= tol) {
      *(it - 1) = ts;
      --it;
    } else {
      it = d.times.insert(it, ts);
    }
    d.switch_ring = static_cast<std::size_t>(it - d.times.begin());
    d.evader_at_switch = state_at(sim, ts).evader;
  }
  for (const TrajectorySample& row : sim.trajectory) {
    d.pursuer.emplace_back(row.state.pursuer.x(), row.state.pursuer.y(), row.t);
    d.evader.emplace_back(row.state.evader.x(), row.state.evader.y(), row.t);
  }

  // Rings are independent (closed-form barrier curves and projections, thread safe): share them
  // out one at a time; the result does not depend on the thread count.
  d.rings.assign(d.times.size(), {});
  const Target& target = *play.target;
  const Vec2 centre = target.interior_point();
  const double gamma = d.gamma;
  std::atomic<std::size_t> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto work = [&] {
    try {
      for (std::size_t k = next++; k < d.times.size(); k = next++) {
        const Vec2 xp = state_at(sim, d.times[k]).pursuer;
        d.rings[k] = ring_of(target, xp, gamma, points, centre);
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(error_mutex);
      if (!error) error = std::current_exception();
      next = d.times.size();
    }
  };
  int count = threads > 0 ? threads : static_cast<int>(std::thread::hardware_concurrency());
  count = std::clamp(count, 1, static_cast<int>(d.times.size()));
  std::vector<std::thread> pool;
  for (int t = 1; t < count; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  return d;
}

double signed_distance_to_ring(const std::vector<Vec2>& ring, const Vec2& p) {
  double best = std::numeric_limits<double>::infinity();
  bool inside = false;
  const std::size_t n = ring.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = ring[i];
    const Vec2& b = ring[(i + 1) % n];
    const Vec2 ab = b - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (a + t * ab - p).norm());
    // Even-odd rule.
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < a.x() + (p.y() - a.y()) / (b.y() - a.y()) * (b.x() - a.x())) {
      inside = !inside;
    }
  }
  return inside ? -best : best;
}

std::vector<double> tube_crossings(const TubeData& d) {
  std::vector<double> out;
  std::vector<double> dist;
  for (std::size_t k = 0; k < d.times.size(); ++k) {
    // The evader at the ring's time, interpolated along the recorded (x, y, t) samples.
    const double t = d.times[k];
    auto it = std::lower_bound(d.evader.begin(), d.evader.end(), t,
                               [](const Vec3& s, double v) { return s.z() < v; });
    Vec2 e;
    if (it == d.evader.begin()) {
      e = it->head<2>();
    } else if (it == d.evader.end()) {
      e = d.evader.back().head<2>();
    } else {
      const Vec3& b = *it;
      const Vec3& a = *(it - 1);
      const double f = b.z() > a.z() ? (t - a.z()) / (b.z() - a.z()) : 1.0;
      e = (a + f * (b - a)).head<2>();
    }
    dist.push_back(signed_distance_to_ring(d.rings[k], e));
  }
  for (std::size_t k = 0; k < dist.size(); ++k) {
    if (std::abs(dist[k]) <= 1e-9) {
      if (out.empty() || out.back() != d.times[k]) out.push_back(d.times[k]);
      continue;
    }
    if (k + 1 < dist.size() && std::abs(dist[k + 1]) > 1e-9 && (dist[k] < 0.0) != (dist[k + 1] < 0.0)) {
      const double f = dist[k] / (dist[k] - dist[k + 1]);
      out.push_back(d.times[k] + f * (d.times[k + 1] - d.times[k]));
    }
  }
  return out;
}

render::GlMesh tube_mesh(const TubeData& d, const render::GlColor& color) {
  std::vector<std::vector<Vec3>> rings;
  for (std::size_t k = 0; k < d.rings.size(); ++k) {
    std::vector<Vec3> ring;
    for (const Vec2& p : d.rings[k]) ring.emplace_back(p.x(), p.y(), d.times[k]);
    rings.push_back(std::move(ring));
  }
  render::GlMesh mesh = render::make_tube(rings);
  mesh.color = color;
  mesh.material.specular = 0.15f;
  return mesh;
}

View3dOptions tube_view_defaults() {
  View3dOptions o;
  o.azimuth_deg = -60.0;
  o.elevation_deg = 22.0;
  return o;
}

View3dContent tube_content(const TubeData& d, const render::Style& style) {
  View3dContent c;
  const render::Look& barrier = style.role("barrier");
  const render::Color barrier_color = barrier.stroke.value_or(render::Color{1, 0, 0, 1});
  render::GlColor tube_color = gl_color(barrier_color);
  tube_color.a = k_tube_alpha;

  render::Rect xy;
  for (const auto& ring : d.rings) {
    for (const Vec2& p : ring) xy.add(p);
  }
  for (const Vec3& p : d.pursuer) xy.add(p.head<2>());
  for (const Vec3& p : d.evader) xy.add(p.head<2>());
  xy.add(d.target->bounding_box().first);
  xy.add(d.target->bounding_box().second);
  xy = xy.expanded(0.03 * std::max(xy.width(), xy.height()));
  c.box.min = Vec3(xy.min.x(), xy.min.y(), 0.0);
  c.box.max = Vec3(xy.max.x(), xy.max.y(), d.t_final);
  c.box_aspect = Vec3(xy.width(), xy.height(), 0.9 * std::max(xy.width(), xy.height()));

  // Lines and markers first in the list; the translucent tube goes last among the meshes.
  // The target at the base (where the game starts) and, fainter, at the top (where it ends).
  const render::Look& target = style.role("target");
  for (auto& line : target_outlines(*d.target, 0.0, style)) c.scene.lines.push_back(std::move(line));
  for (auto& line : target_outlines(*d.target, d.t_final, style)) {
    line.color.a = 0.45f;
    line.width_px *= 0.7;
    line.hidden_color->a = 0.25f;
    c.scene.lines.push_back(std::move(line));
  }
  c.scene.meshes.push_back(target_patch(*d.target, 0.0, render::GlColor::rgb(0xC8C8C8)));
  auto ring_line = [&](std::size_t k, double width_pt, const render::GlColor& color) {
    render::GlPolyline line;
    for (const Vec2& p : d.rings[k]) line.points.emplace_back(p.x(), p.y(), d.times[k]);
    line.closed = true;
    line.color = color;
    line.width_px = width_pt;
    render::GlColor faded = color;
    faded.a = 0.45f;
    line.hidden_color = faded;
    return line;
  };
  const render::GlColor barrier_gl = gl_color(barrier_color);
  c.scene.lines.push_back(ring_line(0, 1.2 * barrier.width_pt, barrier_gl));
  c.scene.lines.push_back(ring_line(d.rings.size() - 1, 0.8 * barrier.width_pt, barrier_gl));
  const render::Look& crossing = style.role("crossing");
  if (d.switch_ring) {
    c.scene.lines.push_back(ring_line(*d.switch_ring, 1.2 * barrier.width_pt,
                                      gl_color(crossing.stroke.value_or(render::Color{}))));
  }
  const render::Look& pursuer_path = style.role("pursuer_path");
  const render::Look& evader_path = style.role("evader_path");
  c.scene.lines.push_back(path_line(d.pursuer, pursuer_path));
  c.scene.lines.push_back(path_line(d.evader, evader_path));
  // On top: the markers sit on lines inside the tube, which its near wall would hide.
  c.scene.markers.push_back(gl_marker(d.pursuer.front(), style.role("pursuer_start"), render::GlDepth::on_top));
  c.scene.markers.push_back(gl_marker(d.evader.front(), style.role("evader_start"), render::GlDepth::on_top));
  c.scene.markers.push_back(gl_marker(d.pursuer.back(), style.role("pursuer_final"), render::GlDepth::on_top));
  if (d.t_switch) {
    c.scene.markers.push_back(gl_marker(Vec3(d.evader_at_switch.x(), d.evader_at_switch.y(), *d.t_switch),
                                     crossing, render::GlDepth::on_top));
  }
  c.scene.meshes.push_back(tube_mesh(d, tube_color));
  c.prepare = sort_translucent_meshes;

  c.axis_titles = {"<i>x</i>", "<i>y</i>", "<i>t</i>"};
  render::Look patch;
  patch.stroke = std::nullopt;
  patch.fill = barrier_color.with_alpha(0.45);
  c.legend.push_back({"Barrier for <i>x</i><sub>P</sub>(<i>t</i>)", patch, render::SampleKind::patch});
  const render::Look ring0 = stroke_look(barrier_color, 1.2 * barrier.width_pt);
  c.legend.push_back({"Barrier at <i>t</i> = 0, <i>t</i><sub>f</sub>", ring0, render::SampleKind::line});
  render::Look pl = pursuer_path;
  pl.width_pt *= 1.6;
  pl.dash_pt.clear();
  render::Look el = evader_path;
  el.width_pt *= 1.6;
  el.dash_pt.clear();
  c.legend.push_back({"Pursuer", pl, render::SampleKind::line});
  c.legend.push_back({"Pursuer", legend_marker(style.role("pursuer_start")), render::SampleKind::marker});
  c.legend.push_back({"Evader", el, render::SampleKind::line});
  c.legend.push_back({"Evader", legend_marker(style.role("evader_start")), render::SampleKind::marker});
  if (d.t_switch) {
    const render::Look sl = stroke_look(crossing.stroke, 1.2 * barrier.width_pt);
    c.legend.push_back({"Barrier crossed at <i>t</i><sub>s</sub>", sl, render::SampleKind::line});
    c.legend.push_back({"Barrier crossed at <i>t</i><sub>s</sub>", legend_marker(crossing), render::SampleKind::marker});
  }
  c.legend.push_back({"Target (at <i>t</i> = 0)", target, render::SampleKind::line});
  c.caption = d.caption;
  return c;
}

Figure3d tube_figure(const TubeData& data, const render::Style& style, const View3dOptions& options,
                     int width, int height, render::GlCanvas* canvas) {
  return compose_view3d(tube_content(data, style), style, options, width, height, canvas);
}

render::Image render_tube(const TubeData& data, const render::Style& style,
                          const View3dOptions& options, int width, int height,
                          render::GlCanvas* canvas) {
  const Figure3d f = tube_figure(data, style, options, width, height, canvas);
  return render::render_image(f.figure, style, f.output);
}

}  // namespace tptdg::figures
