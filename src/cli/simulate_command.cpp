#include <array>
#include <functional>

#include "json_output.hpp"
#include "run.hpp"
#include "scenario_options.hpp"
#include "text_table.hpp"
#include "tptdg/capture_radius.hpp"
#include "tptdg/error.hpp"
#include "tptdg/format.hpp"
#include "tptdg/parse.hpp"
#include "tptdg/simulate.hpp"
#include "tptdg/team/team_simulate.hpp"

namespace tptdg::cli {
namespace {

// A team scenario: pursuers play parallel navigation in their group (pure pursuit when free),
// evaders their scenario strategies (or --evader-strategy for all).
int simulate_team_command(const cxxopts::ParseResult& args, const Scenario& sc, const std::string& format, std::ostream& out) {
  if (format == "csv") throw Error("--format csv: a team game is written as json or text");
  team::TeamSimulationOptions o = team::team_simulation_options_of(sc);
  o.team.max_group = parse_whole_argument(args["max-group"].as<std::string>(), "--max-group", 1, 64);
  o.reassign = team::parse_reassign(args["reassign"].as<std::string>());
  if (args.count("evader-strategy")) o.evader_strategies.assign(sc.evaders.size(), args["evader-strategy"].as<std::string>());
  const team::TeamGame game = team::team_game_of(sc);
  const auto target = sc.target->build();
  print_warnings("simulate", target->warnings());
  team::validate_team_simulation(game, o);  // before the first row goes out
  const auto run = [&](const std::function<void(const team::TeamStep&)>& on_step) {
    return team::simulate_team(*target, game, o, on_step);
  };
  if (format == "json") {
    Json head = json_document("simulate", sc);
    head["dt"] = sc.simulation.dt;
    head["max_group"] = o.team.max_group;
    head["reassign"] = args["reassign"].as<std::string>();
    JsonRowStream document(out, head, "trajectory");
    std::vector<double> row;
    const team::TeamPlay r = run([&](const team::TeamStep& s) {
      row.assign(1, s.t);
      for (const Vec2& p : s.pursuers) row.insert(row.end(), {p.x(), p.y()});
      for (const Vec2& e : s.evaders) row.insert(row.end(), {e.x(), e.y()});
      document.row(row);
    });
    const Json tail = team_simulation_json(game, r, target->warnings());
    document.finish(tail);
  } else {
    const team::TeamPlay r = run({});
    GridTable t;
    t.row({"evader", "outcome", "t", "by", "final"});
    for (std::size_t j = 0; j < game.evaders.size(); ++j) {
      const team::TeamEvaderResult& e = r.evaders[j];
      t.row({game.evaders[j].name, to_string(e.outcome), format_number(e.t),
             e.by.empty() ? "" : game.pursuers[e.by[0]].name, format_point(e.final)});
    }
    t.print(out);
  }
  return k_exit_ok;
}

// The two-player game in R^D: rows t, the pursuer's D coordinates, the evader's, B.
template <class T, int D = T::dimension>
int simulate_pair_command(const Scenario& sc, const T& target, const GameStateOf<D>& start, const std::string& format,
                          std::ostream& out) {
  const auto pursuer = make_strategy<D>(Role::pursuer, sc.pursuer.strategy);
  const auto evader = make_strategy<D>(Role::evader, sc.evader.strategy);
  print_warnings("simulate", target.warnings());
  // Checked before the first row goes out: simulate() would only find them after it.
  validate_simulation(start, sc.speeds(), sc.simulation);
  const auto run = [&](const TrajectorySinkOf<D>& sink) {
    return simulate(target, start, sc.speeds(), *pursuer, *evader, sc.simulation, sink);
  };
  const auto row = [](const TrajectorySampleOf<D>& s) {
    std::array<double, 2 * D + 2> values;
    values[0] = s.t;
    for (int k = 0; k < D; ++k) {
      values[static_cast<std::size_t>(1 + k)] = s.state.pursuer[k];
      values[static_cast<std::size_t>(1 + D + k)] = s.state.evader[k];
    }
    values[2 * D + 1] = s.barrier;
    return values;
  };

  // Rows go out as they are computed (this command streams: run.cpp), the summary after them.
  if (format == "json") {
    Json head = json_document("simulate", sc);
    head["dt"] = sc.simulation.dt;
    head["strategies"] = {{"pursuer", pursuer->name()}, {"evader", evader->name()}};
    JsonRowStream document(out, head, "trajectory");
    const SimulationResultOf<D> r = run([&](const TrajectorySampleOf<D>& s) { document.row(row(s)); });
    Json tail;
    tail["outcome"] = to_string(r.outcome);
    tail["t_final"] = r.t_final;
    tail["t_switch"] = r.t_switch ? Json(*r.t_switch) : Json(nullptr);
    tail["final"] = {{"pursuer", json_point(r.final_state.pursuer)}, {"evader", json_point(r.final_state.evader)}};
    tail["capture_radius"] = r.capture_radius;
    tail["warnings"] = target.warnings();
    document.finish(tail);
  } else if (format == "csv") {
    out << (D == 3 ? "t,xP,yP,zP,xE,yE,zE,B\n" : "t,xP,yP,xE,yE,B\n");
    const SimulationResultOf<D> r = run([&](const TrajectorySampleOf<D>& s) {
      const auto values = row(s);
      for (std::size_t i = 0; i < values.size(); ++i) out << (i > 0 ? "," : "") << format_shortest(values[i]);
      out << "\n";
    });
    out << "# outcome=" << to_string(r.outcome) << " t_final=" << format_shortest(r.t_final)
        << " t_switch=" << (r.t_switch ? format_shortest(*r.t_switch) : "none") << "\n";
  } else {
    const SimulationResultOf<D> r = run([](const TrajectorySampleOf<D>&) {});
    TextTable t;
    t.row("strategies", "pursuer " + pursuer->name() + ", evader " + evader->name());
    t.row("outcome", to_string(r.outcome));
    t.row("final time", format_number(r.t_final) + " (time units)");
    t.row("barrier crossing", r.t_switch ? "t = " + format_number(*r.t_switch) : "none");
    t.row("pursuer ends at", format_point(r.final_state.pursuer));
    t.row("evader ends at", format_point(r.final_state.evader));
    t.row("capture radius", format_number(r.capture_radius) + " (length units)");
    t.row("steps", std::to_string(r.steps) + " of dt = " + format_shortest(sc.simulation.dt));
    t.print(out);
  }
  return k_exit_ok;
}

}  // namespace

int simulate_command(int argc, char** argv, std::ostream& out) {
  cxxopts::Options options("tptdg-figure simulate",
                           "Plays the game with feedback strategies (controls held over each step of "
                           "length --dt) until capture, attack or --t-max.");
  add_scenario_options(options);
  add_simulation_options(options);
  options.add_options()("format", "json, csv (t,xP,yP,xE,yE,B rows, t,xP,yP,zP,xE,yE,zE,B in 3-D, then a # summary line) or text",
                        cxxopts::value<std::string>()->default_value("json"))
      ("max-group", "team scenarios: pursuers per group at most (>= 1)", cxxopts::value<std::string>()->default_value("2"))
      ("reassign", "team scenarios: reassign pursuers after a capture (events) or never",
       cxxopts::value<std::string>()->default_value("events"));
  cxxopts::ParseResult args;
  if (parse_or_help(options, argc, argv, args, out)) return k_exit_ok;
  const std::string format = format_from(args, {"json", "csv", "text"});
  Scenario sc = scenario_from(args, Scenario::EvaderPosition::required, Teams::allowed);
  if (sc.is_team()) return simulate_team_command(args, sc, format, out);
  sc.simulation.attack_solver = sc.attack_solver.value_or(AttackSolver::newton);
  validate(sc.simulation);
  if (sc.dimension() == 3) return simulate_pair_command(sc, *sc.target->build3(), sc.state3(), format, out);
  return simulate_pair_command(sc, *sc.target->build(), sc.state(), format, out);
}

}  // namespace tptdg::cli
