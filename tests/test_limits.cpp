#include <doctest/doctest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>

#include "cli_runner.hpp"
#include "tptdg/error.hpp"
#include "tptdg/format.hpp"
#include "tptdg/limits.hpp"

namespace fs = std::filesystem;
using namespace tptdg;

namespace {

const std::string k_examples = std::string(TPTDG_SOURCE_DIR) + "/examples/";
const std::vector<std::string> k_state = {"--pursuer", "0,-2", "--evader", "3,2", "--vp", "1", "--ve", "0.5"};

std::vector<std::string> with(std::vector<std::string> base, const std::vector<std::string>& more) {
  base.insert(base.end(), more.begin(), more.end());
  return base;
}

// `solve` of the target `expression` on a state that is fine otherwise.
std::vector<std::string> solve(const std::string& expression) { return with({"solve", "--target", expression}, k_state); }

std::string repeat(const std::string& piece, int n) {
  std::string s;
  for (int i = 0; i < n; ++i) s += piece;
  return s;
}

// A file in the suite's scratch directory holding `text`; returns its path.
std::string file_with(const fs::path& dir, const std::string& name, const std::string& text) {
  const fs::path p = dir / name;
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

const std::string k_scenario = "target: {circle: {center: [0, 0], radius: 1}}\n"
                               "pursuer: {position: [0, -2], speed: 1}\n"
                               "evader: {position: [3, 2], speed: 0.5}\n";

// The rows of the README's "Limits" table, as written.
std::vector<std::string> readme_rows() {
  std::ifstream in(std::string(TPTDG_SOURCE_DIR) + "/README.md");
  std::vector<std::string> rows;
  bool inside = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("#", 0) == 0) inside = line == "### Limits";
    if (inside && line.rfind("| `", 0) == 0) rows.push_back(line);
  }
  return rows;
}

}  // namespace

TEST_SUITE("limits") {
  TEST_CASE("README: the Limits table is the code's table, row for row") {
    std::vector<std::string> expected;
    for (const limits::Limit* l : limits::k_all) {
      expected.push_back("| `" + std::string(l->name) + "` | " + (l->minimum ? ">= " : "<= ") + limits::format_value(*l) +
                         " | " + std::string(l->unit) + " | " + std::string(l->what) + " |");
    }
    std::string table;
    for (const auto& row : expected) table += row + "\n";
    INFO("expected README rows under '### Limits':\n" << table);
    CHECK(readme_rows() == expected);
  }

  TEST_CASE("check: a value past a limit is a one-line Error naming the limit and the value") {
    CHECK_NOTHROW(limits::check(limits::simulation_steps, 1e6, "steps", "fix"));
    CHECK_THROWS_WITH_AS(limits::check(limits::simulation_steps, 2e6, "t_max / dt", "raise dt"),
                         "t_max / dt: 2e+06 steps is over the limit simulation_steps = 1000000 steps; raise dt", Error);
    CHECK_THROWS_WITH_AS(limits::check(limits::fps_min, 0.01, "fps", ""),
                         "fps: 0.01 frames/s is under the limit fps_min = 0.1 frames/s", Error);
    CHECK_FALSE(limits::within(limits::coordinate, std::nan("")));
    CHECK_THROWS_AS(limits::check_point({0.0, -1e200}, "evader"), Error);
    CHECK_NOTHROW(limits::check_point({1e9, -1e9}, "evader"));
    CHECK_THROWS_AS(limits::check_text(std::string(501, 'a'), "title"), Error);
    // Characters, not bytes: 500 two-byte characters are within the limit.
    CHECK_NOTHROW(limits::check_text(repeat("\xc3\xa9", 500), "title"));
  }

  TEST_CASE("quote_input: at most 80 characters, control characters and invalid UTF-8 escaped") {
    CHECK(quote_input("x^2") == "'x^2'");
    CHECK(quote_input("0.5\x1b[2J") == "'0.5\\x1b[2J'");
    CHECK(quote_input("a\nb\tc") == "'a\\nb\\tc'");
    CHECK(quote_input("x\xff") == "'x\\xff'");
    CHECK(quote_input("\xc3\xa9t\xc3\xa9") == "'\xc3\xa9t\xc3\xa9'");  // valid UTF-8 stays
    CHECK(quote_input("\xc0\xaf") == "'\\xc0\\xaf'");                    // an overlong '/' is not UTF-8
    const std::string cut = quote_input(std::string(800'000, 'x'));
    CHECK(cut == "'" + std::string(80, 'x') + "...' (800000 characters)");
    CHECK(quote_input(std::string(80, 'y')) == "'" + std::string(80, 'y') + "'");
    CHECK(escape_control("a\x07" "b") == "a\\x07b");
  }

  TEST_CASE("expressions: length, nesting and constants are refused before GiNaC works on them") {
    check_bad_input(solve(repeat("(", 50'000)), "(50000 characters): 50000 characters is over the limit expression_length = 10000 characters");
    check_bad_input(solve(repeat("(", 4000) + "x" + repeat(")", 4000)), "nesting: 101 levels is over the limit expression_depth = 100 levels");
    check_bad_input(solve(repeat("-", 5000) + "x^2 + y^2 - 1"), "over the limit expression_depth");
    check_bad_input(solve(repeat("+", 5000) + "x^2 + y^2 - 1"), "over the limit expression_depth");
    check_bad_input(solve(repeat("x^", 3000) + "x"), "over the limit expression_depth");
    check_bad_input(solve("x^2 + y^2 - 9^9^9"), "a constant of about 10^369693100 is over the limit constant_magnitude = 1e+300 at column 14");
    check_bad_input(solve("x^2 + y^2 - 10^10^10"), "a constant of about 10^10000000000 is over the limit constant_magnitude");
    check_bad_input(solve("x^2 + y^2 - 1" + std::string(400, '0')), "a constant of about 10^400 is over the limit constant_magnitude");
    check_bad_input(solve("x^2 + y^2 - 1e400"), "a constant of about 10^400 is over");
    check_bad_input(solve("x^2 + y^2 - 10^(-10^10)"), "a constant of about 10^-10000000000 is under the limit constant_magnitude");
    check_bad_input(solve("x^2 + y^2 - 1e200*1e200"), "a constant of about 10^400 is over");
    // Poles GiNaC would throw for (and leak under LeakSanitizer): refused by the parser.
    check_bad_input(solve("x^2 + y^2 - 0^(-1)"), "0 to a power <= 0 cannot be evaluated (a division by zero)");
    check_bad_input(solve("x^2 + y^2 - log(0)"), "log(0) cannot be evaluated");
    check_bad_input(solve("x^2 + y^2 - tan(pi/2)"), "tan cannot be evaluated at odd multiples of pi/2");
    // Within the limits: a deep but legal nesting and large but finite constants still solve.
    CHECK(run_cli(solve(repeat("(", 90) + "x^2 + y^2 - 1" + repeat(")", 90))).status == 0);
    CHECK(run_cli(solve("x^2 + y^2 - 2^10^0")).status == 0);
    CHECK(run_cli(solve("x^2 + y^2 - 1e300/1e300")).status == 0);
  }

  TEST_CASE("files: devices, FIFOs, directories and big files are refused before reading") {
    const fs::path dir = scratch_dir("limits", "files");
    check_bad_input({"solve", "/dev/zero"}, "/dev/zero: a device; give a regular file");
    check_bad_input({"render", k_examples + "circle.yaml", "--style", "/dev/zero", "-o", (dir / "a.png").string()},
                    "/dev/zero: a device");
    const std::string fifo = (dir / "fifo.yaml").string();
    REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
    check_bad_input({"solve", fifo}, "fifo.yaml: a FIFO; give a regular file");
    check_bad_input({"solve", dir.string()}, ": a directory; give a regular file");
    const std::string big = file_with(dir, "big.yaml", k_scenario + "# " + std::string(5 << 20, 'x') + "\n");
    check_bad_input({"solve", big}, "big.yaml: 5.24301e+06 bytes is over the limit file_size = 1048576 bytes");
  }

  TEST_CASE("YAML: duplicate keys, a second document, a stray comma, list keys, wrong kinds, too deep, too long") {
    const fs::path dir = scratch_dir("limits", "yaml");
    const auto bad = [&](const std::string& name, const std::string& text, const std::string& message,
                         const std::string& command = "solve") {
      const std::string path = file_with(dir, name + ".yaml", text);
      std::vector<std::string> args = {command, path};
      if (command == "render") args = with(args, {"-o", (dir / (name + ".png")).string()});
      check_bad_input(args, message.front() == ':' ? path + message : message);  // FILE:LINE:COLUMN when given
    };
    bad("duplicate", k_scenario + "pursuer: {position: [9, 9], speed: 1}\n", ":4:1: duplicate key 'pursuer'; keep one of them");
    bad("duplicate_speed", "target: {circle: {center: [0, 0], radius: 1}}\npursuer: {position: [0, -2], speed: 1, speed: 2}\n"
                           "evader: {position: [3, 2], speed: 0.5}\n", ":2:40: duplicate key 'speed'");
    bad("documents", k_scenario + "---\n" + k_scenario, ":4:1: a second YAML document starts here");
    // yaml-cpp 0.7's LoadAll loops, allocating, on a top-level ',' (found by the fuzzers).
    bad("comma", ", expression#", ":1:1: YAML syntax error: unexpected ','; remove it or quote the value it belongs to");
    bad("comma_later", "# a comment\n , 1.5]\n", ":2:2: YAML syntax error: unexpected ','");
    bad("comma_manifest", ", outputs: [a.png]}\n", ":1:1: YAML syntax error: unexpected ','", "build");
    bad("list_key", k_scenario + "? [a, b]\n: 1\n", ":4:3: a key must be a plain name, found a list");
    bad("map_layers", k_scenario + "figure: {layers: [{a: 1}]}\n", ":4:18: figure.layers: expected a list of layer names",
        "render");
    bad("map_outputs", "figures:\n  - {name: a, scenario: ../../../../examples/circle.yaml, outputs: [{a: 1}]}\n",
        ":2:69: figures[0].outputs: expected a file name", "build");
    bad("deep", k_scenario + "figure: {bounds: " + repeat("[", 40) + repeat("]", 40) + "}\n",
        ":4:48: nesting: 33 levels is over the limit yaml_depth = 32 levels");
    std::string list = "[0";
    for (int i = 0; i < 20'000; ++i) list += ", 0";
    bad("long", k_scenario + "figure: {bounds: " + list + "]}\n", ":4:18: length: 20001 items is over the limit yaml_list_length = 10000 items");
    // Aliases: 100 lists of 100 lists of 100 values are a million values in a small file.
    std::string bomb = "a: &a [" + repeat("0, ", 99) + "0]\nb: &b [" + repeat("*a, ", 99) + "*a]\nc: [" + repeat("*b, ", 99) + "*b]\n";
    bad("aliases", k_scenario + bomb, "is over the limit yaml_nodes = 1000000 values");
  }

  TEST_CASE("simulate: t_max / dt over the step limit is refused before stepping") {
    const auto simulate = [](const std::vector<std::string>& more) {
      return with(with({"simulate", "--target", "x^2 + y^2 - 1"}, k_state), more);
    };
    check_bad_input(simulate({"--t-max", "1e300"}), "t_max / dt = 1e+300 / 0.001: 1e+303 steps is over the limit simulation_steps = 1000000 steps");
    check_bad_input(simulate({"--dt", "1e-300"}), "steps is over the limit simulation_steps");
    check_bad_input(simulate({"--t-max", "1e12"}), "1e+15 steps is over the limit simulation_steps");
    check_bad_input(simulate({"--t-max", "1e18"}), "1e+21 steps is over the limit simulation_steps");
    check_bad_input(simulate({"--dt", "1e-12"}), "steps is over the limit simulation_steps");
    const fs::path dir = scratch_dir("limits", "simulate");
    check_bad_input({"simulate", file_with(dir, "s.yaml", k_scenario + "simulation: {dt: 1e-9, t_max: 20}\n")},
                    "t_max / dt = 20 / 1e-09: 2e+10 steps is over the limit simulation_steps");
  }

  TEST_CASE("animate: duration, fps, hold, orbit and frame size limits, before any work") {
    const fs::path dir = scratch_dir("limits", "animate");
    const std::string mp4 = (dir / "a.mp4").string();
    const auto animate = [&](const std::vector<std::string>& more) {
      return with({"animate", k_examples + "circle.yaml", "-o", mp4}, more);
    };
    check_bad_input(animate({"--duration", "1e9"}), "--duration: 1e+09 s is over the limit animation_seconds = 3600 s");
    check_bad_input(animate({"--fps", "1e-9"}), "animation fps: 1e-09 frames/s is under the limit fps_min = 0.1 frames/s");
    check_bad_input(animate({"--hold", "330000"}), "animation hold: 330000 s is over the limit animation_seconds = 3600 s");
    check_bad_input(animate({"--speed", "1e-9"}), "video length (t_final / --speed)");
    check_bad_input(animate({"--view", "landscape", "--orbit", "--duration", "143165577"}),
                    "--duration: 1.43166e+08 s is over the limit animation_seconds");
    check_bad_input(animate({"--fps", "1000", "--duration", "3000"}), "is over the limit animation_frames = 216000 frames");
    check_bad_input({"animate", k_examples + "circle.yaml", "-o", (dir / "a.gif").string(), "--width", "16384", "--height", "16384"},
                    "animation frame: size 16384x16384: 2.68435e+08 px is over the limit frame_pixels = 8294400 px");
    CHECK(fs::is_empty(dir));
  }

  TEST_CASE("figures: text length, font sizes, bounds, sizes") {
    const fs::path dir = scratch_dir("limits", "figures");
    const std::string png = (dir / "a.png").string();
    const auto render = [&](const std::string& name, const std::string& extra) {
      return std::vector<std::string>{"render", file_with(dir, name + ".yaml", k_scenario + extra), "-o", png};
    };
    check_bad_input(render("title", "figure: {title: " + std::string(10'000, 't') + "}\n"),
                    "figure.title 'tttttttttttttttttttttttttttttttttttttttttttttttttttttttttttttttttttttttttttttttt...' (10000 "
                    "characters): 10000 characters is over the limit text_length = 500 characters");
    check_bad_input(render("scenario_title", "title: " + std::string(600, 't') + "\n"), "600 characters is over the limit text_length");
    check_bad_input(render("markup", "figure: {title: '<span size=\"999999999\">x</span>'}\n"),
                    "markup font size: 976562 pt is over the limit font_size = 1000 pt");
    check_bad_input(render("bounds", "figure: {bounds: [-1e308, -1e308, 1e308, 1e308]}\n"),
                    "figure.bounds corner (-1e+308, -1e+308): 1e+308 is over the limit coordinate = 1e+09");
    check_bad_input(with({"report", k_examples + "circle.yaml", "-o", (dir / "r").string(), "--no-pdf", "--no-video", "--no-landscape",
                          "--title"}, {std::string(10'000, 't')}),
                    "--title 'tttt");
    // A style with a title font Pango cannot lay out.
    std::string style = read_file(std::string(TPTDG_SOURCE_DIR) + "/templates/styles/paper.yaml");
    const std::string from = "  font_size: 8";
    style.replace(style.find(from), from.size(), "  font_size: 976562");
    check_bad_input({"render", k_examples + "circle.yaml", "-o", png, "--style", file_with(dir, "style.yaml", style)},
                    "976562 pt is over the limit style_length = 20000 pt");
    style.replace(style.find("976562"), 6, "5000");
    check_bad_input({"render", k_examples + "circle.yaml", "-o", png, "--style", file_with(dir, "style1.yaml", style)},
                    "font_size: length: 5000 pt is over the limit font_size = 1000 pt");
    style.replace(style.find("5000"), 4, "8");
    const std::string wide = "  margin: ";
    style.replace(style.find(wide), wide.size(), "  margin: 1e9pt\n  _was: ");
    check_bad_input({"render", k_examples + "circle.yaml", "-o", png, "--style", file_with(dir, "style2.yaml", style)},
                    "over the limit style_length = 20000 pt");
    // A manifest size beyond an int.
    const std::string manifest = file_with(dir, "m.yaml", "figures:\n  - {name: a, scenario: " + k_examples +
                                                              "circle.yaml, outputs: [a.png], width: 1e10}\n");
    check_bad_input({"build", manifest}, "width: expected a whole number of pixels from 1 to 16384");
    check_bad_input({"render", k_examples + "circle.yaml", "-o", png, "--width", "16384", "--height", "16384"},
                    "is over the limit image_pixels = 67108864 px");
    for (const auto& e : fs::directory_iterator(dir)) CHECK(e.path().extension() == ".yaml");
  }

  TEST_CASE("positions whose squares overflow are refused") {
    check_bad_input({"solve", "--target", "x^2 + y^2 - 1", "--pursuer", "1e200,0", "--evader", "3,2", "--vp", "1", "--ve", "0.5"},
                    "pursuer position (1e+200, 0): 1e+200 is over the limit coordinate = 1e+09");
    check_bad_input({"solve", "--target", "x^2 + y^2 - 1", "--pursuer", "0,-2", "--evader", "3,-1e10", "--vp", "1", "--ve", "0.5"},
                    "evader position (3, -1e+10)");
    const fs::path dir = scratch_dir("limits", "positions");
    check_bad_input({"solve", file_with(dir, "c.yaml", "target: {circle: {center: [1e200, 0], radius: 1e200}}\n"
                                                       "pursuer: {position: [0, -2], speed: 1}\nevader: {position: [3, 2], speed: 0.5}\n")},
                    "over the limit coordinate");
    check_bad_input(with({"solve", "--target", "x^2 + y^2 - 1", "--interior-point", "0,1e300"}, k_state),
                    "target.interior_point (0, 1e+300)");
  }

  TEST_CASE("messages: an echoed input is cut to 80 characters and escaped") {
    // 100,000 characters: as long as one argument may be (Linux takes at most 128 KiB).
    const CliResult huge = run_cli(solve(std::string(100'000, 'x')));
    CHECK(huge.status == 2);
    CHECK(huge.error_lines() == 1);
    CHECK(huge.err.size() < 400);
    const CliResult escape = run_cli(solve("x^2 + y^2 - 1 + q\x1b[2J"));
    CHECK(escape.status == 2);
    CHECK(escape.err.find('\x1b') == std::string::npos);
    CHECK(escape.err.find("\\x1b[2J") != std::string::npos);
    const CliResult utf8 = run_cli(solve("x^2 + y^2 - 1 + \xff"));
    CHECK(utf8.status == 2);
    CHECK(utf8.err.find("\\xff") != std::string::npos);
    const fs::path dir = scratch_dir("limits", "messages");
    const std::string speed = file_with(dir, "speed.yaml", "target: {circle: {center: [0, 0], radius: 1}}\n"
                                                           "pursuer: {position: [0, -2], speed: \"0.5\\e[2J\"}\n"
                                                           "evader: {position: [3, 2], speed: 0.5}\n");
    const CliResult yaml = run_cli({"solve", speed});
    CHECK(yaml.status == 2);
    CHECK(yaml.err.find('\x1b') == std::string::npos);
    CHECK(yaml.err.find("pursuer.speed: expected a number, found '0.5\\x1b[2J'") != std::string::npos);
    const std::string newline = file_with(dir, "nl.yaml", "target: {circle: {center: [0, 0], radius: 1}}\n"
                                                          "pursuer: {position: [0, -2], speed: 1, strategy: \"a\\nb\"}\n"
                                                          "evader: {position: [3, 2], speed: 0.5}\n");
    const CliResult nl = run_cli({"simulate", newline});
    CHECK(nl.status == 2);
    CHECK(nl.error_lines() == 1);
    CHECK(nl.err.find("strategy 'a\\nb'") != std::string::npos);
    const CliResult flag = run_cli(with(solve("x^2 + y^2 - 1"), {"--\x1b[2J"}));
    CHECK(flag.status == 2);
    CHECK(flag.err.find('\x1b') == std::string::npos);
  }

  TEST_CASE("outputs: a path under a file says so, a failed write is exit 1 for every command") {
    check_bad_input({"render", k_examples + "circle.yaml", "-o", "/etc/passwd/x.png"},
                    "cannot write '/etc/passwd/x.png': '/etc/passwd' is a file, not a directory");
    check_bad_input({"animate", k_examples + "circle.yaml", "-o", "/etc/passwd/sub/x.mp4"}, "'/etc/passwd' is a file, not a directory");
    // A write that fails while working (RLIMIT_FSIZE: EFBIG, as a full disk's ENOSPC): exit 1.
    const fs::path dir = scratch_dir("limits", "full");
    const CliResult render = run_cli({"render", k_examples + "circle.yaml", "-o", (dir / "a.png").string()}, "", {}, 2000);
    CHECK(render.status == 1);
    CHECK(render.err.find("failed: cannot write '" + (dir / "a.png").string() + "'") != std::string::npos);
    const CliResult animate = run_cli({"animate", k_examples + "circle.yaml", "-o", (dir / "a.gif").string(), "--quiet",
                                       "--width", "320", "--height", "180", "--duration", "2"}, "", {}, 20000);
    CHECK(animate.status == 1);
    CHECK(animate.err.find("failed: ") != std::string::npos);
    const CliResult report = run_cli({"report", k_examples + "circle.yaml", "-o", (dir / "r").string(), "--no-pdf", "--no-video",
                                      "--no-landscape"}, "", {}, 2000);
    CHECK(report.status == 1);
    CHECK(report.err.find("failed: ") != std::string::npos);
    CHECK(report.err.find(".tmp") == std::string::npos);
    CHECK(report.err.rfind("tptdg-") == 0);  // the program's name only, no temporary folder's
    for (const auto& e : fs::recursive_directory_iterator(dir)) CHECK(e.is_directory());
  }
}
