// What a command loads: FFmpeg, giflib and OSMesa only when it writes MP4, GIF or a 3-D view; CBC
// only for a team assignment with groups of two or more.
// The loader's own trace (LD_DEBUG) says which libraries a process loaded; a preloaded dlopen
// (hide_libraries.cpp) makes chosen libraries look uninstalled.
#include <doctest/doctest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "cli_runner.hpp"

namespace fs = std::filesystem;

namespace {

const std::string k_examples = std::string(TPTDG_SOURCE_DIR) + "/examples/";
const std::vector<std::string> k_optional_libraries = {"libavformat", "libavcodec", "libavutil",
                                                       "libswscale", "libgif", "libOSMesa", "libCbc"};

// The loader's trace of one run (all its processes), with the run's result.
struct TracedRun {
  CliResult result;
  std::string trace;
};

TracedRun traced_run(const std::vector<std::string>& args, const fs::path& dir) {
  const fs::path trace_prefix = dir / "ld-trace";
  TracedRun run;
  run.result = run_cli(args, dir.string(), {{"LD_DEBUG", "libs"}, {"LD_DEBUG_OUTPUT", trace_prefix.string()}});
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().filename().string().rfind("ld-trace", 0) == 0) {
      run.trace += read_file(entry.path());
      fs::remove(entry.path());
    }
  }
  return run;
}

std::vector<std::pair<std::string, std::string>> hiding(const std::string& words) {
  return {{"LD_PRELOAD", TPTDG_HIDE_LIBRARIES}, {"TPTDG_TEST_HIDE_LIBRARIES", words}};
}

}  // namespace

TEST_SUITE("startup") {
  TEST_CASE("startup: commands that draw no animation and no 3-D view load no FFmpeg, giflib or OSMesa") {
    const fs::path dir = scratch_dir("startup", "lean");
    const std::string circle = k_examples + "circle.yaml";
    const std::vector<std::vector<std::string>> commands = {
        {"--version"},
        {"solve", circle},
        {"barrier", circle},
        {"simulate", circle},
        {"render", circle, "-o", "circle.png"},
        {"render", circle, "-o", "circle.svg"},
        {"paper", "-o", "paper"},
        // --check renders into a temporary place (exit 1 only if the committed figures are stale);
        // shard 3/6 is fig2a alone (1/6 holds the team figure too, whose assignment needs CBC, and
        // 2/6 the 3-D figure, drawn with OSMesa)
        {"build", k_examples + "paper.manifest.yaml", "--check", "--shard", "3/6"},
    };
    for (const auto& args : commands) {
      const TracedRun run = traced_run(args, dir);
      CAPTURE(args[0]);
      CAPTURE(run.result.err);
      CHECK((run.result.status == 0 || (args[0] == "build" && run.result.status == 1)));
      // The trace is what the loader did: a library it loaded appears in it by name.
      REQUIRE(run.trace.find("calling init:") != std::string::npos);
      for (const std::string& library : k_optional_libraries) {
        CAPTURE(library);
        CHECK(run.trace.find(library) == std::string::npos);
      }
    }
  }

  TEST_CASE("startup: the trace sees FFmpeg when an MP4 is written (the check above can fail)") {
    const fs::path dir = scratch_dir("startup", "mp4");
    const TracedRun run = traced_run({"animate", k_examples + "paper-capture.yaml", "-o", "a.mp4", "--width",
                                      "160", "--height", "90", "--duration", "0.2"},
                                     dir);
    CAPTURE(run.result.err);
    CHECK(run.result.status == 0);
    CHECK(run.trace.find("libavformat") != std::string::npos);
    CHECK(run.trace.find("libgif") == std::string::npos);
  }

  TEST_CASE("startup: a team solve loads CBC for groups of two, not for groups of one") {
    const fs::path dir = scratch_dir("startup", "team");
    const std::string team = k_examples + "team-3v2.yaml";
    const TracedRun pairs = traced_run({"solve", team}, dir), singles = traced_run({"solve", team, "--max-group", "1"}, dir);
    CHECK(pairs.result.status == 0);
    CHECK(singles.result.status == 0);
    CHECK(pairs.trace.find("libCbcSolver") != std::string::npos);
    CHECK(singles.trace.find("libCbc") == std::string::npos);
    const CliResult hidden = run_cli({"solve", team}, dir.string(), hiding("libCbcSolver"));
    CHECK(hidden.status == 2);
    CHECK(hidden.out.empty());
    CHECK(hidden.err.find("cannot load libCbcSolver.so") != std::string::npos);
  }

  TEST_CASE("startup: with FFmpeg or giflib missing, MP4 or GIF output is a one-line error and writes nothing") {
    const std::string capture = k_examples + "paper-capture.yaml";
    const struct {
      std::string output, hidden, message;
    } cases[] = {
        {"a.mp4", "libavformat", "MP4 output: cannot load libavformat.so"},
        {"a.mp4", "libavcodec", "MP4 output: cannot load libavcodec.so"},
        {"a.gif", "libgif", "GIF output: cannot load libgif.so"},
    };
    for (const auto& c : cases) {
      const fs::path dir = scratch_dir("startup", "hidden-" + c.hidden);
      const CliResult r = run_cli({"animate", capture, "-o", c.output, "--width", "160", "--height", "90"},
                                  dir.string(), hiding(c.hidden));
      CAPTURE(c.hidden);
      CAPTURE(r.err);
      CHECK(r.status == 2);
      CHECK(r.error_lines() == 1);
      CHECK(r.err.find(c.message) != std::string::npos);
      CHECK(r.err.find("scripts/install-deps.sh") != std::string::npos);
      CHECK(fs::is_empty(dir));
    }
  }

  TEST_CASE("startup: with FFmpeg hidden, GIF and PNG-frame animations and figures still work") {
    const fs::path dir = scratch_dir("startup", "without-ffmpeg");
    const auto ffmpeg = hiding("libavformat,libavcodec,libavutil,libswscale");
    const std::string capture = k_examples + "paper-capture.yaml";
    CHECK(run_cli({"animate", capture, "-o", "a.gif", "--width", "160", "--height", "90", "--duration", "0.2"},
                  dir.string(), ffmpeg)
              .status == 0);
    CHECK(run_cli({"render", capture, "-o", "a.pdf"}, dir.string(), ffmpeg).status == 0);
    CHECK(fs::file_size(dir / "a.gif") > 0);
    CHECK(fs::file_size(dir / "a.pdf") > 0);
  }
}
