#include <doctest/doctest.h>

#include <fstream>
#include <set>

#include "cli_runner.hpp"
#include "temp_dir.hpp"

// Every output must be the same bytes in every process. Each run below is a fresh process, so
// shared libraries land at new addresses (address randomisation): arithmetic whose order followed
// an address (GiNaC orders sums and products by address-seeded hashes) shows here as differing
// outputs. The paper's quartic has enough terms for that to flip last bits.

namespace {

const std::string k_examples = std::string(TPTDG_SOURCE_DIR) + "/examples/";

bool address_randomisation_on() {
  std::ifstream in("/proc/sys/kernel/randomize_va_space");
  int level = 0;
  return (in >> level) && level > 0;
}

// The distinct stdouts of `runs` processes of `args` (all must succeed).
std::set<std::string> distinct_outputs(const std::vector<std::string>& args, int runs) {
  std::set<std::string> outputs;
  for (int i = 0; i < runs; ++i) {
    const CliResult r = run_cli(args);
    REQUIRE(r.status == 0);
    outputs.insert(r.out);
  }
  return outputs;
}

}  // namespace

TEST_SUITE("determinism") {
  TEST_CASE("solve, barrier, simulate: byte-identical stdout in every process") {
    if (!address_randomisation_on()) MESSAGE("address randomisation is off here: this test proves less");
    for (const std::string scenario : {"paper-capture.yaml", "paper-attack.yaml", "paper-fig1b.yaml"}) {
      CAPTURE(scenario);
      CHECK(distinct_outputs({"solve", k_examples + scenario, "--format", "json"}, 8).size() == 1);
      CHECK(distinct_outputs({"barrier", k_examples + scenario, "--format", "csv", "--points", "200"}, 4).size() == 1);
      CHECK(distinct_outputs({"simulate", k_examples + scenario, "--format", "csv"}, 4).size() == 1);
    }
  }

  TEST_CASE("report: byte-identical HTML in every process (HJI residuals included)") {
    std::set<std::string> pages;
    for (int i = 0; i < 3; ++i) {
      TempDir dir("determinism");
      const CliResult r = run_cli({"report", k_examples + "paper-capture.yaml", "-o", dir / "out", "--no-pdf",
                                   "--no-video", "--grid", "40"});
      REQUIRE(r.status == 0);
      pages.insert(read_file(dir / "out/report.html"));
    }
    CHECK(pages.size() == 1);
  }

  TEST_CASE("render: EPS, SVG with real text and PGF, and paper --latex's figures.tex: the same bytes in every process") {
    for (const std::vector<std::string>& extra : {std::vector<std::string>{"f.eps"}, {"f.svg", "--svg-text"}, {"f.pgf"}}) {
      CAPTURE(extra.front());
      std::set<std::string> files;
      for (int i = 0; i < 3; ++i) {
        TempDir dir("determinism");
        std::vector<std::string> args{"render", k_examples + "paper-capture.yaml", "--preset", "ieee-column", "-o",
                                      dir / extra.front()};
        args.insert(args.end(), extra.begin() + 1, extra.end());
        REQUIRE(run_cli(args).status == 0);
        files.insert(read_file(dir / extra.front()));
      }
      CHECK(files.size() == 1);
    }
    std::set<std::string> texs;
    for (int i = 0; i < 2; ++i) {
      TempDir dir("determinism");
      REQUIRE(run_cli({"paper", "-o", dir / "p", "--formats", "eps", "--latex"}).status == 0);
      texs.insert(read_file(dir / "p/figures.tex"));
    }
    CHECK(texs.size() == 1);
    CHECK(texs.begin()->find("\\includegraphics{\\tptdgfigures fig1a.eps}") != std::string::npos);
  }
}
