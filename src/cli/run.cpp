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

struct Subcommand {
  const char* name;
  const char* summary;
  int (*run)(int, char**, std::ostream&);
};

constexpr Subcommand k_subcommands[] = {
    {"solve", "solve the game at a state: barrier, winner, value, terminal point, strategies", solve_command},
    {"barrier", "the barrier curve for a fixed pursuer, as points", barrier_command},
    {"simulate", "play the game with feedback strategies and print the trajectory", simulate_command},
    {"render", "draw a scenario as PNG, SVG or PDF", render_command},
    {"paper", "regenerate the paper's Figures 1 and 2 (PNG, SVG, PDF)", paper_command},
    {"build", "render the figures a manifest lists; --check for stale ones", build_command},
    {"animate", "animate a simulated game: MP4, GIF or PNG frames", animate_command},
    {"report", "compile an HTML and PDF report of one or more scenarios", report_command},
};

void print_usage(std::ostream& out) {
  out << "usage: tptdg-figure COMMAND [SCENARIO.yaml] [options]\n\ncommands:\n";
  for (const auto& c : k_subcommands) out << "  " << c.name << std::string(10 - std::strlen(c.name), ' ') << c.summary << "\n";
  out << "\n`tptdg-figure COMMAND --help` lists a command's options; `tptdg-figure --version` the version.\n";
}

// A library's message, which may quote an input at any length, cut to a few echoes' worth.
std::string cut(std::string_view message) {
  constexpr std::size_t k_max = 4 * k_echo_characters;
  return message.size() <= k_max ? std::string(message) : std::string(message.substr(0, k_max)) + "...";
}

}  // namespace

int run(int argc, char** argv) {
  if (argc < 2) {
    print_usage(std::cerr);
    return k_exit_usage;
  }
  const std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    print_usage(std::cout);
    return k_exit_ok;
  }
  if (name == "--version") {
    std::cout << "tptdg-figure " << version() << "\n";
    return k_exit_ok;
  }
  for (const auto& c : k_subcommands) {
    if (name != c.name) continue;
    // Results are buffered and printed only on success, so a failure prints nothing but the
    // one-line error.
    std::ostringstream out;
    // Every message passes through escape_control(): an input echoed in it cannot drive the terminal.
    const auto report = [&](const char* kind, const std::string& message) {
      std::cerr << "tptdg-figure " << name << ": " << kind << escape_control(message) << "\n";
    };
    try {
      const int status = c.run(argc - 1, argv + 1, out);
      std::cout << out.str() << std::flush;
      return status;
    } catch (const render::Interrupted& e) {  // SIGINT/SIGTERM between frames; nothing was written
      report("", e.what());
      return 128 + e.signal();
    } catch (const Error& e) {
      report("error: ", e.what());
      return k_exit_usage;
    } catch (const cxxopts::exceptions::exception& e) {
      report("error: ", cut(e.what()) + "; see tptdg-figure " + name + " --help");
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
  std::cerr << "tptdg-figure: error: unknown command '" << name << "'; run tptdg-figure --help for the list\n";
  return k_exit_usage;
}

}  // namespace tptdg::cli
