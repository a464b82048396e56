#include "json_output.hpp"
#include "run.hpp"
#include "scenario_options.hpp"
#include "text_table.hpp"
#include "tptdg/format.hpp"
#include "tptdg/game.hpp"
#include "tptdg/parse.hpp"
#include "tptdg/team/team_game.hpp"

namespace tptdg::cli {
namespace {

// The start as given: (x, y), or (x, y, z) in a 3-D scenario.
std::string start_text(const PlayerSpec& p) {
  return p.z ? format_shortest_point(Vec3(p.position->x(), p.position->y(), *p.z)) : format_shortest_point(*p.position);
}

template <int D>
void print_text(std::ostream& out, const Scenario& sc, const TargetSet<D>& target, const GameSolutionOf<D>& s) {
  TextTable t;
  t.row("target", target.description());
  t.row("pursuer", start_text(sc.pursuer) + ", speed " + format_shortest(*sc.pursuer.speed));
  t.row("evader", start_text(sc.evader) + ", speed " + format_shortest(*sc.evader.speed));
  t.row("gamma = vE/vP", format_number(s.gamma));
  const bool equal = s.gamma == 1.0;
  if (equal) {
    t.row("bisector", std::string(D == 3 ? "evader's half-space" : "evader's half-plane") + " n.z >= c, n = " + format_point(s.bisector.normal) + ", c = " +
                          format_number(s.bisector.offset));
    t.row("support point", format_point(s.projection.point) + " (furthest point of the target along n)");
  } else {
    t.row(D == 3 ? "Apollonius sphere" : "Apollonius circle", "centre " + format_point(s.apollonius.center) + ", radius " +
                                   format_number(s.apollonius.radius) + " (length units)");
    t.row("projection of centre", format_point(s.projection.point));
  }
  const bool radius = s.capture_radius > 0.0;
  if (radius) {
    t.row("capture radius l", format_number(s.capture_radius) +
                                  " (evader's region: the oval |z - xE| <= gamma (|z - xP| - l))");
    t.row("best capture-circle point", format_point(s.capture_pursuer_point) + " (B_l = B with the pursuer there)");
  }
  t.row(radius ? (equal ? "barrier B1_l" : "barrier B_l") : equal ? "barrier B1" : "barrier B",
        format_number(s.barrier) + (s.barrier > 0.0 ? "  (capture set)" : "  (attack set)"));
  if (!s.dispersal.empty()) {
    std::string points;
    for (const Vec<D>& p : s.dispersal) points += (points.empty() ? "" : ", ") + format_point(p);
    t.row("dispersal", std::to_string(s.dispersal.size()) + " nearest points: " + points);
  }
  t.row("winner", to_string(s.winner));
  const bool capture = s.game == GameKind::capture;
  t.row("game", std::string(to_string(s.game)) + " game");
  t.row(capture ? "value Vc" : "value Va",
        !s.no_value.empty() ? s.no_value
        : format_number(s.value) + (capture ? " (distance from the target at capture)"
                                            : " (pursuer's distance to x† when the evader arrives)"));
  t.row(capture ? "capture point x*" : "attack point x†", format_point(s.point));
  t.row("time to terminal point", format_number(s.terminal_time) + " (time units)");
  t.row("pursuer heading", format_point(s.u_pursuer));
  t.row("evader heading", format_point(s.u_evader));
  if (!capture) {
    t.row("attack solver", std::string(to_string(s.attack.solver)) + ": " + s.attack.status + ", " +
                               std::to_string(s.attack.iterations) + " iterations");
  }
  t.print(out);
}

std::string player_names(const std::vector<team::Player>& side, const std::vector<int>& indices) {
  std::string out;
  for (const int i : indices) out += (out.empty() ? "" : ", ") + side[i].name;
  return out.empty() ? "none" : out;
}

void print_team_text(std::ostream& out, const Target& target, const team::TeamGame& g, int max_group,
                     const team::TeamSolution& s) {
  TextTable summary;
  summary.row("target", target.description());
  summary.row("players", std::to_string(g.pursuers.size()) + " pursuers, " + std::to_string(g.evaders.size()) + " evaders");
  summary.row("max group", std::to_string(max_group) + " pursuers");
  summary.row("guaranteed captures", std::to_string(s.guaranteed_captures()));
  std::vector<int> free = s.free_evaders;
  summary.row("free evaders", player_names(g.evaders, free));
  summary.print(out);
  out << "\n";
  GridTable players;
  players.row({"player", "position", "speed"});
  for (const auto* side : {&g.pursuers, &g.evaders}) {
    for (const team::Player& p : *side) players.row({p.name, format_shortest_point(p.position), format_shortest(p.speed)});
  }
  players.print(out);
  out << "\nbarriers B (> 0: stopped), pursuer alone and the whole team against each evader:\n";
  GridTable matrix;
  std::vector<std::string> header = {""};
  for (const team::Player& e : g.evaders) header.push_back(e.name);
  matrix.row(header);
  for (std::size_t i = 0; i < g.pursuers.size(); ++i) {
    std::vector<std::string> row = {g.pursuers[i].name};
    for (const double b : s.pairwise_barrier[i]) row.push_back(format_number(b));
    matrix.row(row);
  }
  std::vector<std::string> team_row = {"team"};
  for (const double b : s.team_barrier) team_row.push_back(format_number(b));
  matrix.row(team_row);
  matrix.print(out);
  out << "\nassignment:\n";
  GridTable assignment;
  assignment.row({"evader", "pursuers", "barrier"});
  for (const team::Group& group : s.assignment) {
    assignment.row({g.evaders[group.evader].name, player_names(g.pursuers, group.pursuers), format_number(group.barrier)});
  }
  for (const int j : s.free_evaders) assignment.row({g.evaders[j].name, "none (free)", ""});
  assignment.print(out);
}

}  // namespace

int solve_command(int argc, char** argv, std::ostream& out) {
  cxxopts::Options options("tptdg-figure solve", "Solves the target-defense game at one state.");
  add_scenario_options(options);
  add_capture_radius_option(options);
  options.add_options()("format", "json or text", cxxopts::value<std::string>()->default_value("text"))
      ("max-group", "team scenarios: pursuers per group at most (>= 1)", cxxopts::value<std::string>()->default_value("2"));
  cxxopts::ParseResult args;
  if (parse_or_help(options, argc, argv, args, out)) return k_exit_ok;
  const std::string format = format_from(args, {"json", "text"});
  const int max_group = parse_whole_argument(args["max-group"].as<std::string>(), "--max-group", 1, 64);
  const Scenario sc = scenario_from(args, Scenario::EvaderPosition::required, Teams::allowed);
  if (sc.is_team()) {
    const auto target = sc.target->build();
    const team::TeamGame game = team::team_game_of(sc);
    const team::TeamSolution s = team::solve_team(*target, game, {max_group});
    std::vector<std::string> warnings = target->warnings();
    warnings.insert(warnings.end(), s.warnings.begin(), s.warnings.end());
    print_warnings("solve", warnings);
    if (format == "json") write_json(out, team_solve_json(sc, *target, game, max_group, s, warnings));
    else print_team_text(out, *target, game, max_group, s);
    return k_exit_ok;
  }
  if (sc.dimension() == 3) {
    const auto target3 = sc.target->build3();
    const GameSolution3 s = solve_game(*target3, sc.state3(), sc.speeds(),
                                       {sc.attack_solver.value_or(AttackSolver::ipopt), true,
                                        sc.simulation.capture_radius.value_or(0.0)});
    std::vector<std::string> warnings = target3->warnings();
    warnings.insert(warnings.end(), s.warnings.begin(), s.warnings.end());
    print_warnings("solve", warnings);
    if (format == "json") write_json(out, solve_json(sc, *target3, s, warnings));
    else print_text(out, sc, *target3, s);
    return k_exit_ok;
  }
  const auto target = sc.target->build();
  const GameSolution s = solve_game(*target, sc.state(), sc.speeds(),
                                    {sc.attack_solver.value_or(AttackSolver::ipopt), true,
                                     sc.simulation.capture_radius.value_or(0.0)});
  std::vector<std::string> warnings = target->warnings();
  warnings.insert(warnings.end(), s.warnings.begin(), s.warnings.end());
  print_warnings("solve", warnings);
  if (format == "json") write_json(out, solve_json(sc, *target, s, warnings));
  else print_text(out, sc, *target, s);
  return k_exit_ok;
}

}  // namespace tptdg::cli
