// tptdg._tptdg: the Python bindings, a thin layer over the libraries. Argument checks that only
// Python needs (array shapes and dtypes, broadcasting) are in tptdg/__init__.py; here the arrays
// arrive as C-contiguous float64 (n, D), D the target's dimension (2, or 3 in space).

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "figure_settings.hpp"
#include "game_panel.hpp"
#include "game3d.hpp"
#include "space_figure.hpp"
#include "compare_json.hpp"
#include "json_output.hpp"
#include "tptdg/grid/compare.hpp"
#include "tptdg/grid/compute_grid.hpp"
#include "tptdg/grid/grid_reader.hpp"
#include "tptdg/grid/parallel_states.hpp"
#include "tptdg/barrier_curve.hpp"
#include "tptdg/error.hpp"
#include "tptdg/format.hpp"
#include "tptdg/game.hpp"
#include "tptdg/limits.hpp"
#include "tptdg/render/style.hpp"
#include "tptdg/scenario.hpp"
#include "tptdg/simulate.hpp"
#include "tptdg/surface_mesh.hpp"
#include "tptdg/team/team_game.hpp"
#include "tptdg/team/team_simulate.hpp"
#include "tptdg/version.hpp"

namespace py = pybind11;

namespace tptdg::python {
namespace {

// A target as given (for the "inputs" of solve's dict) and as built: in the plane (`built`) or,
// for a sphere or an ellipsoid, in space (`built3`).
struct PyTarget {
  TargetSpec spec;
  std::shared_ptr<const Target> built;
  std::shared_ptr<const TargetSet<3>> built3;
  explicit PyTarget(TargetSpec s) : spec(std::move(s)) {
    if (spec.dimension() == 3) built3 = spec.build3();
    else built = spec.build();
  }
  int dimension() const { return spec.dimension(); }
  std::string description() const { return built3 ? built3->description() : built->description(); }
  const std::vector<std::string>& warnings() const { return built3 ? built3->warnings() : built->warnings(); }
};

Vec2 to_vec(const std::pair<double, double>& p) { return {p.first, p.second}; }
Vec3 to_vec3(const std::array<double, 3>& p) { return {p[0], p[1], p[2]}; }
template <int D>
py::tuple to_tuple(const Vec<D>& v) {
  py::tuple t(D);
  for (int k = 0; k < D; ++k) t[static_cast<std::size_t>(k)] = v[k];
  return t;
}

// A player's start from a point of the target's dimension (the Python side checked the length).
void place(PlayerSpec& player, const std::vector<double>& point, const char* who) {
  if (point.size() != 2 && point.size() != 3) {
    throw Error(std::string(who) + ": " + std::to_string(point.size()) + " coordinates; pass (x, y) or, for a 3-D target, (x, y, z)");
  }
  player.position = Vec2(point[0], point[1]);
  if (point.size() == 3) player.z = point[2];
}

// A player's start as a tuple: (x, y), or (x, y, z) in a 3-D scenario.
py::object start_tuple(const PlayerSpec& p) {
  if (!p.position) return py::none();
  return p.z ? py::object(py::make_tuple(p.position->x(), p.position->y(), *p.z)) : py::object(to_tuple<2>(*p.position));
}

// nlohmann's JSON as Python objects (non-finite numbers stay floats, unlike the CLI's null).
py::object to_python(const cli::Json& j) {
  if (j.is_object()) {
    py::dict d;
    for (const auto& [key, value] : j.items()) d[py::str(key)] = to_python(value);
    return d;
  }
  if (j.is_array()) {
    py::list l;
    for (const auto& e : j) l.append(to_python(e));
    return l;
  }
  if (j.is_number_float()) return py::float_(j.get<double>());
  if (j.is_number_integer()) return py::int_(j.get<long long>());
  if (j.is_boolean()) return py::bool_(j.get<bool>());
  if (j.is_string()) return py::str(j.get<std::string>());
  return py::none();
}

Scenario scenario_of(const PyTarget& target, const std::vector<double>& pursuer, const std::vector<double>& evader,
                     double vp, double ve) {
  Scenario sc;
  sc.source = "python";
  sc.target = target.spec;
  place(sc.pursuer, pursuer, "pursuer");
  sc.pursuer.speed = vp;
  place(sc.evader, evader, "evader");
  sc.evader.speed = ve;
  return sc;
}

// solve's JSON for a scenario: the two-player game (with the scenario's capture radius) or, for a
// team scenario, the team game with groups of at most max_group pursuers.
py::dict solve_scenario(const Scenario& sc, int max_group) {
  if (sc.is_team()) {
    sc.require_complete_team();
    const auto target = sc.target->build();
    const team::TeamGame game = team::team_game_of(sc);
    const team::TeamSolution s = team::solve_team(*target, game, {max_group});
    std::vector<std::string> warnings = target->warnings();
    warnings.insert(warnings.end(), s.warnings.begin(), s.warnings.end());
    return to_python(cli::team_solve_json(sc, *target, game, max_group, s, warnings));
  }
  sc.require_complete();
  if (sc.dimension() == 3) {  // as solve_command does: the warnings are the solution's
    const auto target3 = sc.target->build3();
    const GameSolution3 s = solve_game(*target3, sc.state3(), sc.speeds(),
                                       {sc.attack_solver.value_or(AttackSolver::ipopt), true,
                                        sc.simulation.capture_radius.value_or(0.0)});
    return to_python(cli::solve_json(sc, *target3, s, s.warnings));
  }
  const auto target = sc.target->build();
  const GameSolution s = solve_game(*target, sc.state(), sc.speeds(),
                                    {sc.attack_solver.value_or(AttackSolver::ipopt), true,
                                     sc.simulation.capture_radius.value_or(0.0)});
  std::vector<std::string> warnings = target->warnings();
  warnings.insert(warnings.end(), s.warnings.begin(), s.warnings.end());
  return to_python(cli::solve_json(sc, *target, s, warnings));
}

template <int D>
py::array_t<double> points_array(const std::vector<Vec<D>>& points) {
  py::array_t<double> out({static_cast<py::ssize_t>(points.size()), py::ssize_t{D}});
  auto o = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (int k = 0; k < D; ++k) o(i, k) = points[i][k];
  }
  return out;
}

// The barrier surface B = 0 for the pursuer fixed at `pursuer`, as barrier --format json gives
// it: (vertices (V, 3) float64, triangles (T, 3) int64).
py::tuple barrier_surface_arrays(const PyTarget& t, const std::array<double, 3>& pursuer, double vp, double ve,
                                 int points) {
  if (!t.built3) throw Error("barrier_surface takes a 3-D target (Target.sphere, Target.ellipsoid); for a 2-D one use barrier_curve");
  const Speeds speeds{vp, ve};
  validate_speeds(speeds);
  const Vec3 p = to_vec3(pursuer);
  if (!is_finite<3>(p)) throw Error("pursuer position must be finite, got " + format_point(p));
  if (points < 8 || points > static_cast<int>(limits::barrier_points.value)) {
    throw Error("points " + std::to_string(points) + ": use 8 to " + std::to_string(static_cast<long long>(limits::barrier_points.value)) +
                " (about that many vertices)");
  }
  limits::check_point(p, "pursuer position");
  TriangleMesh mesh;
  {
    py::gil_scoped_release release;
    mesh = barrier_surface(*t.built3, p, speeds.gamma(), points);
  }
  py::array_t<std::int64_t> triangles({static_cast<py::ssize_t>(mesh.triangles.size()), py::ssize_t{3}});
  auto tr = triangles.mutable_unchecked<2>();
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    for (int k = 0; k < 3; ++k) tr(i, k) = mesh.triangles[i][k];
  }
  return py::make_tuple(points_array<3>(mesh.vertices), triangles);
}

enum class Quantity { barrier, value, winner };

// One quantity at every state of a D-dimensional game: pursuers and evaders are (n, D) or (1, D)
// (broadcast); a state with a non-finite coordinate gives NaN.
template <int D, class TargetType>
py::array_t<double> per_state_of(Quantity quantity, const TargetType& t,
                                 const py::array_t<double, py::array::c_style>& pursuers,
                                 const py::array_t<double, py::array::c_style>& evaders, double gamma, int threads) {
  if (pursuers.ndim() != 2 || pursuers.shape(1) != D || evaders.ndim() != 2 || evaders.shape(1) != D) {
    throw Error("pursuers and evaders must be arrays of shape (n, " + std::to_string(D) + ") for a " + std::to_string(D) +
                "-D target");
  }
  const auto np = static_cast<std::size_t>(pursuers.shape(0));
  const auto ne = static_cast<std::size_t>(evaders.shape(0));
  if (np != ne && np != 1 && ne != 1) {
    throw Error("pursuers (" + std::to_string(np) + " points) and evaders (" + std::to_string(ne) +
                " points) do not broadcast; give the same number of each, or one of either");
  }
  const std::size_t n = np == 1 ? ne : np;
  py::array_t<double> out(static_cast<py::ssize_t>(n));
  double* result = out.mutable_data();
  const double* p = pursuers.data();
  const double* e = evaders.data();
  {
    py::gil_scoped_release release;
    grid::for_each_state(n, threads, [&](std::size_t i) {
      const Vec<D> pi = Eigen::Map<const Vec<D>>(p + D * (np == 1 ? 0 : i));
      const Vec<D> ei = Eigen::Map<const Vec<D>>(e + D * (ne == 1 ? 0 : i));
      if (!(is_finite<D>(pi) && is_finite<D>(ei))) {
        result[i] = std::numeric_limits<double>::quiet_NaN();
        return;
      }
      const GameStateOf<D> state{pi, ei};
      try {
        switch (quantity) {
          case Quantity::barrier: result[i] = barrier(t, state, gamma); break;
          case Quantity::value: result[i] = game_value(t, state, gamma); break;
          case Quantity::winner:
            result[i] = winner_from_barrier(barrier(t, state, gamma)) == Winner::pursuer ? 1.0 : -1.0;
            break;
        }
      } catch (const Error& error) {
        throw Error("state " + std::to_string(i) + ": " + error.what());
      }
    });
  }
  return out;
}

py::array_t<double> per_state(Quantity quantity, const PyTarget& target,
                              const py::array_t<double, py::array::c_style>& pursuers,
                              const py::array_t<double, py::array::c_style>& evaders, double vp, double ve,
                              std::optional<int> threads) {
  const Speeds speeds{vp, ve};
  validate_speeds(speeds);
  if (threads && *threads < 1) throw Error("threads must be at least 1, or None for all cores");
  const int n_threads = threads.value_or(static_cast<int>(std::thread::hardware_concurrency()));
  if (target.built3) return per_state_of<3>(quantity, *target.built3, pursuers, evaders, speeds.gamma(), n_threads);
  return per_state_of<2>(quantity, *target.built, pursuers, evaders, speeds.gamma(), n_threads);
}

// The values of flat C-order nodes [first, first + count) of a lattice (the whole of it from
// `first` when count is None), as the CLI's grid computes them: a 1-D float64 array.
py::array_t<double> grid_values(const Scenario& sc, const std::string& over, const grid::Box& box,
                                const std::vector<std::uint64_t>& shape, const std::string& quantity,
                                std::uint64_t first, std::optional<std::uint64_t> count, std::optional<int> threads) {
  grid::Lattice lattice{grid::parse_over(over), box, shape};
  grid::validate(lattice);
  const grid::Quantity q = grid::parse_quantity(quantity);
  if (threads && *threads < 1) throw Error("threads must be at least 1, or None for all cores");
  sc.require_complete(Scenario::EvaderPosition::not_needed);
  validate_speeds(sc.speeds());
  const std::uint64_t nodes = lattice.node_count();
  if (first > nodes || (count && *count > nodes - first)) {
    throw Error("nodes " + std::to_string(first) + " + " + std::to_string(count.value_or(0)) + " are outside the lattice of " +
                std::to_string(nodes) + " nodes");
  }
  const std::uint64_t n = count.value_or(nodes - first);
  const auto target = sc.target->build();
  const grid::GridProblem problem{*target, lattice, q, *sc.pursuer.position, sc.speeds().gamma()};
  py::array_t<double> out(static_cast<py::ssize_t>(n));
  const std::span<double> values(out.mutable_data(), static_cast<std::size_t>(n));
  {
    py::gil_scoped_release release;
    grid::compute_values(problem, first, values, threads.value_or(0));
  }
  return out;
}

// A grid file read back (.npy, .h5, .mat of any tool): (values as float64 of the file's shape, the
// tptdg metadata's JSON text or None).
py::tuple read_grid_file(const std::string& path) {
  grid::GridArray a;
  {
    py::gil_scoped_release release;
    a = grid::read_grid(path);
  }
  std::vector<py::ssize_t> shape(a.shape.begin(), a.shape.end());
  py::array_t<double> values(shape);
  std::copy(a.values.begin(), a.values.end(), values.mutable_data());
  return py::make_tuple(values, a.metadata ? py::object(py::str(grid::to_json(*a.metadata))) : py::object(py::none()));
}

// compare's JSON results for a flat C-order float64 array of the lattice's values (its shape
// checked in tptdg/__init__.py and again by compare_values).
py::object compare_values(const Scenario& sc, const py::array_t<double, py::array::c_style>& values,
                          const std::string& over, const grid::Box& box, const std::vector<std::uint64_t>& shape,
                          const std::string& sign, std::optional<int> threads) {
  const grid::Lattice lattice{grid::parse_over(over), box, shape};
  grid::validate(lattice);
  const grid::Sign s = grid::parse_sign(sign);
  if (threads && *threads < 1) throw Error("threads must be at least 1, or None for all cores");
  sc.require_complete(Scenario::EvaderPosition::not_needed);
  validate_speeds(sc.speeds());
  const auto target = sc.target->build();
  if (static_cast<std::uint64_t>(values.size()) != lattice.node_count()) {
    throw Error("values: " + std::to_string(values.size()) + " numbers for a lattice of " +
                std::to_string(lattice.node_count()) + " nodes; pass an array of the lattice's shape");
  }
  const auto array = grid::array_reader(shape, std::span(values.data(), static_cast<std::size_t>(values.size())));
  const grid::CompareProblem problem{*target, lattice, *sc.pursuer.position, sc.speeds().gamma(), s, "values"};
  grid::Comparison c;
  {
    py::gil_scoped_release release;
    c = grid::compare_values(problem, *array, threads.value_or(0));
  }
  return to_python(cli::compare_json(c, lattice, s));
}

// simulate's JSON for a team scenario, its trajectory an array of rows
// [t, xP_0, yP_0, ..., xE_0, yE_0, ...].
py::dict simulate_team_scenario(const Scenario& sc, int max_group, const std::string& reassign) {
  sc.require_complete_team();
  team::TeamSimulationOptions o = team::team_simulation_options_of(sc);
  o.team.max_group = max_group;
  o.reassign = team::parse_reassign(reassign);
  const team::TeamGame game = team::team_game_of(sc);
  const auto target = sc.target->build();
  const std::size_t width = 1 + 2 * (game.pursuers.size() + game.evaders.size());
  std::vector<double> rows;
  team::TeamPlay play;
  {
    py::gil_scoped_release release;
    play = team::simulate_team(*target, game, o, [&](const team::TeamStep& s) {
      rows.push_back(s.t);
      for (const auto side : {s.pursuers, s.evaders}) {
        for (const Vec2& x : side) rows.insert(rows.end(), {x.x(), x.y()});
      }
    });
  }
  const auto n = static_cast<py::ssize_t>(rows.size() / width);
  py::array_t<double> trajectory({n, static_cast<py::ssize_t>(width)});
  std::copy(rows.begin(), rows.end(), trajectory.mutable_data());
  py::dict d;
  d["dt"] = sc.simulation.dt;
  d["max_group"] = max_group;
  d["reassign"] = reassign;
  d["trajectory"] = trajectory;
  for (const auto item : py::dict(to_python(cli::team_simulation_json(game, play, target->warnings())))) d[item.first] = item.second;
  return d;
}

// simulate's JSON for a two-player game in D dimensions, its trajectory an array of rows
// [t, xP (D), xE (D), B] and the headings (n, D) arrays. T: Target in the plane (which has the
// capture-radius game), TargetSet<3> in space.
template <int D, class T>
py::dict simulate_pair(const Scenario& sc, const T& target, const GameStateOf<D>& start) {
  const auto pursuer = make_strategy<D>(Role::pursuer, sc.pursuer.strategy);
  const auto evader = make_strategy<D>(Role::evader, sc.evader.strategy);
  SimulationResultOf<D> r;
  {
    py::gil_scoped_release release;
    r = simulate(target, start, sc.speeds(), *pursuer, *evader, sc.simulation);
  }
  const auto n = static_cast<py::ssize_t>(r.trajectory.size());
  constexpr py::ssize_t width = 2 * D + 2;
  py::array_t<double> trajectory({n, width});
  py::array_t<double> u_pursuer({n, py::ssize_t{D}});
  py::array_t<double> u_evader({n, py::ssize_t{D}});
  auto tr = trajectory.mutable_unchecked<2>();
  auto up = u_pursuer.mutable_unchecked<2>();
  auto ue = u_evader.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < n; ++i) {
    const TrajectorySampleOf<D>& s = r.trajectory[static_cast<std::size_t>(i)];
    tr(i, 0) = s.t;
    for (int k = 0; k < D; ++k) {
      tr(i, 1 + k) = s.state.pursuer[k];
      tr(i, 1 + D + k) = s.state.evader[k];
      up(i, k) = s.u_pursuer[k];
      ue(i, k) = s.u_evader[k];
    }
    tr(i, width - 1) = s.barrier;
  }
  py::dict d;
  d["outcome"] = to_string(r.outcome);
  d["t_final"] = r.t_final;
  d["t_switch"] = r.t_switch ? py::object(py::float_(*r.t_switch)) : py::object(py::none());
  d["final"] = py::dict(py::arg("pursuer") = to_tuple<D>(r.final_state.pursuer),
                        py::arg("evader") = to_tuple<D>(r.final_state.evader));
  d["capture_radius"] = r.capture_radius;
  d["dt"] = sc.simulation.dt;
  d["strategies"] = py::dict(py::arg("pursuer") = pursuer->name(), py::arg("evader") = evader->name());
  d["trajectory"] = trajectory;
  d["u_pursuer"] = u_pursuer;
  d["u_evader"] = u_evader;
  d["warnings"] = target.warnings();
  return d;
}

py::dict simulate_scenario(Scenario sc, int max_group, const std::string& reassign) {
  if (sc.is_team()) return simulate_team_scenario(sc, max_group, reassign);
  sc.require_complete();
  sc.simulation.attack_solver = sc.attack_solver.value_or(AttackSolver::newton);
  validate(sc.simulation);
  if (sc.dimension() == 3) return simulate_pair<3>(sc, *sc.target->build3(), sc.state3());
  return simulate_pair<2>(sc, *sc.target->build(), sc.state());
}

// The figure `render` draws of a scenario (its plane view; a 3-D scenario in space): the
// scenario's figure: section, its style unless `style` is given.
struct SceneFigure {
  render::Figure figure;
  render::Style style;
  render::RenderOptions output;
};

// The camera of a figure in space (render --azimuth, --elevation); unset: game3d_view_defaults().
struct Camera {
  std::optional<double> azimuth_deg, elevation_deg;
};

SceneFigure scene_figure(const Scenario& sc, const std::optional<std::string>& style_name, render::OutputFormat format,
                         const Camera& camera) {
  if (sc.is_team()) sc.require_complete_team();
  else sc.require_complete();
  figures::FigureSettings settings = figures::read_figure_settings(sc);
  if (style_name) settings.style = *style_name;
  if (sc.dimension() == 3) {  // drawn in space, as `render` draws it (space_figure.hpp)
    figures::View3dOptions view = figures::game3d_view_defaults();
    if (camera.azimuth_deg) view.azimuth_deg = *camera.azimuth_deg;
    if (camera.elevation_deg) view.elevation_deg = *camera.elevation_deg;
    figures::SpaceFigure f = figures::space_figure(sc, settings, view, format);
    return {std::move(f.figure.figure), std::move(f.style), f.figure.output};
  }
  if (camera.azimuth_deg || camera.elevation_deg) {
    throw Error("azimuth and elevation turn the camera of a 3-D scenario's figure; this scenario is 2-D: leave them out");
  }
  render::Style style = render::find_style(settings.style, figures::game_roles());
  if (sc.is_team()) {  // as `render` draws it (team_panel.hpp)
    const figures::TeamGamePlay play = figures::play_team(sc, sc.target->build(), settings.team);
    render::Figure figure = figures::team_scenario_figure(play, style, settings);
    return {std::move(figure), std::move(style), settings.output};
  }
  const figures::GamePlay play = figures::play(sc);
  render::Figure figure = figures::scenario_figure(play, style, settings);
  return {std::move(figure), std::move(style), settings.output};
}

render::OutputFormat format_named(const std::string& name) {
  if (name == "png") return render::OutputFormat::png;
  if (name == "svg") return render::OutputFormat::svg;
  if (name == "pdf") return render::OutputFormat::pdf;
  throw Error("unknown figure format '" + name + "'; use png, svg or pdf");
}

}  // namespace
}  // namespace tptdg::python

PYBIND11_MODULE(_tptdg, m) {
  using namespace tptdg;
  using namespace tptdg::python;
  m.doc() = "The compiled core of the tptdg package; use the functions of `tptdg` itself.";
  py::register_exception<Error>(m, "Error", PyExc_ValueError);
  m.attr("__version__") = std::string(version());

  py::class_<PyTarget, std::shared_ptr<PyTarget>>(m, "Target", R"(A compact target set {h <= 0}, built and checked once.

Target(expression, interior_point=None, strict=False): h as text ("x^2 + y^2 - 1"), as the
CLI's --target takes it; a z in it ("x^2 + y^2 + z^2 - 1") makes a target in space. The built-in
shapes are Target.circle, Target.ellipse, Target.polygon and, in space (a 3-D game: points
(x, y, z)), Target.sphere and Target.ellipsoid.
A non-convex or non-smooth target has warnings (errors with strict=True).)")
      .def(py::init([](const std::string& expression, std::optional<std::vector<double>> interior_point,
                       bool strict) {
             TargetSpec s;
             s.kind = TargetSpec::Kind::expression;
             s.expression = expression;
             if (interior_point) {
               const std::size_t n = interior_point->size();
               if (n != static_cast<std::size_t>(s.dimension())) {
                 throw Error("interior_point: " + std::to_string(n) + " coordinates but the target is " +
                             std::to_string(s.dimension()) + "-D; pass " + (s.dimension() == 3 ? "(x, y, z)" : "(x, y)"));
               }
               const std::vector<double>& q = *interior_point;
               if (n == 3) s.interior_point3 = Vec3(q[0], q[1], q[2]);
               else s.interior_point = Vec2(q[0], q[1]);
             }
             s.strict = strict;
             return std::make_shared<PyTarget>(s);
           }),
           py::arg("expression"), py::arg("interior_point") = py::none(), py::arg("strict") = false,
           "A target from an expression h(x, y), or h(x, y, z) in space; interior_point: a point with h < 0 "
           "of the same dimension (else searched for).")
      .def_static("circle", [](std::pair<double, double> center, double radius) {
             TargetSpec s;
             s.kind = TargetSpec::Kind::circle;
             s.center = to_vec(center);
             s.radius = radius;
             return std::make_shared<PyTarget>(s);
           }, py::arg("center"), py::arg("radius"), "The disc of `radius` about `center`.")
      .def_static("ellipse", [](std::pair<double, double> center, std::pair<double, double> semi_axes, double rotation_deg) {
             TargetSpec s;
             s.kind = TargetSpec::Kind::ellipse;
             s.center = to_vec(center);
             s.semi_axes = to_vec(semi_axes);
             s.rotation_deg = rotation_deg;
             return std::make_shared<PyTarget>(s);
           }, py::arg("center"), py::arg("semi_axes"), py::arg("rotation_deg") = 0.0,
           "The ellipse with these semi-axes, turned counter-clockwise by rotation_deg degrees.")
      .def_static("polygon", [](const std::vector<std::pair<double, double>>& vertices) {
             TargetSpec s;
             s.kind = TargetSpec::Kind::polygon;
             for (const auto& v : vertices) s.vertices.push_back(to_vec(v));
             return std::make_shared<PyTarget>(s);
           }, py::arg("vertices"), "The convex polygon through `vertices`, in order round it.")
      .def_static("sphere", [](std::array<double, 3> center, double radius) {
             TargetSpec s;
             s.kind = TargetSpec::Kind::sphere;
             s.center3 = to_vec3(center);
             s.radius = radius;
             return std::make_shared<PyTarget>(s);
           }, py::arg("center"), py::arg("radius"), "The ball of `radius` about `center` (x, y, z): a 3-D target.")
      .def_static("ellipsoid", [](std::array<double, 3> center, std::array<double, 3> semi_axes,
                                  std::array<double, 3> rotation_deg) {
             TargetSpec s;
             s.kind = TargetSpec::Kind::ellipsoid;
             s.center3 = to_vec3(center);
             s.semi_axes3 = to_vec3(semi_axes);
             s.rotation3_deg = to_vec3(rotation_deg);
             return std::make_shared<PyTarget>(s);
           }, py::arg("center"), py::arg("semi_axes"), py::arg("rotation_deg") = std::array<double, 3>{0.0, 0.0, 0.0},
           R"(The ellipsoid with semi-axes (a, b, c) along its own axes about `center`: a 3-D target.

rotation_deg = (a, b, c): ZYX Euler angles in degrees, R = Rz(a) Ry(b) Rx(c), as a scenario
file's `ellipsoid: rotation_deg`; the ellipsoid's own axis k is column k of R, so (a, 0, 0)
turns it counter-clockwise about z as Target.ellipse's rotation_deg does in the plane.)")
      .def("h", [](const PyTarget& t, double x, double y, std::optional<double> z) {
             if (t.built3) {
               if (!z) throw Error("h of a 3-D target takes x, y and z");
               return t.built3->h({x, y, *z});
             }
             if (z) throw Error("h of a 2-D target takes x and y only, no z");
             return t.built->h({x, y});
           }, py::arg("x"), py::arg("y"), py::arg("z") = py::none(),
           "h(x, y) (h(x, y, z) of a 3-D target): negative inside the target, zero on its boundary.")
      .def_property_readonly("dimension", &PyTarget::dimension, "2 for a target in the plane, 3 in space")
      .def_property_readonly("description", &PyTarget::description)
      .def_property_readonly("warnings", &PyTarget::warnings)
      .def("__repr__", [](const PyTarget& t) { return "<tptdg.Target " + t.description() + ">"; });

  py::class_<Scenario>(m, "Scenario", "A scenario file as loaded (tptdg.load_scenario): target, players, speeds, settings.")
      .def_readonly("source", &Scenario::source)
      .def_readonly("title", &Scenario::title)
      .def_property_readonly("target", [](const Scenario& s) {
        return s.target ? py::cast(std::make_shared<PyTarget>(*s.target)) : py::object(py::none());
      })
      .def_property_readonly("pursuer", [](const Scenario& s) { return start_tuple(s.pursuer); },
                             "the pursuer's start: (x, y), (x, y, z) in a 3-D scenario, or None")
      .def_property_readonly("evader", [](const Scenario& s) { return start_tuple(s.evader); },
                             "the evader's start: (x, y), (x, y, z) in a 3-D scenario, or None")
      .def_property_readonly("dimension", &Scenario::dimension, "3 for a 3-D scenario (a sphere or ellipsoid target), else 2")
      .def_property_readonly("vp", [](const Scenario& s) { return s.pursuer.speed; })
      .def_property_readonly("ve", [](const Scenario& s) { return s.evader.speed; })
      .def_property_readonly("is_team", &Scenario::is_team, "True for pursuers: and evaders: lists (a team game)")
      .def("__repr__", [](const Scenario& s) { return "<tptdg.Scenario from " + s.source + ">"; });

  m.def("load_scenario", &load_scenario, py::arg("path"),
        "Reads and checks a scenario file (YAML); errors name FILE:LINE:COLUMN as the CLI's do.");
  m.def("solve_scenario", &solve_scenario, py::arg("scenario"), py::arg("max_group"));
  m.def("solve", [](const PyTarget& t, const std::vector<double>& p, const std::vector<double>& e, double vp, double ve,
                    const std::string& attack_solver) {
          Scenario sc = scenario_of(t, p, e, vp, ve);
          sc.attack_solver = parse_attack_solver(attack_solver);
          return solve_scenario(sc, 2);  // two players: no groups
        }, py::arg("target"), py::arg("pursuer"), py::arg("evader"), py::arg("vp"), py::arg("ve"),
        py::arg("attack_solver"));
  for (const auto& [name, quantity] : {std::pair{"barrier", Quantity::barrier}, std::pair{"value", Quantity::value},
                                       std::pair{"winner", Quantity::winner}}) {
    m.def(name, [q = quantity](const PyTarget& t, const py::array_t<double, py::array::c_style>& p,
                               const py::array_t<double, py::array::c_style>& e, double vp, double ve,
                               std::optional<int> threads) { return per_state(q, t, p, e, vp, ve, threads); },
          py::arg("target"), py::arg("pursuers"), py::arg("evaders"), py::arg("vp"), py::arg("ve"), py::arg("threads"));
  }
  m.def("barrier_curve", [](const PyTarget& t, std::pair<double, double> p, double vp, double ve, int points) {
          if (t.built3) throw Error("barrier_curve takes a 2-D target; for a 3-D one use barrier_surface");
          const Speeds speeds{vp, ve};
          validate_speeds(speeds);
          return points_array<2>(barrier_curve(*t.built, to_vec(p), speeds.gamma(), points).points());
        }, py::arg("target"), py::arg("pursuer"), py::arg("vp"), py::arg("ve"), py::arg("points"));
  m.def("barrier_surface", &barrier_surface_arrays, py::arg("target"), py::arg("pursuer"), py::arg("vp"), py::arg("ve"),
        py::arg("points"));
  m.def("grid_values", &grid_values, py::arg("scenario"), py::arg("over"), py::arg("box"), py::arg("shape"),
        py::arg("quantity"), py::arg("first"), py::arg("count"), py::arg("threads"));
  m.def("read_grid", &read_grid_file, py::arg("path"));
  m.def("compare_values", &compare_values, py::arg("scenario"), py::arg("values"), py::arg("over"), py::arg("box"),
        py::arg("shape"), py::arg("sign"), py::arg("threads"));
  m.def("simulate_scenario", &simulate_scenario, py::arg("scenario"), py::arg("max_group"), py::arg("reassign"));
  m.def("simulate", [](const PyTarget& t, const std::vector<double>& p, const std::vector<double>& e, double vp,
                       double ve, const std::string& pursuer_strategy, const std::string& evader_strategy, double dt,
                       double t_max, std::optional<double> capture_radius, const std::string& attack_solver) {
          Scenario sc = scenario_of(t, p, e, vp, ve);
          sc.pursuer.strategy = pursuer_strategy;
          sc.evader.strategy = evader_strategy;
          sc.simulation.dt = dt;
          sc.simulation.t_max = t_max;
          sc.simulation.capture_radius = capture_radius;
          sc.attack_solver = parse_attack_solver(attack_solver);
          return simulate_scenario(sc, 2, "events");
        }, py::arg("target"), py::arg("pursuer"), py::arg("evader"), py::arg("vp"), py::arg("ve"),
        py::arg("pursuer_strategy"), py::arg("evader_strategy"), py::arg("dt"), py::arg("t_max"),
        py::arg("capture_radius"), py::arg("attack_solver"));
  m.def("render", [](const Scenario& sc, const std::string& path, std::optional<std::string> style,
                     std::optional<double> azimuth, std::optional<double> elevation) {
          const SceneFigure f = scene_figure(sc, style, render::format_from_path(path), {azimuth, elevation});
          py::gil_scoped_release release;
          render::render_file(f.figure, f.style, path, f.output);
        }, py::arg("scenario"), py::arg("path"), py::arg("style"), py::arg("azimuth"), py::arg("elevation"));
  m.def("render_bytes", [](const Scenario& sc, const std::string& format, std::optional<std::string> style,
                           std::optional<double> azimuth, std::optional<double> elevation) {
          const render::OutputFormat f = format_named(format);
          const SceneFigure scene = scene_figure(sc, style, f, {azimuth, elevation});
          std::string bytes;
          {
            py::gil_scoped_release release;
            bytes = render::render_bytes(scene.figure, scene.style, f, scene.output);
          }
          return py::bytes(bytes);
        }, py::arg("scenario"), py::arg("format"), py::arg("style"), py::arg("azimuth"), py::arg("elevation"));
}
