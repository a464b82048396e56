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

namespace tptdg::cli {

int barrier_command(int argc, char** argv, std::ostream& out) {
  cxxopts::Options options("tptdg-figure barrier",
                           "The barrier curve B = 0 for the pursuer fixed at its position: the evader "
                           "starts from which the pursuer can no longer win.");
  add_scenario_options(options);
  add_capture_radius_option(options);
  options.add_options()
      ("points", "number of points (>= 8), spaced evenly along the curve",
       cxxopts::value<std::string>()->default_value("400"))
      ("format", "json, csv (x,y rows; a blank line between loops) or text",
       cxxopts::value<std::string>()->default_value("json"));
  cxxopts::ParseResult args;
  if (parse_or_help(options, argc, argv, args, out)) return k_exit_ok;
  const std::string format = format_from(args, {"json", "csv", "text"});
  const int points = parse_whole_argument(args["points"].as<std::string>(), "--points", 8,
                                          static_cast<int>(limits::barrier_points.value));
  // The curve is where every evader start has B = 0: the evader's position is not an input.
  const Scenario sc = scenario_from(args, Scenario::EvaderPosition::not_needed);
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
