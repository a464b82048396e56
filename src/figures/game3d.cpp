#include "game3d.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "game_panel.hpp"
#include "game_play.hpp"
#include "tptdg/error.hpp"
#include "tptdg/format.hpp"
#include "tptdg/render/gl_mesh.hpp"
#include "tptdg/strategy.hpp"
#include "tptdg/thinned_trajectory.hpp"

namespace tptdg::figures {
namespace {

using render::Vec3;

// Paths are drawn this much wider than the style's 2-D line width (as the tube's), and faded to
// this opacity where a translucent surface lies in front of them.
constexpr double k_path_scale = 1.6;
constexpr float k_hidden_alpha = 0.5f;

render::GlColor fill_color(const render::Look& look) {
  return gl_color(look.fill.value_or(look.stroke.value_or(render::Color{})));
}

render::GlPolyline path_line(const std::vector<Vec3>& points, const render::Look& look) {
  render::GlPolyline line;
  line.points = points;
  line.color = gl_color(look.stroke.value_or(render::Color{}));
  line.width_px = k_path_scale * look.width_pt;
  render::GlColor faded = line.color;
  faded.a *= k_hidden_alpha;
  line.hidden_color = faded;
  return line;
}

// A legend sample of a path: solid (dashes of 2-D lines are not drawn in 3-D), as wide as drawn.
render::Look path_legend(render::Look look) {
  look.width_pt *= k_path_scale;
  look.dash_pt.clear();
  return look;
}

// A legend patch of a surface: its fill; a translucent one as dense as its near and far walls
// make it look (two layers of its alpha), where the legend shows one layer.
render::Look surface_legend(const render::Look& look) {
  render::Look patch;
  patch.stroke = std::nullopt;
  render::Color fill = look.fill.value_or(look.stroke.value_or(render::Color{}));
  fill.a = 1.0 - (1.0 - fill.a) * (1.0 - fill.a);
  patch.fill = fill;
  return patch;
}

// Appends `mesh` (with normals) to `into` with every vertex in `color`: the translucent surfaces
// share one mesh, so that their triangles are sorted back to front together.
void append(render::GlMesh& into, const render::GlMesh& mesh, const render::GlColor& color) {
  const auto base = static_cast<std::uint32_t>(into.positions.size());
  into.positions.insert(into.positions.end(), mesh.positions.begin(), mesh.positions.end());
  into.normals.insert(into.normals.end(), mesh.normals.begin(), mesh.normals.end());
  into.colors.insert(into.colors.end(), mesh.positions.size(), color);
  for (const std::uint32_t i : mesh.triangles) into.triangles.push_back(base + i);
}

// The sphere |z - centre| = radius (a geodesic sphere of about `vertices` vertices) inside `box`,
// cut exactly at its walls (each triangle clipped against the six planes, Sutherland-Hodgman);
// normals exact. Vertices inside are shared, so the surface shades smoothly.
render::GlMesh sphere_in_box(const Vec3& centre, double radius, const render::GlBox& box, int vertices) {
  const TriangleMesh unit = geodesic_sphere(geodesic_frequency(vertices));
  render::GlMesh out;
  for (const Vec3& n : unit.vertices) {
    out.positions.push_back(centre + radius * n);
    out.normals.push_back(n);
  }
  struct Corner {
    Vec3 p;
    std::uint32_t index;  // into out.positions
  };
  auto add_point = [&](const Vec3& p) {
    out.positions.push_back(p);
    out.normals.push_back((p - centre).normalized());
    return static_cast<std::uint32_t>(out.positions.size() - 1);
  };
  std::vector<Corner> poly, next;
  for (const auto& t : unit.triangles) {
    poly.clear();
    for (const int i : t) poly.push_back({out.positions[static_cast<std::size_t>(i)], static_cast<std::uint32_t>(i)});
    for (int axis = 0; axis < 3 && !poly.empty(); ++axis) {
      for (const double sign : {1.0, -1.0}) {
        // Keep sign * (p[axis] - limit) <= 0: below the max wall, above the min wall.
        const double limit = sign > 0.0 ? box.max[axis] : box.min[axis];
        next.clear();
        for (std::size_t k = 0; k < poly.size(); ++k) {
          const Corner& a = poly[k];
          const Corner& b = poly[(k + 1) % poly.size()];
          const double da = sign * (a.p[axis] - limit);
          const double db = sign * (b.p[axis] - limit);
          if (da <= 0.0) next.push_back(a);
          if ((da <= 0.0) != (db <= 0.0)) {
            const Vec3 p = a.p + (da / (da - db)) * (b.p - a.p);
            next.push_back({p, add_point(p)});
          }
        }
        poly.swap(next);
        if (poly.empty()) break;
      }
    }
    for (std::size_t k = 1; k + 1 < poly.size(); ++k) {
      out.triangles.insert(out.triangles.end(), {poly[0].index, poly[k].index, poly[k + 1].index});
    }
  }
  // Only the vertices the kept triangles use.
  constexpr std::uint32_t unused = ~0u;
  std::vector<std::uint32_t> remap(out.positions.size(), unused);
  render::GlMesh kept;
  for (const std::uint32_t i : out.triangles) {
    if (remap[i] == unused) {
      remap[i] = static_cast<std::uint32_t>(kept.positions.size());
      kept.positions.push_back(out.positions[i]);
      kept.normals.push_back(out.normals[i]);
    }
    kept.triangles.push_back(remap[i]);
  }
  return kept;
}

std::string point_text(const Vec3& p) { return with_minus_signs(format_point(p, 4)); }

// A target's description with the minus signs of its numbers typographic ("semi-axes" keeps its
// hyphen).
std::string description_text(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const bool number = text[i] == '-' && i + 1 < text.size() && (std::isdigit(static_cast<unsigned char>(text[i + 1])) || text[i + 1] == '.');
    out += number ? std::string("−") : std::string(1, text[i]);
  }
  return out;
}

std::string game3d_caption(const Game3dData& d) {
  const GameSolution3& s = d.solution;
  const bool capture = s.game == GameKind::capture;
  std::string out = "Target: " + description_text(d.target->description()) + "; <i>v</i><sub>P</sub> = " +
                    format_number(d.speeds.pursuer, 4) + ", <i>v</i><sub>E</sub> = " +
                    format_number(d.speeds.evader, 4) + " (γ = " + format_number(s.gamma, 4) + "); " +
                    "<i>x</i><sub>P</sub>(0) = " + point_text(d.start.pursuer) +
                    ", <i>x</i><sub>E</sub>(0) = " + point_text(d.start.evader) + "; <i>B</i>(<b><i>x</i></b><sub>0</sub>) = " +
                    with_minus_signs(format_number(s.barrier, 3)) + " (" + (capture ? "capture" : "attack") +
                    " set): the " + to_string(s.winner) + " wins";
  const SimulationResult3& play = d.simulation;
  const bool optimal = d.pursuer_strategy == "optimal" && d.evader_strategy == "optimal";
  const bool as_solved = play.outcome == (capture ? Outcome::capture : Outcome::attack);
  if (optimal && as_solved && play.t_final > 0.0) {
    out += std::string(capture ? ", capturing at <i>x</i>*" : ", reaching <i>x</i><sup>†</sup>") +
           " at <i>t</i> = " + format_number(play.t_final, 3) + " under optimal play";
  } else {
    // As the 2-D caption says it (scenario_caption).
    out += "; pursuer " + describe_strategy(d.pursuer_strategy) + ", evader " + describe_strategy(d.evader_strategy) +
           ": " + to_string(play.outcome) + " at <i>t</i> = " + format_number(play.t_final, 3);
    if (play.t_switch) out += ", barrier crossed at <i>t</i><sub>s</sub> = " + format_number(*play.t_switch, 3);
  }
  return out + ".";
}

// The positions of each player along the kept trajectory.
void set_paths(Game3dData& d) {
  d.pursuer_path.clear();
  d.evader_path.clear();
  for (const TrajectorySample3& row : d.simulation.trajectory) {
    d.pursuer_path.push_back(row.state.pursuer);
    d.evader_path.push_back(row.state.evader);
  }
}

}  // namespace

Game3dData compute_game3d(const Scenario& scenario) {
  if (scenario.dimension() != 3) throw Error("the 3-D game view takes a 3-D scenario (a sphere or an ellipsoid target)");
  scenario.require_complete();
  const auto pursuer = make_strategy<3>(Role::pursuer, scenario.pursuer.strategy);
  const auto evader = make_strategy<3>(Role::evader, scenario.evader.strategy);
  Game3dData d;
  d.pursuer_strategy = scenario.pursuer.strategy;
  d.evader_strategy = scenario.evader.strategy;
  d.target = scenario.target->build3();
  d.start = scenario.state3();
  d.speeds = scenario.speeds();
  d.attack_solver = scenario.attack_solver.value_or(AttackSolver::ipopt);
  d.solution = solve_game(*d.target, d.start, d.speeds, {d.attack_solver, true, scenario.simulation.capture_radius.value_or(0.0)});
  d.target_mesh = target_surface_mesh(*d.target, k_game3d_target_vertices);
  d.barrier_mesh = barrier_surface(*d.target, d.start.pursuer, d.speeds.gamma(), k_game3d_barrier_vertices);
  // The per-step solves of the optimal strategies as the 2-D figures' (game_play.cpp).
  SimulationOptions options = scenario.simulation;
  options.attack_solver = AttackSolver::newton;
  ThinnedTrajectory3 thinned(k_trajectory_tolerance * std::max(d.target->size(), (d.start.evader - d.start.pursuer).norm()));
  d.simulation = simulate(*d.target, d.start, d.speeds, *pursuer, *evader, options,
                          [&](const TrajectorySample3& row) { thinned.add(row); });
  d.simulation.trajectory = thinned.take();
  set_paths(d);
  d.title = scenario.title;
  d.caption = game3d_caption(d);
  return d;
}

Game3dData game3d_at(const Game3dData& d0, double t) {
  const double end = d0.simulation.t_final;
  if (!(end > 0.0)) throw Error("the play ends at t = 0 (the evader starts inside the target): nothing to play out");
  if (!(t >= 0.0 && t <= end)) throw Error("game3d_at: t = " + format_number(t) + " is outside the play [0, " + format_number(end) + "]");
  // Just short of the end, where the players would stand on one point (capture) and the state
  // has no game left to solve.
  Game3dData d = d0;
  d.time = t;
  d.start = state_at(d0.simulation, std::min(t, end * (1.0 - 1e-6)));
  d.solution = solve_game(*d.target, d.start, d.speeds, {d.attack_solver, false, 0.0});
  d.barrier_mesh = barrier_surface(*d.target, d.start.pursuer, d.speeds.gamma(), k_game3d_barrier_vertices);
  return d;
}

render::GlBox game3d_box(const Game3dData& d) {
  render::GlBox box{d.solution.point, d.solution.point};
  auto add = [&](const Vec3& p) {
    box.min = box.min.cwiseMin(p);
    box.max = box.max.cwiseMax(p);
  };
  for (const Vec3& p : d.target_mesh.vertices) add(p);
  for (const Vec3& p : d.barrier_mesh.vertices) add(p);
  for (const auto* path : {&d.pursuer_path, &d.evader_path}) {
    for (const Vec3& p : *path) add(p);
  }
  add(d.start.pursuer);
  add(d.start.evader);
  const double pad = 0.03 * (box.max - box.min).maxCoeff();
  box.min.array() -= pad;
  box.max.array() += pad;
  return box;
}

render::GlMesh game3d_mesh(const TriangleMesh& mesh, const render::GlColor& color) {
  render::GlMesh out;
  out.positions = mesh.vertices;
  out.normals = mesh.normals;
  out.triangles.reserve(3 * mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    for (const int i : t) out.triangles.push_back(static_cast<std::uint32_t>(i));
  }
  out.color = color;
  out.material.specular = 0.15f;
  return out;
}

View3dOptions game3d_view_defaults() {
  View3dOptions o;
  o.azimuth_deg = -60.0;
  o.elevation_deg = 25.0;
  return o;
}

View3dContent game3d_content(const Game3dData& d, const render::Style& style, const std::optional<render::GlBox>& frame) {
  View3dContent c;
  const GameSolution3& s = d.solution;
  const bool capture = s.game == GameKind::capture;
  const bool sphere = s.gamma < 1.0;

  const render::Look& target = style.role("target_surface");
  const render::Look& barrier = style.role("barrier_surface");
  const render::Look& apollonius = style.role("apollonius_surface");
  c.scene.meshes.push_back(game3d_mesh(d.target_mesh, fill_color(target)));
  const bool paths = d.pursuer_path.size() > 1;
  const render::GlBox box = frame ? *frame : game3d_box(d);
  c.box = box;
  c.box_aspect = box.max - box.min;  // equal scales: a sphere looks round

  render::GlMesh translucent;
  translucent.material.specular = 0.15f;
  render::GlMesh barrier_mesh = game3d_mesh(d.barrier_mesh, {});
  barrier_mesh.normals = render::compute_normals(barrier_mesh);
  append(translucent, barrier_mesh, fill_color(barrier));
  if (sphere) {
    append(translucent, sphere_in_box(s.apollonius.center, s.apollonius.radius, box, k_game3d_sphere_vertices),
           fill_color(apollonius));
  }
  c.scene.meshes.push_back(std::move(translucent));
  c.prepare = sort_translucent_meshes;

  const render::Look& pursuer_path = style.role("pursuer_path");
  const render::Look& evader_path = style.role("evader_path");
  const render::Look& pursuer_start = style.role("pursuer_start");
  const render::Look& evader_start = style.role("evader_start");
  const render::Look& pursuer_final = style.role("pursuer_final");
  const render::Look& point = style.role(capture ? "capture_point" : "attack_point");
  if (paths) {
    c.scene.lines.push_back(path_line(d.pursuer_path, pursuer_path));
    c.scene.lines.push_back(path_line(d.evader_path, evader_path));
  }
  // On top: the markers sit inside translucent surfaces, which would half hide them.
  c.scene.markers.push_back(gl_marker(d.start.pursuer, pursuer_start, render::GlDepth::on_top));
  c.scene.markers.push_back(gl_marker(d.start.evader, evader_start, render::GlDepth::on_top));
  // When the play ends in an attack the pursuer is short of the evader's arrival: where it is then.
  const bool pursuer_end = paths && d.simulation.outcome == Outcome::attack;
  if (pursuer_end) c.scene.markers.push_back(gl_marker(d.pursuer_path.back(), pursuer_final, render::GlDepth::on_top));
  c.scene.markers.push_back(gl_marker(s.point, point, render::GlDepth::on_top));

  c.axis_titles = {"<i>x</i>", "<i>y</i>", "<i>z</i>"};
  c.legend.push_back({"Target", surface_legend(target), render::SampleKind::patch});
  c.legend.push_back({"Barrier surface <i>B</i> = 0", surface_legend(barrier),
                      render::SampleKind::patch});
  if (sphere) c.legend.push_back({"Apollonius sphere", surface_legend(apollonius), render::SampleKind::patch});
  if (paths) c.legend.push_back({"Pursuer", path_legend(pursuer_path), render::SampleKind::line});
  c.legend.push_back({"Pursuer", legend_marker(pursuer_start), render::SampleKind::marker});
  if (paths) c.legend.push_back({"Evader", path_legend(evader_path), render::SampleKind::line});
  c.legend.push_back({"Evader", legend_marker(evader_start), render::SampleKind::marker});
  if (pursuer_end) {
    c.legend.push_back({"Pursuer when the evader arrives", legend_marker(pursuer_final), render::SampleKind::marker});
  }
  c.legend.push_back({capture ? "Capture point <i>x</i>*" : "Attack point <i>x</i><sup>†</sup>", legend_marker(point),
                      render::SampleKind::marker});
  c.caption = d.caption;
  return c;
}

Figure3d game3d_figure(const Game3dData& data, const render::Style& style, const View3dOptions& options,
                       int width, int height, render::GlCanvas* canvas) {
  return compose_view3d(game3d_content(data, style), style, options, width, height, canvas);
}

render::Image render_game3d(const Game3dData& data, const render::Style& style, const View3dOptions& options,
                            int width, int height, render::GlCanvas* canvas) {
  const Figure3d f = game3d_figure(data, style, options, width, height, canvas);
  return render::render_image(f.figure, style, f.output);
}

}  // namespace tptdg::figures
