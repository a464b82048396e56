#include "json_output.hpp"
#include "run.hpp"
#include "scenario_options.hpp"
#include "text_table.hpp"
#include "tptdg/format.hpp"
#include "tptdg/simulate.hpp"

namespace tptdg::cli {

int simulate_command(int argc, char** argv, std::ostream& out) {
  cxxopts::Options options("tptdg-figure simulate",
                           "Plays the game with feedback strategies (controls held over each step of "
                           "length --dt) until capture, attack or --t-max.");
  add_scenario_options(options);
  add_simulation_options(options);
  options.add_options()("format", "json, csv (t,xP,yP,xE,yE,B rows after # summary lines) or text",
                        cxxopts::value<std::string>()->default_value("json"));
  cxxopts::ParseResult args;
  if (parse_or_help(options, argc, argv, args, out)) return k_exit_ok;
  const std::string format = format_from(args, {"json", "csv", "text"});
  Scenario sc = scenario_from(args);
  sc.simulation.attack_solver = sc.attack_solver.value_or(AttackSolver::newton);
  validate(sc.simulation);
  const auto pursuer = make_strategy(Role::pursuer, sc.pursuer.strategy);
  const auto evader = make_strategy(Role::evader, sc.evader.strategy);
  const auto target = sc.target->build();
  print_warnings("simulate", target->warnings());
  const SimulationResult r = simulate(*target, sc.state(), sc.speeds(), *pursuer, *evader, sc.simulation);

  if (format == "json") {
    Json j = json_document("simulate", sc);
    j["outcome"] = to_string(r.outcome);
    j["t_final"] = r.t_final;
    j["t_switch"] = r.t_switch ? Json(*r.t_switch) : Json(nullptr);
    j["final"] = {{"pursuer", json_point(r.final_state.pursuer)}, {"evader", json_point(r.final_state.evader)}};
    j["capture_radius"] = r.capture_radius;
    j["dt"] = sc.simulation.dt;
    j["strategies"] = {{"pursuer", pursuer->name()}, {"evader", evader->name()}};
    Json rows = Json::array();
    for (const auto& s : r.trajectory) {
      rows.push_back({s.t, s.state.pursuer.x(), s.state.pursuer.y(), s.state.evader.x(), s.state.evader.y(), s.barrier});
    }
    j["trajectory"] = std::move(rows);
    j["warnings"] = target->warnings();
    write_json(out, j);
  } else if (format == "csv") {
    out << "# outcome=" << to_string(r.outcome) << " t_final=" << format_shortest(r.t_final)
        << " t_switch=" << (r.t_switch ? format_shortest(*r.t_switch) : "none") << "\n";
    out << "t,xP,yP,xE,yE,B\n";
    for (const auto& s : r.trajectory) {
      for (const double v : {s.t, s.state.pursuer.x(), s.state.pursuer.y(), s.state.evader.x(), s.state.evader.y()}) {
        out << format_shortest(v) << ",";
      }
      out << format_shortest(s.barrier) << "\n";
    }
  } else {
    TextTable t;
    t.row("strategies", "pursuer " + pursuer->name() + ", evader " + evader->name());
    t.row("outcome", to_string(r.outcome));
    t.row("final time", format_number(r.t_final) + " (time units)");
    t.row("barrier crossing", r.t_switch ? "t = " + format_number(*r.t_switch) : "none");
    t.row("pursuer ends at", format_point(r.final_state.pursuer));
    t.row("evader ends at", format_point(r.final_state.evader));
    t.row("capture radius", format_number(r.capture_radius) + " (length units)");
    t.row("steps", std::to_string(r.trajectory.size() - 1) + " of dt = " + format_shortest(sc.simulation.dt));
    t.print(out);
  }
  return k_exit_ok;
}

}  // namespace tptdg::cli
