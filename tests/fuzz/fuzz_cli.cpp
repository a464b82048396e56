// libFuzzer target: the command line's argument handling, through tptdg::cli::run() as main()
// calls it. The input is the argument list, one argument per line; the working directory holds
// the examples, so inputs can name them. Any arguments must give exit status 0, 1 or 2 (never a
// crash or another exception). The commands that write files, start Chromium or run for seconds
// (render, paper, build, animate, report, grid, compare) are skipped: this target is for solve, barrier and
// simulate and the dispatcher in front of all of them.
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz_support.hpp"
#include "run.hpp"

namespace {

// Swallows everything run() prints, so the fuzzer's own log stays readable.
std::ostringstream g_sink;

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  if (::chdir(fuzz::scratch().c_str()) != 0) std::abort();
  std::cout.rdbuf(g_sink.rdbuf());
  std::cerr.rdbuf(g_sink.rdbuf());
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> args{"tptdg-figure"};
  std::string arg;
  for (std::size_t i = 0; i < size; ++i) {
    const char c = static_cast<char>(data[i]);
    if (c == '\n') {
      args.push_back(arg);
      arg.clear();
    } else {
      arg.push_back(c);
    }
  }
  if (!arg.empty()) args.push_back(arg);
  if (args.size() > 1) {
    for (const char* heavy : {"render", "paper", "build", "animate", "report", "grid", "compare"}) {
      if (args[1] == heavy) return -1;  // not added to the corpus
    }
  }
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const int status = tptdg::cli::run(static_cast<int>(args.size()), argv.data());
  g_sink.str({});
  if (status < 0 || status > 2) std::abort();
  return 0;
}
