#pragma once
// The flags every scenario-taking command shares; flags override the scenario file.

#include <cxxopts.hpp>

#include "tptdg/scenario.hpp"

namespace tptdg::cli {

/// Adds SCENARIO (positional) and --target, --interior-point, --strict, --pursuer, --evader,
/// --vp, --ve, --attack-solver.
void add_scenario_options(cxxopts::Options& options);
/// Also --pursuer-strategy, --evader-strategy, --dt, --t-max, --capture-radius.
void add_simulation_options(cxxopts::Options& options);
/// --capture-radius alone (for solve and barrier), in the help's `group`.
void add_capture_radius_option(cxxopts::Options& options, const std::string& group = "");

/// Whether a command plays team games (more than one player on a side); the others refuse them.
enum class Teams { refused, allowed };

/// Loads the scenario file (if given), applies the flags on top (repeated --pursuer, --evader
/// make a team) and checks that nothing the command needs is missing.
Scenario scenario_from(const cxxopts::ParseResult& args,
                       Scenario::EvaderPosition evader_position = Scenario::EvaderPosition::required,
                       Teams teams = Teams::refused);

/// Parses argv, turning --help into a printed help text (returns true then).
bool parse_or_help(cxxopts::Options& options, int argc, char** argv, cxxopts::ParseResult& out,
                   std::ostream& help);

/// "tptdg-figure COMMAND: warning: ..." on stderr, one line each.
void print_warnings(const char* command, const std::vector<std::string>& warnings);

/// The --format value, checked against `allowed` (e.g. {"json", "text"}).
std::string format_from(const cxxopts::ParseResult& args, std::initializer_list<const char*> allowed);

}  // namespace tptdg::cli
