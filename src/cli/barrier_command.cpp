#include "json_output.hpp"
#include "run.hpp"
#include "scenario_options.hpp"
#include "text_table.hpp"
#include "tptdg/barrier_curve.hpp"
#include "tptdg/error.hpp"
#include "tptdg/limits.hpp"
#include "tptdg/format.hpp"
#include "tptdg/game.hpp"
#include "tptdg/parse.hpp"
#include "tptdg/surface_mesh.hpp"

namespace tptdg::cli {
namespace {

// A geodesic sphere of frequency 8: 642 vertices, 1280 triangles.
constexpr int k_default_surface_vertices = 642;

// The barrier surface of a 3-D scenario (docs/math.md, "The game in R^n"): a closed mesh.
void write_barrier_surface(std::ostream& out, const Scenario& sc, const std::string& format, int vertices) {
  if (sc.simulation.capture_radius.value_or(0.0) != 0.0) {
    throw Error("a capture radius is not supported in 3-D yet; leave it out (point capture)");
  }
  const auto target = sc.target->build3();
  print_warnings("barrier", target->warnings());
  validate_speeds(sc.speeds());
  const Vec3 pursuer = sc.state3().pursuer;
  if (!is_finite<3>(pursuer)) throw Error("pursuer position must be finite, got " + format_point(pursuer));
  limits::check_point(pursuer, "pursuer position");
  const TriangleMesh mesh = barrier_surface(*target, pursuer, sc.speeds().gamma(), vertices);
  if (format == "json") {
    Json j = json_document("barrier", sc);
    j["gamma"] = sc.speeds().gamma();
    j["vertices"] = Json::array();
    for (const Vec3& v : mesh.vertices) j["vertices"].push_back(json_point(v));
    j["triangles"] = Json::array();
    for (const auto& t : mesh.triangles) j["triangles"].push_back(Json::array({t[0], t[1], t[2]}));
    j["warnings"] = target->warnings();
    write_json(out, j);
  } else if (format == "ply") {  // ASCII PLY 1.0, read by MeshLab, Blender and ParaView
    out << "ply\nformat ascii 1.0\ncomment tptdg barrier surface B = 0\nelement vertex " << mesh.vertices.size()
        << "\nproperty double x\nproperty double y\nproperty double z\nelement face " << mesh.triangles.size()
        << "\nproperty list uchar int vertex_indices\nend_header\n";
    for (const Vec3& v : mesh.vertices) {
      out << format_shortest(v.x()) << " " << format_shortest(v.y()) << " " << format_shortest(v.z()) << "\n";
    }
    for (const auto& t : mesh.triangles) out << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
  } else if (format == "obj") {  // Wavefront OBJ: 1-based indices
    out << "# tptdg barrier surface B = 0\n";
    for (const Vec3& v : mesh.vertices) {
      out << "v " << format_shortest(v.x()) << " " << format_shortest(v.y()) << " " << format_shortest(v.z()) << "\n";
    }
    for (const auto& t : mesh.triangles) out << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
  } else {
    TextTable t;
    t.row("pursuer (fixed)", format_shortest_point(pursuer));
    t.row("gamma = vE/vP", format_number(sc.speeds().gamma()));
    t.row("vertices", std::to_string(mesh.vertices.size()));
    t.row("triangles", std::to_string(mesh.triangles.size()) + " (a closed surface)");
    t.print(out);
  }
}

}  // namespace

int barrier_command(int argc, char** argv, std::ostream& out) {
  cxxopts::Options options("tptdg-figure barrier",
                           "The barrier curve B = 0 for the pursuer fixed at its position: the evader "
                           "starts from which the pursuer can no longer win.");
  add_scenario_options(options);
  add_capture_radius_option(options);
  options.add_options()
      ("points", "number of points (>= 8), spaced evenly along the curve; 3-D: about that many mesh "
                 "vertices (default 642)",
       cxxopts::value<std::string>()->default_value("400"))
      ("format", "json, csv (x,y rows; a blank line between loops) or text; 3-D: json, ply, obj or text",
       cxxopts::value<std::string>()->default_value("json"));
  cxxopts::ParseResult args;
  if (parse_or_help(options, argc, argv, args, out)) return k_exit_ok;
  const int points = parse_whole_argument(args["points"].as<std::string>(), "--points", 8,
                                          static_cast<int>(limits::barrier_points.value));
  // The curve is where every evader start has B = 0: the evader's position is not an input.
  const Scenario sc = scenario_from(args, Scenario::EvaderPosition::not_needed);
  if (sc.dimension() == 3) {
    write_barrier_surface(out, sc, format_from(args, {"json", "ply", "obj", "text"}),
                          args.count("points") ? points : k_default_surface_vertices);
    return k_exit_ok;
  }
  const std::string format = format_from(args, {"json", "csv", "text"});
  const auto target = sc.target->build();
  validate_speeds(sc.speeds());
  print_warnings("barrier", target->warnings());
  const double radius = sc.simulation.capture_radius.value_or(0.0);
  const BarrierCurve curve = barrier_curve(*target, *sc.pursuer.position, sc.speeds().gamma(), points, radius);

  if (format == "json") {
    Json j = json_document("barrier", sc);
    j["gamma"] = sc.speeds().gamma();
    if (radius > 0.0) j["capture_radius"] = radius;  // absent for point capture: output unchanged
    const auto to_array = [](const std::vector<Vec2>& ps) {
      Json a = Json::array();
      for (const auto& p : ps) a.push_back(json_point(p));
      return a;
    };
    j["points"] = to_array(curve.points());
    j["loops"] = Json::array();
    for (const auto& l : curve.loops) j["loops"].push_back(to_array(l));
    j["warnings"] = target->warnings();
    write_json(out, j);
  } else if (format == "csv") {
    out << "x,y\n";
    for (std::size_t i = 0; i < curve.loops.size(); ++i) {
      if (i > 0) out << "\n";
      for (const auto& p : curve.loops[i]) out << format_shortest(p.x()) << "," << format_shortest(p.y()) << "\n";
    }
  } else {
    TextTable t;
    t.row("pursuer (fixed)", format_shortest_point(*sc.pursuer.position));
    t.row("gamma = vE/vP", format_number(sc.speeds().gamma()));
    if (radius > 0.0) t.row("capture radius l", format_number(radius) + " (the curve B_l = 0)");
    t.row("closed loops", std::to_string(curve.loops.size()));
    t.row("points", std::to_string(curve.points().size()));
    t.print(out);
    for (const auto& p : curve.points()) out << "  " << format_shortest_point(p) << "\n";
  }
  return k_exit_ok;
}

}  // namespace tptdg::cli
