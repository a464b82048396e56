#include "scenario_options.hpp"

#include <iostream>

#include "tptdg/error.hpp"
#include "tptdg/parse.hpp"
#include "tptdg/format.hpp"

namespace tptdg::cli {

void add_scenario_options(cxxopts::Options& options) {
  options.positional_help("[SCENARIO.yaml]");
  options.add_options()
      ("scenario", "scenario file (YAML); flags override it", cxxopts::value<std::string>())
      ("target", "target h(x,y) <= 0, e.g. \"x^2 + y^2 - 1\"", cxxopts::value<std::string>())
      ("interior-point", "a point X,Y with h < 0 (else one is searched for)", cxxopts::value<std::string>())
      ("strict", "treat a non-convex or non-smooth target as an error")
      ("pursuer", "pursuer start X,Y", cxxopts::value<std::string>())
      ("evader", "evader start X,Y", cxxopts::value<std::string>())
      ("vp", "pursuer speed (> ve)", cxxopts::value<std::string>())
      ("ve", "evader speed (< vp)", cxxopts::value<std::string>())
      ("attack-solver", "attack-point solver: ipopt or newton", cxxopts::value<std::string>())
      ("h,help", "show this help");
  options.parse_positional({"scenario"});
}

void add_simulation_options(cxxopts::Options& options) {
  options.add_options("simulation")
      ("pursuer-strategy", "optimal | pure-pursuit | straight:X,Y", cxxopts::value<std::string>())
      ("evader-strategy", "optimal | pure-evasion | straight:X,Y", cxxopts::value<std::string>())
      ("dt", "time step (> 0)", cxxopts::value<std::string>())
      ("t-max", "stop at this time (> 0)", cxxopts::value<std::string>());
  add_capture_radius_option(options, "simulation");
}

void add_capture_radius_option(cxxopts::Options& options, const std::string& group) {
  options.add_options(group)
      ("capture-radius", "capture when |xP - xE| <= this; when given, the solution uses it too "
                         "(default: point capture, simulated with 1e-3 x initial distance)",
       cxxopts::value<std::string>());
}

bool parse_or_help(cxxopts::Options& options, int argc, char** argv, cxxopts::ParseResult& out,
                   std::ostream& help) {
  out = options.parse(argc, argv);
  if (out.count("help")) {
    help << options.help();
    return true;
  }
  if (!out.unmatched().empty()) {
    throw Error("unexpected argument '" + out.unmatched().front() + "'; give at most one scenario file");
  }
  return false;
}

Scenario scenario_from(const cxxopts::ParseResult& args, Scenario::EvaderPosition evader_position) {
  Scenario s;
  s.source = "command line";
  if (args.count("scenario")) s = load_scenario(args["scenario"].as<std::string>());
  const auto flag = [&](const char* name) -> std::optional<std::string> {
    if (!args.count(name)) return std::nullopt;
    return args[name].as<std::string>();
  };
  if (auto t = flag("target")) {
    s.target = TargetSpec{};
    s.target->expression = *t;
  }
  if (auto p = flag("interior-point")) {
    if (!s.target) throw Error("--interior-point needs a target: pass --target EXPR or a scenario file");
    s.target->interior_point = parse_point_argument(*p, "--interior-point");
  }
  if (args.count("strict")) {
    if (!s.target) throw Error("--strict needs a target: pass --target EXPR or a scenario file");
    s.target->strict = true;
  }
  if (auto p = flag("pursuer")) s.pursuer.position = parse_point_argument(*p, "--pursuer");
  if (auto p = flag("evader")) s.evader.position = parse_point_argument(*p, "--evader");
  if (auto v = flag("vp")) s.pursuer.speed = parse_number_argument(*v, "--vp");
  if (auto v = flag("ve")) s.evader.speed = parse_number_argument(*v, "--ve");
  if (auto a = flag("attack-solver")) s.attack_solver = parse_attack_solver(*a);
  // Simulation flags exist only on commands that added them; count() is 0 elsewhere.
  if (auto v = flag("pursuer-strategy")) s.pursuer.strategy = *v;
  if (auto v = flag("evader-strategy")) s.evader.strategy = *v;
  if (auto v = flag("dt")) s.simulation.dt = parse_number_argument(*v, "--dt");
  if (auto v = flag("t-max")) s.simulation.t_max = parse_number_argument(*v, "--t-max");
  if (auto v = flag("capture-radius")) s.simulation.capture_radius = parse_number_argument(*v, "--capture-radius");
  s.require_complete(evader_position);
  return s;
}

std::string format_from(const cxxopts::ParseResult& args, std::initializer_list<const char*> allowed) {
  const std::string f = args["format"].as<std::string>();
  std::string list;
  for (const char* a : allowed) {
    if (f == a) return f;
    list += (list.empty() ? "" : ", ") + std::string(a);
  }
  throw Error("unknown --format " + quote_input(f) + "; use one of " + list);
}

}  // namespace tptdg::cli

namespace tptdg::cli {

void print_warnings(const char* command, const std::vector<std::string>& warnings) {
  for (const auto& w : warnings) std::cerr << "tptdg-figure " << command << ": warning: " << w << "\n";
}

}  // namespace tptdg::cli
