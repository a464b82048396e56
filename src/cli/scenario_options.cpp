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
      ("target", "target h(x,y) <= 0, e.g. \"x^2 + y^2 - 1\"; h(x,y,z) in 3-D", cxxopts::value<std::string>())
      ("interior-point", "a point X,Y with h < 0 (else one is searched for); X,Y,Z in 3-D", cxxopts::value<std::string>())
      ("strict", "treat a non-convex or non-smooth target as an error")
      ("pursuer", "pursuer start X,Y, or X,Y,Z in 3-D (repeat for a team)", cxxopts::value<std::string>())
      ("evader", "evader start X,Y, or X,Y,Z in 3-D (repeat for a team)", cxxopts::value<std::string>())
      ("vp", "pursuer speed (> ve); a team: one value, or V1,V2,... one per pursuer", cxxopts::value<std::string>())
      ("ve", "evader speed (< vp); a team: one value, or V1,V2,... one per evader", cxxopts::value<std::string>())
      ("attack-solver", "attack-point solver: ipopt or newton", cxxopts::value<std::string>())
      ("h,help", "show this help");
  options.parse_positional({"scenario"});
}

void add_simulation_options(cxxopts::Options& options) {
  options.add_options("simulation")
      ("pursuer-strategy", "optimal | pure-pursuit | straight:X,Y (X,Y,Z in 3-D)", cxxopts::value<std::string>())
      ("evader-strategy", "optimal | pure-evasion | straight:X,Y (X,Y,Z in 3-D)", cxxopts::value<std::string>())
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

namespace {

// Every value of a flag given several times, in order.
std::vector<std::string> all_values(const cxxopts::ParseResult& args, const std::string& name) {
  std::vector<std::string> out;
  for (const auto& kv : args.arguments()) {
    if (kv.key() == name) out.push_back(kv.value());
  }
  return out;
}

// Repeated --pursuer (or --evader) replaces the side's positions; another number of players than
// the scenario's makes new ones, named by place, with the side's speed if all had the same.
void apply_positions(std::vector<PlayerSpec>& side, const std::vector<std::string>& values, const char* flag,
                     const char* prefix) {
  if (values.empty()) return;
  if (values.size() != side.size()) {
    std::optional<double> speed = side.front().speed;
    for (const PlayerSpec& p : side) {
      if (p.speed != speed) speed.reset();
    }
    side.assign(values.size(), PlayerSpec{});
    for (std::size_t k = 0; k < side.size(); ++k) {
      side[k].name = prefix + std::to_string(k + 1);
      side[k].speed = speed;
    }
  }
  for (std::size_t k = 0; k < side.size(); ++k) {
    const std::vector<double> v = parse_coordinates_argument(values[k], flag);
    side[k].position = Vec2(v[0], v[1]);
    side[k].z = v.size() == 3 ? std::optional<double>(v[2]) : std::nullopt;
  }
}

// --vp (or --ve): one speed for every player of the side, or one per player (comma-separated or
// repeated). A side of one player takes the last flag, as the two-player game always did.
void apply_speeds(std::vector<PlayerSpec>& side, std::vector<std::string> values, const std::string& flag,
                  const char* players) {
  if (side.size() == 1 && values.size() > 1) values.erase(values.begin(), values.end() - 1);
  std::vector<double> speeds;
  for (const std::string& v : values) {
    for (std::size_t start = 0;;) {
      const std::size_t comma = v.find(',', start);
      speeds.push_back(parse_number_argument(v.substr(start, comma - start), flag));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
  }
  if (speeds.empty()) return;
  if (speeds.size() != 1 && speeds.size() != side.size()) {
    throw Error(flag + " has " + std::to_string(speeds.size()) + " values for " + std::to_string(side.size()) + " " + players +
                ": give one value, or one per player");
  }
  for (std::size_t k = 0; k < side.size(); ++k) side[k].speed = speeds[speeds.size() == 1 ? 0 : k];
}

}  // namespace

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

Scenario scenario_from(const cxxopts::ParseResult& args, Scenario::EvaderPosition evader_position, Teams teams) {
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
    if (s.target->dimension() == 3) {
      // Unused by the built-in 3-D shapes, which know their centre is inside.
      const std::vector<double> v = parse_coordinates_argument(*p, "--interior-point");
      if (v.size() != 3) throw Error("--interior-point " + quote_input(*p) + ": the target is 3-D; give X,Y,Z");
      s.target->interior_point3 = Vec3(v[0], v[1], v[2]);
    } else {
      s.target->interior_point = parse_point_argument(*p, "--interior-point");
    }
  }
  if (args.count("strict")) {
    if (!s.target) throw Error("--strict needs a target: pass --target EXPR or a scenario file");
    s.target->strict = true;
  }
  std::vector<PlayerSpec> pursuers = s.is_team() ? s.pursuers : std::vector<PlayerSpec>{s.pursuer};
  std::vector<PlayerSpec> evaders = s.is_team() ? s.evaders : std::vector<PlayerSpec>{s.evader};
  apply_positions(pursuers, all_values(args, "pursuer"), "--pursuer", "P");
  apply_positions(evaders, all_values(args, "evader"), "--evader", "E");
  apply_speeds(pursuers, all_values(args, "vp"), "--vp", "pursuers");
  apply_speeds(evaders, all_values(args, "ve"), "--ve", "evaders");
  set_players(s, std::move(pursuers), std::move(evaders));
  if (auto a = flag("attack-solver")) s.attack_solver = parse_attack_solver(*a);
  // Simulation flags exist only on commands that added them; count() is 0 elsewhere.
  if (auto v = flag("pursuer-strategy")) s.pursuer.strategy = *v;
  if (auto v = flag("evader-strategy")) s.evader.strategy = *v;
  if (auto v = flag("dt")) s.simulation.dt = parse_number_argument(*v, "--dt");
  if (auto v = flag("t-max")) s.simulation.t_max = parse_number_argument(*v, "--t-max");
  if (auto v = flag("capture-radius")) s.simulation.capture_radius = parse_number_argument(*v, "--capture-radius");
  if (teams == Teams::allowed && s.is_team()) s.require_complete_team();
  else s.require_complete(evader_position);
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
