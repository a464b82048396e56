#include "run.hpp"

#include <cxxopts.hpp>
#include <yaml-cpp/exceptions.h>

#include <cstring>
#include <iostream>
#include <sstream>
#include <string>

#include "tptdg/error.hpp"
#include "tptdg/format.hpp"
#include "tptdg/render/animation.hpp"
#include "tptdg/version.hpp"

namespace tptdg::cli {
namespace {

// How a subcommand's results reach stdout: held until it succeeds, so that a failure prints only
// its one-line error; or streamed as computed (a trajectory of 10^6 rows is not held in memory),
// so that a failure midway leaves the rows before it.
enum class Output { buffered, streamed };

struct Subcommand {
  const char* name;
  const char* summary;
  int (*run)(int, char**, std::ostream&);
  Output output = Output::buffered;
};

constexpr Subcommand k_subcommands[] = {
    {"solve", "solve the game at a state: barrier, winner, value, terminal point, strategies", solve_command},
    {"barrier", "the barrier curve for a fixed pursuer, as points", barrier_command},
    {"simulate", "play the game with feedback strategies and print the trajectory", simulate_command,
     Output::streamed},
    {"render", "draw a scenario as PNG, SVG or PDF", render_command},
    {"paper", "regenerate the paper's Figures 1 and 2 (PNG, SVG, PDF)", paper_command},
    {"build", "render the figures a manifest lists; --check for stale ones", build_command},
    {"animate", "animate a simulated game: MP4, GIF or PNG frames", animate_command},
    {"report", "compile an HTML and PDF report of one or more scenarios", report_command},
    {"grid", "barrier, value or winner on a lattice of states: .npy, .h5, .mat, .csv; shards", grid_command},
    {"compare", "score another tool's value array on a lattice against the exact winner and barrier", compare_command},
};

// cxxopts quotes names with typographic quotes; every other message uses plain ones.
std::string plain_quotes(std::string message) {
  for (const std::string fancy : {"\u2018", "\u2019"}) {
    for (auto at = message.find(fancy); at != std::string::npos; at = message.find(fancy, at + 1)) {
      message.replace(at, fancy.size(), "'");
    }
  }
  return message;
}

const Subcommand* find_subcommand(const std::string& name) {
  for (const auto& c : k_subcommands) {
    if (name == c.name) return &c;
  }
  return nullptr;
}

int unknown_command(const std::string& name) {
  std::cerr << "tptdg-figure: error: unknown command " << quote_input(name) << "; run tptdg-figure --help for the list\n";
  return k_exit_usage;
}

// A library's message, which may quote an input at any length, cut to a few echoes' worth.
std::string cut(std::string_view message) {
  constexpr std::size_t k_max = 4 * k_echo_characters;
  return message.size() <= k_max ? std::string(message) : std::string(message.substr(0, k_max)) + "...";
}

// Runs a subcommand (argv[0] its name).
int run_subcommand(const Subcommand& c, int argc, char** argv) {
  std::ostringstream buffer;
  std::ostream& out = c.output == Output::streamed ? std::cout : buffer;
  // Every message passes through escape_control(): an input echoed in it cannot drive the terminal.
  const auto report = [&](const char* kind, const std::string& message) {
    std::cerr << "tptdg-figure " << c.name << ": " << kind << escape_control(message) << "\n";
  };
  try {
    const int status = c.run(argc, argv, out);
    std::cout << buffer.str() << std::flush;
    return status;
  } catch (const render::Interrupted& e) {  // SIGINT/SIGTERM between frames; nothing was written
    report("", e.what());
    return 128 + e.signal();
  } catch (const Error& e) {
    report("error: ", e.what());
    return k_exit_usage;
  } catch (const cxxopts::exceptions::exception& e) {
    report("error: ", cut(plain_quotes(e.what())) + "; see tptdg-figure help " + c.name);
    return k_exit_usage;
  } catch (const YAML::Exception& e) {  // a conversion no reader checked: still bad input
    report("error: ", "YAML " + cut(e.what()) + "; check the file's keys and values");
    return k_exit_usage;
  } catch (const std::bad_alloc&) {
    report("failed: ", "out of memory");
    return k_exit_failure;
  } catch (const std::exception& e) {
    report("failed: ", e.what());
    return k_exit_failure;
  }
}

void print_usage(std::ostream& out) {
  out << "usage: tptdg-figure COMMAND [SCENARIO.yaml] [options]\n\ncommands:\n";
  for (const auto& c : k_subcommands) out << "  " << c.name << std::string(10 - std::strlen(c.name), ' ') << c.summary << "\n";
  out << "\n`tptdg-figure help COMMAND` (or `tptdg-figure COMMAND --help`) lists a command's options; "
         "`tptdg-figure --version` the version.\n";
}

}  // namespace

int run(int argc, char** argv) {
  if (argc < 2) {
    print_usage(std::cerr);
    return k_exit_usage;
  }
  const std::string name = argv[1];
  if (name == "help" && argc > 2) {  // `help CMD` is `CMD --help`
    if (argc > 3) {
      std::cerr << "tptdg-figure help: error: unexpected argument '" << argv[3] << "'; use tptdg-figure help COMMAND\n";
      return k_exit_usage;
    }
    const Subcommand* c = find_subcommand(argv[2]);
    if (c == nullptr) return unknown_command(argv[2]);
    char help_flag[] = "--help";
    char* help_argv[] = {argv[2], help_flag, nullptr};
    return run_subcommand(*c, 2, help_argv);
  }
  if (name == "--help" || name == "-h" || name == "help") {
    print_usage(std::cout);
    return k_exit_ok;
  }
  if (name == "--version") {
    std::cout << "tptdg-figure " << version() << "\n";
    return k_exit_ok;
  }
  const Subcommand* c = find_subcommand(name);
  return c != nullptr ? run_subcommand(*c, argc - 1, argv + 1) : unknown_command(name);
}

}  // namespace tptdg::cli
