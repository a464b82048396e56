#include <array>

#include "json_output.hpp"
#include "run.hpp"
#include "scenario_options.hpp"
#include "text_table.hpp"
#include "tptdg/capture_radius.hpp"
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
  const GameState start = sc.state();
  // Checked before the first row goes out: simulate() would only find them after it.
  validate_speeds(sc.speeds());
  validate_state(start);
  if (sc.simulation.capture_radius) validate_capture_radius(*sc.simulation.capture_radius, start.pursuer, start.evader);
  const auto run = [&](const TrajectorySink& sink) {
    return simulate(*target, start, sc.speeds(), *pursuer, *evader, sc.simulation, sink);
  };
  const auto row = [](const TrajectorySample& s) {
    return std::array{s.t, s.state.pursuer.x(), s.state.pursuer.y(), s.state.evader.x(), s.state.evader.y(), s.barrier};
  };

  // Rows go out as they are computed (this command streams: run.cpp), the summary after them.
  if (format == "json") {
    Json head = json_document("simulate", sc);
    head["dt"] = sc.simulation.dt;
    head["strategies"] = {{"pursuer", pursuer->name()}, {"evader", evader->name()}};
    JsonRowStream document(out, head, "trajectory");
    const SimulationResult r = run([&](const TrajectorySample& s) { document.row(row(s)); });
    Json tail;
    tail["outcome"] = to_string(r.outcome);
    tail["t_final"] = r.t_final;
    tail["t_switch"] = r.t_switch ? Json(*r.t_switch) : Json(nullptr);
    tail["final"] = {{"pursuer", json_point(r.final_state.pursuer)}, {"evader", json_point(r.final_state.evader)}};
    tail["capture_radius"] = r.capture_radius;
    tail["warnings"] = target->warnings();
    document.finish(tail);
  } else if (format == "csv") {
    out << "t,xP,yP,xE,yE,B\n";
    const SimulationResult r = run([&](const TrajectorySample& s) {
      const auto values = row(s);
      for (std::size_t i = 0; i < values.size(); ++i) out << (i > 0 ? "," : "") << format_shortest(values[i]);
      out << "\n";
    });
    out << "# outcome=" << to_string(r.outcome) << " t_final=" << format_shortest(r.t_final)
        << " t_switch=" << (r.t_switch ? format_shortest(*r.t_switch) : "none") << "\n";
  } else {
    const SimulationResult r = run([](const TrajectorySample&) {});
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

}  // namespace tptdg::cli
