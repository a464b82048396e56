#pragma once
// The tptdg-figure command line: a dispatcher over one file per subcommand.

#include <iosfwd>

namespace tptdg::cli {

/// Exit statuses: 0 success, 1 a failure while working (a solver or encoder gave up), 2 bad
/// usage or bad input (the message says what to change).
inline constexpr int k_exit_ok = 0;
inline constexpr int k_exit_failure = 1;
inline constexpr int k_exit_usage = 2;

/// Runs `tptdg-figure ARGS...`; prints results to stdout and one-line errors to stderr.
int run(int argc, char** argv);

/// Subcommands: argv[0] is the subcommand's name. They write results to `out` and throw
/// tptdg::Error for bad input.
int solve_command(int argc, char** argv, std::ostream& out);
int barrier_command(int argc, char** argv, std::ostream& out);
int simulate_command(int argc, char** argv, std::ostream& out);
int render_command(int argc, char** argv, std::ostream& out);
int paper_command(int argc, char** argv, std::ostream& out);
int build_command(int argc, char** argv, std::ostream& out);
int animate_command(int argc, char** argv, std::ostream& out);
int report_command(int argc, char** argv, std::ostream& out);
int grid_command(int argc, char** argv, std::ostream& out);
int compare_command(int argc, char** argv, std::ostream& out);

}  // namespace tptdg::cli
