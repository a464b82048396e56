#include <doctest/doctest.h>

#include <fontconfig/fontconfig.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <utility>
#include <vector>

#include "cli_runner.hpp"

namespace {

const std::string k_examples = std::string(TPTDG_SOURCE_DIR) + "/examples/";
const std::vector<std::string> k_circle_state = {"--target", "x^2 + y^2 - 1", "--pursuer", "0,-2", "--evader",
                                                 "3,2", "--vp", "1", "--ve", "0.5"};

std::vector<std::string> with(std::vector<std::string> base, const std::vector<std::string>& more) {
  base.insert(base.end(), more.begin(), more.end());
  return base;
}

// `command` on the circle state, then `more` flags.
std::vector<std::string> circle(const std::string& command, const std::vector<std::string>& more = {}) {
  return with(with({command}, k_circle_state), more);
}

// The number tokens of `text` outside double-quoted strings.
std::vector<std::string> number_tokens(const std::string& text) {
  std::vector<std::string> tokens;
  bool in_string = false;
  std::string token;
  for (std::size_t i = 0; i <= text.size(); ++i) {
    const char c = i < text.size() ? text[i] : ' ';
    if (c == '"' && (i == 0 || text[i - 1] != '\\')) in_string = !in_string;
    const bool part = !in_string && ((c >= '0' && c <= '9') || c == '.' || c == '-' || c == '+' || c == 'e');
    if (part) {
      token += c;
    } else if (!token.empty()) {
      if (token.find_first_of("0123456789") != std::string::npos) tokens.push_back(token);
      token.clear();
    }
  }
  return tokens;
}

// Every number in `text` is written with no more digits than it needs to read back exactly.
void check_shortest_numbers(const std::string& text) {
  const std::vector<std::string> tokens = number_tokens(text);
  CHECK(tokens.size() > 10);
  for (const auto& t : tokens) {
    CAPTURE(t);
    char* end = nullptr;
    const double v = std::strtod(t.c_str(), &end);
    REQUIRE(end == t.c_str() + t.size());
    REQUIRE(significant_digits(t) <= fewest_round_trip_digits(v));
  }
}

// Each line indented by two spaces per level of the brackets still open before it.
void check_json_layout(const std::string& text) {
  std::istringstream in(text);
  int depth = 0, lines = 0;
  for (std::string line; std::getline(in, line); ++lines) {
    CAPTURE(line);
    const std::size_t indent = line.find_first_not_of(' ');
    REQUIRE(indent != std::string::npos);
    if (line[indent] == '}' || line[indent] == ']') --depth;
    CHECK(indent == static_cast<std::size_t>(2 * depth));
    if (line.back() == '{' || line.back() == '[') ++depth;
  }
  CHECK(depth == 0);
  CHECK(lines > 5);
}

// A fontconfig file for a child process: the system configuration plus a directory with a copy
// of DejaVu Math TeX Gyre (installed, named by no style) and an alias that makes it TeX Gyre
// Termes' first fallback, as another installed font package would. Returns its path.
std::string fallback_fixture(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  fs::create_directories(dir / "fonts");
  fs::copy_file("/usr/share/fonts/truetype/dejavu/DejaVuMathTeXGyre.ttf", dir / "fonts" / "Fixture.ttf",
                fs::copy_options::overwrite_existing);
  const std::string conf = (dir / "fonts.conf").string();
  std::ofstream(conf) << "<?xml version=\"1.0\"?>\n<!DOCTYPE fontconfig SYSTEM \"urn:fontconfig:fonts.dtd\">\n"
                      << "<fontconfig>\n  <include ignore_missing=\"yes\">/etc/fonts/fonts.conf</include>\n"
                      << "  <dir>" << (dir / "fonts").string() << "</dir>\n"
                      << "  <cachedir>" << (dir / "cache").string() << "</cachedir>\n"
                      << "  <alias binding=\"strong\"><family>TeX Gyre Termes</family>"
                      << "<accept><family>DejaVu Math TeX Gyre</family></accept></alias>\n</fontconfig>\n";
  return conf;
}

// The family fontconfig, configured by `conf`, gives TeX Gyre Termes text for `character`.
std::string system_fallback_family(const std::string& conf, FcChar32 character) {
  FcConfig* config = FcConfigCreate();
  REQUIRE(FcConfigParseAndLoad(config, reinterpret_cast<const FcChar8*>(conf.c_str()), FcTrue));
  REQUIRE(FcConfigBuildFonts(config));
  FcPattern* pattern = FcNameParse(reinterpret_cast<const FcChar8*>("TeX Gyre Termes"));
  FcCharSet* charset = FcCharSetCreate();
  FcCharSetAddChar(charset, character);
  FcPatternAddCharSet(pattern, FC_CHARSET, charset);
  FcConfigSubstitute(config, pattern, FcMatchPattern);
  FcDefaultSubstitute(pattern);
  FcResult result = FcResultNoMatch;
  FcPattern* match = FcFontMatch(config, pattern, &result);
  FcChar8* family = nullptr;
  std::string out;
  if (match != nullptr && FcPatternGetString(match, FC_FAMILY, 0, &family) == FcResultMatch) {
    out = reinterpret_cast<const char*>(family);
  }
  if (match != nullptr) FcPatternDestroy(match);
  FcCharSetDestroy(charset);
  FcPatternDestroy(pattern);
  FcConfigDestroy(config);
  return out;
}

}  // namespace

TEST_SUITE("cli") {
  TEST_CASE("paper: byte-identical figures with another font installed that would win the fallback") {
    namespace fs = std::filesystem;
    const fs::path dir = scratch_dir("cli", "hermetic_fonts");
    const std::string conf = fallback_fixture(dir / "fixture");
    // The fixture works: the system configuration it makes takes U+2208 (the caption's "in") for
    // TeX Gyre Termes text from the added font, which the renderer used to show.
    CHECK(system_fallback_family(conf, 0x2208) == "DejaVu Math TeX Gyre");
    const CliResult plain = run_cli({"paper", "-o", (dir / "plain").string()});
    REQUIRE(plain.status == 0);
    const CliResult fixture = run_cli({"paper", "-o", (dir / "fixture_out").string()}, "", {{"FONTCONFIG_FILE", conf}});
    INFO(fixture.err);
    REQUIRE(fixture.status == 0);
    int compared = 0;
    for (const auto& entry : fs::directory_iterator(dir / "plain")) {
      if (entry.path().filename().string().front() == '.') continue;  // the build stamps
      CAPTURE(entry.path().filename().string());
      CHECK(read_file(dir / "fixture_out" / entry.path().filename()) == read_file(entry.path()));
      ++compared;
    }
    CHECK(compared == 18);  // six figures, PNG, SVG and PDF
  }

  TEST_CASE("build: a caption character in none of the style's fonts, exit 2, nothing written") {
    namespace fs = std::filesystem;
    const fs::path dir = scratch_dir("cli", "missing_glyph");
    fs::copy_file(k_examples + "circle.yaml", dir / "circle.yaml");
    const std::string manifest = (dir / "m.yaml").string();
    std::ofstream(manifest) << "output_dir: out\nstyle: paper\nfigures:\n"
                               "  - {name: a, scenario: circle.yaml, caption: \"Fig. 1. \u4E2D\", outputs: [a.png, a.svg]}\n";
    check_bad_input({"build", manifest}, "caption: U+4E2D '\u4E2D' is in none of the style's fonts");
    CHECK(!fs::exists(dir / "out" / "a.png"));
    CHECK(!fs::exists(dir / "out" / "a.svg"));
  }

  TEST_CASE("solve --format json: the keys other tools parse, with the paper's values") {
    const CliResult r = run_cli({"solve", k_examples + "paper-capture.yaml", "--format", "json"});
    REQUIRE(r.status == 0);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j["gamma"].get<double>() == doctest::Approx(0.7));
    CHECK(j["apollonius"]["center"][0].get<double>() == doctest::Approx(4.921569).epsilon(1e-6));
    CHECK(j["apollonius"]["radius"].get<double>() == doctest::Approx(3.431373).epsilon(1e-6));
    CHECK(j["projection"][1].get<double>() == doctest::Approx(1.878728).epsilon(1e-6));
    CHECK(j["barrier"].get<double>() == doctest::Approx(0.140051).epsilon(1e-5));
    CHECK(j["winner"] == "pursuer");
    CHECK(j["game"] == "capture");
    CHECK(j["value"].get<double>() == doctest::Approx(0.140051).epsilon(1e-5));
    CHECK(j["capture_point"][0].get<double>() == doctest::Approx(1.533015).epsilon(1e-6));
    CHECK(j["u_pursuer"].size() == 2);
    CHECK(j["u_evader"].size() == 2);
    // The example acknowledges the non-convexity (target: {accept: [non-convex]}).
    CHECK(j["warnings"].empty());
    REQUIRE(j["accepted_warnings"].size() == 1);
    CHECK(j["accepted_warnings"][0].get<std::string>().find("not convex") != std::string::npos);
    CHECK(r.err.empty());

    const CliResult a = run_cli({"solve", k_examples + "paper-attack.yaml", "--format", "json"});
    REQUIRE(a.status == 0);
    const auto ja = nlohmann::json::parse(a.out);
    CHECK(ja["winner"] == "evader");
    CHECK(ja["game"] == "attack");
    CHECK(ja["attack_point"].size() == 2);
    CHECK(ja["attack_solver"]["solver"] == "ipopt");
    CHECK(ja.find("capture_point") == ja.end());
  }

  TEST_CASE("solve, barrier, render --capture-radius: B_l, the oval's capture point and B_l = 0, and radius 0 changes nothing in solve and barrier") {
    const CliResult r = run_cli(circle("solve", {"--capture-radius", "1", "--format", "json"}));
    REQUIRE(r.status == 0);
    const auto j = nlohmann::json::parse(r.out);
    const auto j0 = nlohmann::json::parse(run_cli(circle("solve", {"--format", "json"})).out);
    CHECK(j["capture_radius"].get<double>() == 1.0);
    CHECK(j["barrier"].get<double>() > j0["barrier"].get<double>());
    CHECK(j0.find("capture_radius") == j0.end());
    if (j["game"] == "capture") {
      // x* on the oval: |x* - xE| = 0.5 (|x* - xP| - 1).
      const double x = j["capture_point"][0].get<double>(), y = j["capture_point"][1].get<double>();
      CHECK(std::hypot(x - 3, y - 2) == doctest::Approx(0.5 * (std::hypot(x, y + 2) - 1)).epsilon(1e-9));
    }
    const double kx = j["capture_pursuer_point"][0].get<double>(), ky = j["capture_pursuer_point"][1].get<double>();
    CHECK(std::hypot(kx, ky + 2) == doctest::Approx(1.0).epsilon(1e-12));
    const CliResult text = run_cli(circle("solve", {"--capture-radius", "1"}));
    CHECK(text.out.find("barrier B_l") != std::string::npos);
    // Radius 0 is point capture: the very same bytes, for solve, barrier and a rendered figure.
    for (const std::string command : {"solve", "barrier"}) {
      CHECK(run_cli(circle(command, {"--capture-radius", "0", "--format", "json"})).out ==
            run_cli(circle(command, {"--format", "json"})).out);
    }
    const auto b = nlohmann::json::parse(run_cli(circle("barrier", {"--capture-radius", "1", "--points", "50"})).out);
    CHECK(b["capture_radius"].get<double>() == 1.0);
    CHECK(b["points"].size() == 50);
    const std::filesystem::path dir = scratch_dir("cli", "capture_radius");
    const std::string scenario = k_examples + "circle.yaml";
    // (render without the flag is checked against the committed figures by build --check.)
    REQUIRE(run_cli({"render", scenario, "-o", (dir / "plain.svg").string()}).status == 0);
    REQUIRE(run_cli({"render", scenario, "-o", (dir / "oval.svg").string(), "--capture-radius", "0.5"}).status == 0);
    CHECK(read_file(dir / "oval.svg") != read_file(dir / "plain.svg"));
  }

  TEST_CASE("solve --ve 1: equal speeds give B1 and the winner, and say the capture game has no value") {
    // Unit disk, xP = (0, -2): the bisector half-plane of xE = (0, 5) is y >= 1.5, B1 = 0.5.
    const std::vector<std::string> equal = {"solve", "--target", "x^2 + y^2 - 1", "--pursuer", "0,-2", "--vp", "1", "--ve", "1"};
    const CliResult r = run_cli(with(equal, {"--evader", "0,5", "--format", "json"}));
    REQUIRE(r.status == 0);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j["gamma"].get<double>() == 1.0);
    CHECK(j.find("apollonius") == j.end());
    CHECK(j["bisector"]["offset"].get<double>() == doctest::Approx(1.5));
    CHECK(j["support_point"][1].get<double>() == doctest::Approx(1.0));
    CHECK(j["barrier"].get<double>() == doctest::Approx(0.5));
    CHECK(j["winner"] == "pursuer");
    CHECK(j["value"].is_null());
    CHECK(j["no_value"].get<std::string>().find("cannot capture the evader without a capture radius") != std::string::npos);
    CHECK(j["capture_point"][1].get<double>() == doctest::Approx(1.5));
    const CliResult t = run_cli(with(equal, {"--evader", "0,5", "--format", "text"}));
    REQUIRE(t.status == 0);
    CHECK(t.out.find("barrier B1") != std::string::npos);
    CHECK(t.out.find("value Vc                none: at equal speeds") != std::string::npos);
    // In the attack set the attack game keeps its value: x = (0.6, 0.8) direction, B1 = -0.1.
    const CliResult a = run_cli(with(equal, {"--evader", "3,2", "--format", "json"}));
    REQUIRE(a.status == 0);
    const auto ja = nlohmann::json::parse(a.out);
    CHECK(ja["barrier"].get<double>() == doctest::Approx(-0.1));
    CHECK(ja["winner"] == "evader");
    CHECK(ja["value"].get<double>() > 0.0);
    CHECK(ja.find("no_value") == ja.end());
  }

  TEST_CASE("solve --format json: dispersal and its points where the Apollonius centre has two nearest points") {
    const std::vector<std::string> discs = {"solve", "--target", "min((x - 1.5)^2 + y^2 - 1, (x + 1.5)^2 + y^2 - 1)",
                                            "--pursuer", "0,-3", "--vp", "1", "--ve", "0.5", "--format", "json"};
    const CliResult r = run_cli(with(discs, {"--evader", "0,4"}));
    REQUIRE(r.status == 0);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j["dispersal"] == true);
    REQUIRE(j["dispersal_points"].size() == 2);
    CHECK(j["dispersal_points"][0][0].get<double>() == doctest::Approx(-j["dispersal_points"][1][0].get<double>()));
    CHECK(r.err.find("warning: dispersal: the Apollonius centre has 2 nearest points") != std::string::npos);
    const auto off = nlohmann::json::parse(run_cli(with(discs, {"--evader", "0.3,4"})).out);
    CHECK(off.find("dispersal") == off.end());
  }

  TEST_CASE("solve: without its accept: [non-convex], the paper's scenario warns") {
    const std::filesystem::path dir = scratch_dir("cli", "accept");
    std::string text = read_file(k_examples + "paper-capture.yaml");
    const std::string accept = "  accept: [non-convex]\n";
    REQUIRE(text.find(accept) != std::string::npos);
    text.erase(text.find(accept), accept.size());
    const std::string path = (dir / "paper-unaccepted.yaml").string();
    std::ofstream(path) << text;
    const CliResult r = run_cli({"solve", path, "--format", "json"});
    REQUIRE(r.status == 0);
    CHECK(r.err.find("warning: target is not convex") != std::string::npos);
    const auto j = nlohmann::json::parse(r.out);
    REQUIRE(j["warnings"].size() == 1);
    CHECK(j["warnings"][0].get<std::string>().find("target is not convex") == 0);
    CHECK(!j.contains("accepted_warnings"));  // the key is written only when something was accepted
    CHECK(j["barrier"].get<double>() == doctest::Approx(0.140051).epsilon(1e-5));
  }

  TEST_CASE("solve: flags override the scenario file") {
    const CliResult r = run_cli({"solve", k_examples + "paper-capture.yaml", "--evader", "2.5,1", "--format", "json"});
    REQUIRE(r.status == 0);
    CHECK(nlohmann::json::parse(r.out)["game"] == "attack");
    const CliResult t = run_cli(circle("solve", {"--format", "text"}));
    REQUIRE(t.status == 0);
    CHECK(t.out.find("barrier B") != std::string::npos);
    CHECK(t.out.find("(length units)") != std::string::npos);
  }

  TEST_CASE("barrier --format json|csv: the curve's points") {
    const CliResult j = run_cli(circle("barrier", {"--points", "64", "--format", "json"}));
    REQUIRE(j.status == 0);
    const auto points = nlohmann::json::parse(j.out)["points"];
    CHECK(points.size() == 64);
    const CliResult c = run_cli(circle("barrier", {"--points", "64", "--format", "csv"}));
    REQUIRE(c.status == 0);
    std::istringstream in(c.out);
    std::string line;
    std::getline(in, line);
    CHECK(line == "x,y");
    int rows = 0;
    while (std::getline(in, line)) rows += !line.empty();
    CHECK(rows == 64);
  }

  TEST_CASE("simulate --format json|csv: outcome, times, final positions and the trajectory") {
    const CliResult r = run_cli({"simulate", k_examples + "paper-capture.yaml", "--pursuer-strategy", "pure-pursuit",
                                 "--dt", "0.002", "--format", "json"});
    REQUIRE(r.status == 0);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j["outcome"] == "attack");
    CHECK(j["t_switch"].is_number());
    CHECK(j["t_final"].get<double>() > j["t_switch"].get<double>());
    CHECK(j["final"]["evader"].size() == 2);
    CHECK(j["trajectory"][0].size() == 6);
    const auto& last = j["trajectory"].back();
    CHECK(last[0].get<double>() == j["t_final"].get<double>());
    CHECK(last[3].get<double>() == j["final"]["evader"][0].get<double>());

    const CliResult o = run_cli({"simulate", k_examples + "paper-capture.yaml", "--format", "json"});
    REQUIRE(o.status == 0);
    CHECK(nlohmann::json::parse(o.out)["t_switch"].is_null());

    // CSV: the header, the rows as they were computed, then the summary.
    const CliResult c = run_cli({"simulate", k_examples + "circle.yaml", "--dt", "0.01", "--format", "csv"});
    REQUIRE(c.status == 0);
    CHECK(c.out.rfind("t,xP,yP,xE,yE,B\n", 0) == 0);
    const std::size_t last_line = c.out.rfind('\n', c.out.size() - 2) + 1;
    CHECK(c.out.compare(last_line, 17, "# outcome=capture") == 0);
  }

  TEST_CASE("simulate: rows are written as they are computed, in memory flat in the number of steps" *
            doctest::skip(k_sanitized_build)) {  // ASan's quarantine and shadow memory swamp the numbers
    // Straight-line players that never meet: the game runs to --t-max, 10^5 and 10^6 steps.
    const auto run = [&](const char* t_max) {
      const CliResult r = run_cli({"simulate", k_examples + "circle.yaml", "--pursuer-strategy", "straight:0,-3",
                                   "--evader-strategy", "straight:3,3", "--dt", "1e-5", "--t-max", t_max,
                                   "--format", "csv"});
      REQUIRE(r.status == 0);
      CHECK(std::count(r.out.begin(), r.out.end(), '\n') == std::stol(t_max) * 100000 + 3);
      return static_cast<double>(r.peak_rss_kb);
    };
    const double small = run("1"), large = run("10");
    MESSAGE("peak RSS: 10^5 steps " << small / 1024 << " MB, 10^6 steps " << large / 1024 << " MB");
    CHECK(large <= 1.2 * small);
    CHECK(large < 50 * 1024);
  }

  TEST_CASE("simulate: an evader starting inside the target is an attack at t = 0") {
    const CliResult r = run_cli({"simulate", "--target", "x^2 + y^2 - 1", "--pursuer", "0,3", "--evader", "0.2,0",
                                 "--vp", "1", "--ve", "0.5", "--format", "json"});
    REQUIRE(r.status == 0);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j["outcome"] == "attack");
    CHECK(j["t_final"].get<double>() == 0.0);
  }

  TEST_CASE("bad input: one line, exit code 2, nothing on stdout") {
    const std::vector<std::string> state = {"--pursuer", "0,-2", "--evader", "3,2", "--vp", "1", "--ve", "0.5"};
    check_bad_input(with({"solve", "--target", "x^2 +* y"}, state), "unexpected '*' at column 6");
    check_bad_input(with({"solve", "--target", "x^2 + q"}, state), "unknown symbol 'q'");
    check_bad_input(with({"solve", "--target", "min() + x^2 + y^2"}, state), "min() needs at least one argument");
    check_bad_input(with({"solve", "--target", "x**2 + y^2 - 1"}, state), "use ^ for powers");
    check_bad_input(with({"solve", "--target", "x^2 + y^2 + 1"}, state), "target is empty");
    check_bad_input(with({"solve", "--target", "x - y"}, state), "target is unbounded");
    check_bad_input(with({"solve", "--target", " 5^x ^y-2 +x"}, state), "target boundary not traced");
    check_bad_input(circle("solve", {"--ve", "2"}), "an evader no faster than the pursuer");
    check_bad_input(circle("barrier", {"--ve", "1.5"}), "an evader no faster than the pursuer");
    check_bad_input(circle("simulate", {"--ve", "1.5"}), "an evader no faster than the pursuer");
    check_bad_input(circle("solve", {"--vp", "0"}), "positive finite");
    check_bad_input(circle("solve", {"--ve", "-0.5"}), "positive finite");
    check_bad_input(circle("solve", {"--ve", "inf"}), "finite number");
    check_bad_input(circle("solve", {"--evader", "nan,1"}), "two finite numbers");
    check_bad_input(circle("solve", {"--evader", "1"}), "two finite numbers");
    check_bad_input(circle("solve", {"--evader", "0,-2"}), "same point");
    check_bad_input(circle("solve", {"--capture-radius", "-1"}),
                    "capture radius must be a finite number >= 0, got -1; use 0 for point capture");
    check_bad_input(circle("solve", {"--capture-radius", "inf"}), "finite number");
    check_bad_input(circle("solve", {"--capture-radius", "5"}),
                    "capture radius 5 covers the evader (|xE - xP| = 5): it is captured before the game starts");
    check_bad_input(circle("barrier", {"--capture-radius", "-0.5"}), "capture radius must be a finite number >= 0");
    check_bad_input(circle("simulate", {"--capture-radius", "-1"}), "capture radius must be a finite number >= 0");
    check_bad_input(circle("simulate", {"--capture-radius", "6"}), "covers the evader");
    check_bad_input(circle("simulate", {"--dt", "0"}), "dt must be a positive");
    check_bad_input(circle("simulate", {"--dt", "-1"}), "dt must be a positive");
    check_bad_input(circle("simulate", {"--pursuer-strategy", "greedy"}), "unknown pursuer strategy");
    check_bad_input(circle("solve", {"--format", "xml"}), "unknown --format");
    check_bad_input(circle("barrier", {"--points", "2"}), "--points");
    check_bad_input(circle("solve", {"--no-such-flag"}), "Option 'no-such-flag' does not exist; see tptdg-figure help solve");
    check_bad_input(circle("solve", {"--format"}), "Option 'format' is missing an argument");
    CHECK(run_cli(circle("solve", {"--no-such-flag"})).err.find("\u2018") == std::string::npos);  // no typographic quotes
    check_bad_input({"solve", "--pursuer", "0,0"}, "no target");
    check_bad_input({"frobnicate"}, "unknown command");
    check_bad_input({"solve", "/nonexistent.yaml"}, "cannot open file");

    const std::filesystem::path dir = std::filesystem::path(TPTDG_BINARY_DIR) / "tests";
    const auto bad = [&](const std::string& name, const std::string& text, const std::string& message) {
      const std::string path = (dir / (name + ".yaml")).string();
      std::ofstream(path) << text;
      check_bad_input({"solve", path}, message);
    };
    const std::string ok = "target: {circle: {center: [0, 0], radius: 1}}\npursuer: {position: [0, -2], speed: 1}\n";
    bad("cli_missing", ok + "evader: {position: [3, 2]}\n", ":3:9: evader: missing key 'speed'");
    bad("cli_type", ok + "evader: {position: [3, 2], speed: [1]}\n", ":3:35: evader.speed: expected a number");
    bad("cli_unknown", ok + "evader: {position: [3, 2], speed: 0.5, colour: red}\n", ":3:40: unknown key 'colour'");
    bad("cli_strict", "target: {expression: \"x^4 + x^2*y^2 - 2*x*y^2 - 2*y^3 + y^4\", strict: true}\n"
                      "pursuer: {position: [1, -0.5], speed: 1}\nevader: {position: [3, 1], speed: 0.7}\n",
        "--strict");
  }

  TEST_CASE("barrier: the evader's position is not needed, and changes nothing when given") {
    const std::vector<std::string> no_evader = {"barrier", "--target", "x^2 + y^2 - 1", "--pursuer", "0,-2",
                                                "--vp", "1", "--ve", "0.5", "--points", "64"};
    const CliResult r = run_cli(with(no_evader, {"--format", "json"}));
    INFO(r.err);
    REQUIRE(r.status == 0);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j["inputs"]["evader"]["position"].is_null());
    CHECK(j["inputs"]["evader"]["speed"].get<double>() == 0.5);
    REQUIRE(j["points"].size() == 64);
    // On the closed-form barrier of the unit disk (Garcia et al.): |C| - 1 - R = 0.
    const double g = 0.5;
    for (const auto& p : j["points"]) {
      const double ex = p[0].get<double>(), ey = p[1].get<double>();
      const double cx = ex / (1 - g * g), cy = (ey + 2 * g * g) / (1 - g * g);
      const double radius = g * std::hypot(ex, ey + 2) / (1 - g * g);
      CHECK(std::abs(std::hypot(cx, cy) - 1 - radius) < 1e-9);
    }
    const CliResult given = run_cli(circle("barrier", {"--points", "64", "--format", "json"}));
    REQUIRE(given.status == 0);
    CHECK(nlohmann::json::parse(given.out)["points"] == j["points"]);
    const CliResult csv = run_cli(with(no_evader, {"--format", "csv"}));
    CHECK(csv.status == 0);
    CHECK(csv.out.rfind("x,y\n", 0) == 0);
    CHECK(run_cli(with(no_evader, {"--format", "text"})).status == 0);
  }

  TEST_CASE("--format json: one layout for every command, with the version and the inputs") {
    std::string version = run_cli({"--version"}).out.substr(std::string("tptdg-figure ").size());
    version.pop_back();  // the newline
    for (const auto& sample : std::vector<std::pair<std::string, std::vector<std::string>>>{
             {"solve", {}}, {"barrier", {"--points", "16"}}, {"simulate", {"--dt", "0.05"}}}) {
      const std::string& command = sample.first;  // not a structured binding: CAPTURE takes it by reference
      const std::vector<std::string>& extra = sample.second;
      CAPTURE(command);
      const CliResult r = run_cli(circle(command, with(extra, {"--format", "json"})));
      REQUIRE(r.status == 0);
      CHECK(r.out.rfind("{\n  \"tptdg\": \"" + version + "\",\n  \"command\": \"" +
                            command + "\",\n  \"inputs\": {\n    \"source\": \"command line\",\n",
                        0) == 0);
      check_json_layout(r.out);
      const auto j = nlohmann::json::parse(r.out);
      CHECK(j["inputs"]["target"]["expression"] == "x^2 + y^2 - 1");
      CHECK(j["inputs"]["pursuer"]["position"] == nlohmann::json::array({0, -2}));
      CHECK(j["inputs"]["pursuer"]["speed"].get<double>() == 1.0);
      CHECK(j["inputs"]["evader"]["position"] == nlohmann::json::array({3, 2}));
      CHECK(j["inputs"]["evader"]["speed"].get<double>() == 0.5);
      CHECK(j["warnings"].is_array());
    }
    // A scenario file's built-in shape is echoed as the file spells it.
    const CliResult e = run_cli({"solve", k_examples + "ellipse.yaml", "--format", "json"});
    REQUIRE(e.status == 0);
    const auto inputs = nlohmann::json::parse(e.out)["inputs"];
    CHECK(inputs["source"] == k_examples + "ellipse.yaml");
    CHECK(inputs["target"]["ellipse"]["semi_axes"].size() == 2);
    CHECK(inputs["target"]["ellipse"].contains("rotation_deg"));
  }

  TEST_CASE("numbers: the shortest text that reads back exactly, in JSON, CSV and text") {
    const std::vector<std::string> state = {"--target", "x^2 + y^2 - 1", "--pursuer", "3.204,-0.1", "--evader",
                                            "-2.7,2.9", "--vp", "1.1", "--ve", "0.7"};
    const CliResult solve = run_cli(with(with({"solve"}, state), {"--format", "json"}));
    REQUIRE(solve.status == 0);
    CHECK(solve.out.find("\"position\": [3.204, -0.1]") != std::string::npos);
    CHECK(solve.out.find("\"speed\": 1.1") != std::string::npos);
    check_shortest_numbers(solve.out);
    const CliResult text = run_cli(with(with({"solve"}, state), {"--format", "text"}));
    CHECK(text.out.find("(3.204, -0.1), speed 1.1") != std::string::npos);

    // The barrier's CSV and text give the very numbers of its JSON, each as short as it can be.
    const auto barrier = [&](const std::string& format) {
      const CliResult r = run_cli(with(with({"barrier"}, state), {"--points", "32", "--format", format}));
      REQUIRE(r.status == 0);
      check_shortest_numbers(r.out);
      return r.out;
    };
    const auto json = nlohmann::json::parse(barrier("json"));
    std::istringstream csv(barrier("csv"));
    std::string line;
    std::getline(csv, line);
    std::vector<double> from_csv;
    while (std::getline(csv, line)) {
      if (line.empty()) continue;
      const auto comma = line.find(',');
      from_csv.push_back(std::strtod(line.substr(0, comma).c_str(), nullptr));
      from_csv.push_back(std::strtod(line.substr(comma + 1).c_str(), nullptr));
    }
    std::vector<double> from_json;
    for (const auto& p : json["points"]) {
      from_json.push_back(p[0].get<double>());
      from_json.push_back(p[1].get<double>());
    }
    CHECK(from_csv == from_json);
    barrier("text");

    const CliResult sim = run_cli(with(with({"simulate"}, state), {"--dt", "0.01", "--format", "csv"}));
    REQUIRE(sim.status == 0);
    check_shortest_numbers(sim.out);
    check_shortest_numbers(run_cli(with(with({"simulate"}, state), {"--dt", "0.01", "--format", "json"})).out);
  }

  TEST_CASE("help COMMAND: the command's help, as COMMAND --help prints it") {
    for (const char* command : {"solve", "barrier", "simulate", "render", "paper", "build", "animate", "report"}) {
      CAPTURE(command);
      const CliResult r = run_cli({"help", command});
      CHECK(r.status == 0);
      CHECK(r.out.find(std::string("tptdg-figure ") + command) != std::string::npos);
      CHECK(r.out.find("--help") != std::string::npos);
      CHECK(r.out == run_cli({command, "--help"}).out);
    }
    CHECK(run_cli({"help", "barrier"}).out.find("--points") != std::string::npos);
    CHECK(run_cli({"help"}).out.find("help COMMAND") != std::string::npos);
    check_bad_input({"help", "frobnicate"}, "unknown command 'frobnicate'");
    check_bad_input({"help", "solve", "barrier"}, "unexpected argument 'barrier'");
  }

  TEST_CASE("render --bounds: the rectangle shown, as a scenario file's figure: bounds gives it") {
    const std::filesystem::path dir = scratch_dir("cli", "bounds");
    const std::string bounded = (dir / "bounded.yaml").string();
    std::ofstream(bounded) << read_file(k_examples + "circle.yaml") << "figure: {bounds: [-2.5, -3, 4, 3.5]}\n";
    const auto render = [&](const std::vector<std::string>& args, const std::string& name) {
      const std::string out = (dir / name).string();
      const CliResult r = run_cli(with(with({"render"}, args), {"-o", out, "--style", "web"}));
      INFO(r.err);
      REQUIRE(r.status == 0);
      return read_file(out);
    };
    const std::string flag = render({k_examples + "circle.yaml", "--bounds", "-2.5,-3,4,3.5"}, "flag.png");
    CHECK(flag == render({bounded}, "file.png"));
    CHECK(flag != render({k_examples + "circle.yaml"}, "fit.png"));
    CHECK(flag == render({bounded, "--bounds", "-2.5,-3,4,3.5"}, "both.png"));
    CHECK(flag != render({bounded, "--bounds", "-3,-3,4,3.5"}, "override.png"));  // the flag wins
  }

  TEST_CASE("render --bounds: an empty, non-finite or malformed rectangle is an error, nothing written") {
    const std::filesystem::path dir = scratch_dir("cli", "bounds_bad");
    const std::string png = (dir / "x.png").string();
    const std::string scenario = k_examples + "circle.yaml";
    for (const char* empty : {"1,0,0,1", "0,1,1,0", "0,0,0,1", "0,1,1,1"}) {
      check_bad_input({"render", scenario, "-o", png, "--bounds", empty}, "the rectangle is empty");
    }
    for (const char* malformed : {"0,0,nan,1", "0,0,inf,1", "-inf,0,1,1", "0,0,1", "0,0,1,1,", "0,0,1,1,2", "a,b,c,d", ""}) {
      check_bad_input({"render", scenario, "-o", png, "--bounds", malformed}, "four finite numbers");
    }
    check_bad_input({"render", scenario, "-o", png, "--view", "tube", "--bounds", "0,0,1,1"}, "not tube");
    CHECK(std::filesystem::is_empty(dir));
  }

  TEST_CASE("render, paper, build: write their files") {
    const std::filesystem::path dir = std::filesystem::path(TPTDG_BINARY_DIR) / "tests" / "cli_render";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    for (const char* ext : {"png", "svg", "pdf"}) {
      const std::string out = (dir / (std::string("circle.") + ext)).string();
      const CliResult r = run_cli({"render", k_examples + "circle.yaml", "-o", out, "--style", "web"});
      CHECK(r.status == 0);
      CHECK(std::filesystem::file_size(out) > 1000);
    }
    const CliResult sized = run_cli({"render", k_examples + "ellipse.yaml", "-o", (dir / "e.png").string(), "--width",
                                     "640", "--height", "480", "--what", "all,-dominance"});
    CHECK(sized.status == 0);
    const CliResult paper = run_cli({"paper", "-o", (dir / "paper").string(), "--formats", "svg"});
    CHECK(paper.status == 0);
    CHECK(std::filesystem::exists(dir / "paper" / "fig2b.svg"));
    CHECK(paper.out.find("wrote: fig1") != std::string::npos);
  }

  TEST_CASE("render --caption none: the caption is left out of PNG, SVG, PDF, EPS, PGF and TikZ output") {
    const std::filesystem::path dir = scratch_dir("cli", "caption_none");
    const std::string scenario = k_examples + "paper-capture.yaml";
    // The page height each format states (PNG: its IHDR, in px).
    const auto height = [](const std::string& bytes, const std::string& ext) {
      if (ext == "png") {
        REQUIRE(bytes.size() > 24);
        double h = 0;
        for (int i = 20; i < 24; ++i) h = h * 256 + static_cast<unsigned char>(bytes[i]);
        return h;
      }
      const std::string key = ext == "svg" ? "height=\"" : ext == "eps" ? "%%BoundingBox: 0 0 " : " x ";
      const std::size_t at = bytes.find(key);
      REQUIRE(at != std::string::npos);
      std::string rest = bytes.substr(at + key.size(), 40);
      if (ext == "eps") rest = rest.substr(rest.find(' ') + 1);
      return std::stod(rest);
    };
    for (const std::string ext : {"png", "svg", "pdf", "eps", "pgf", "tikz"}) {
      CAPTURE(ext);
      const std::string with = (dir / ("with." + ext)).string(), without = (dir / ("without." + ext)).string();
      REQUIRE(run_cli({"render", scenario, "-o", with}).status == 0);
      REQUIRE(run_cli({"render", scenario, "--caption", "none", "-o", without}).status == 0);
      const std::string a = read_file(with), b = read_file(without);
      if (ext == "pdf") {
        // The caption's words are in the PDF's text, and gone with --caption none.
        const auto text_of = [&](const std::string& pdf) {
          const std::string txt = pdf + ".txt";
          REQUIRE(std::system(("pdftotext '" + pdf + "' '" + txt + "'").c_str()) == 0);
          return read_file(txt);
        };
        CHECK(text_of(with).find("capture set") != std::string::npos);
        CHECK(text_of(without).find("capture set") == std::string::npos);
        continue;
      }
      CHECK(height(b, ext) < height(a, ext) - 10);
      if (ext == "pgf" || ext == "tikz") {
        CHECK(a.find("capture set") != std::string::npos);
        CHECK(b.find("capture set") == std::string::npos);
      }
    }
    // The SVG with real text says it in words.
    const std::string svg = (dir / "text.svg").string();
    REQUIRE(run_cli({"render", scenario, "--svg-text", "--caption", "none", "-o", svg}).status == 0);
    CHECK(read_file(svg).find("<tspan") != std::string::npos);
    CHECK(read_file(svg).find("capture set") == std::string::npos);
  }

  TEST_CASE("render --svg-text and --preset: bad combinations and names are one line, exit 2, nothing written") {
    const std::filesystem::path dir = scratch_dir("cli", "svg_text_preset_bad");
    const std::string scenario = k_examples + "circle.yaml";
    for (const char* ext : {"png", "pdf", "eps", "pgf"}) {
      check_bad_input({"render", scenario, "--svg-text", "-o", (dir / (std::string("x.") + ext)).string()},
                      "--svg-text applies to .svg output only");
    }
    check_bad_input({"render", scenario, "--svg-text", "--view", "tube", "-o", (dir / "t.svg").string()},
                    "--svg-text applies to --view plane only");
    check_bad_input({"render", scenario, "--preset", "ieee", "-o", (dir / "p.png").string()},
                    "unknown preset 'ieee'; use one of: ieee-column, ieee-double, elsevier-single");
    check_bad_input({"render", scenario, "--preset", "ieee-column", "--size", "wide", "-o", (dir / "p.png").string()},
                    "not both");
    check_bad_input({"paper", "--preset", "acm", "-o", (dir / "paper").string()}, "unknown preset 'acm'");
    CHECK(std::filesystem::is_empty(dir));
    // A good preset: the IEEE double column's 7.16 in.
    const std::string wide = (dir / "wide.svg").string();
    REQUIRE(run_cli({"render", scenario, "--preset", "ieee-double", "-o", wide}).status == 0);
    CHECK(read_file(wide).find("width=\"515.52pt\"") != std::string::npos);
  }

  TEST_CASE("polygon target: solve, barrier, simulate and render run on examples/polygon.yaml") {
    const std::string scenario = k_examples + "polygon.yaml";
    const CliResult solve = run_cli({"solve", scenario, "--format", "json"});
    REQUIRE(solve.status == 0);
    CHECK(solve.err.empty());  // a convex polygon: no warning
    const auto j = nlohmann::json::parse(solve.out);
    CHECK(j["inputs"]["target"]["polygon"]["vertices"].size() == 5);
    CHECK(std::isfinite(j["barrier"].get<double>()));
    const CliResult barrier = run_cli({"barrier", scenario, "--points", "200", "--format", "json"});
    REQUIRE(barrier.status == 0);
    CHECK(nlohmann::json::parse(barrier.out)["points"].size() == 200);
    const CliResult simulate = run_cli({"simulate", scenario, "--dt", "0.01", "--format", "json"});
    REQUIRE(simulate.status == 0);
    // Optimal play ends as the solution says.
    CHECK(nlohmann::json::parse(simulate.out)["outcome"] == (j["winner"] == "pursuer" ? "capture" : "attack"));
    const std::filesystem::path dir = scratch_dir("cli", "polygon");
    const std::string png = (dir / "polygon.png").string();
    const CliResult render = run_cli({"render", scenario, "-o", png});
    CHECK(render.status == 0);
    CHECK(std::filesystem::file_size(png) > 1000);
    // A bad vertex list is one line, exit 2.
    const std::string bad = (dir / "bad.yaml").string();
    std::ofstream(bad) << "target: {polygon: {vertices: [[0, 0], [1, 1], [1, 0], [0, 1]]}}\n"
                          "pursuer: {position: [3, 3], speed: 1}\nevader: {position: [4, 0], speed: 0.5}\n";
    check_bad_input({"solve", bad}, "the polygon intersects itself");
  }

  TEST_CASE("render, paper, build: bad input, one line, exit 2, no partial file") {
    const std::filesystem::path dir = std::filesystem::path(TPTDG_BINARY_DIR) / "tests" / "cli_render_bad";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    const std::string scenario = k_examples + "circle.yaml";
    const std::string png = (dir / "x.png").string();
    check_bad_input({"render", scenario, "-o", (dir / "x.gif").string()}, "unsupported extension '.gif'");
    check_bad_input({"render", scenario, "-o", "/nonexistent-dir/x.png"}, "does not exist");
    check_bad_input({"render", scenario, "-o", "/proc/x.png"}, "cannot write");
    check_bad_input({"render", scenario, "-o", png, "--width", "0"}, "from 1 to 16384");
    check_bad_input({"render", scenario, "-o", png, "--width", "20000"}, "from 1 to 16384");
    check_bad_input({"render", scenario, "-o", png, "--what", "targets"}, "unknown figure layer");
    check_bad_input({"render", scenario, "-o", png, "--view", "side"}, "unknown --view");
    check_bad_input({"render", scenario, "-o", png, "--ve", "1"}, "equal speeds (gamma = vE/vP = 1)");
    check_bad_input({"render", scenario, "-o", png, "--capture-radius", "100"}, "covers the evader");
    check_bad_input({"animate", scenario, "-o", (dir / "x.mp4").string(), "--ve", "1"}, "equal speeds (gamma = vE/vP = 1)");
    check_bad_input({"render", scenario, "-o", png, "--style", "poster"}, "poster");
    check_bad_input({"render", scenario}, "no output file");
    // A copied style with an unknown key, and one with an unknown colour.
    const std::string style = read_file(std::string(TPTDG_SOURCE_DIR) + "/templates/styles/paper.yaml");
    const auto edited = [&](const std::string& name, const std::string& from, const std::string& to) {
      std::string text = style;
      text.replace(text.find(from), from.size(), to);
      const std::string path = (dir / name).string();
      std::ofstream(path) << text;
      return path;
    };
    check_bad_input({"render", scenario, "-o", png, "--style", edited("key.yaml", "  font_size: 8", "  font_sise: 8")},
                    "font_sise");
    check_bad_input({"render", scenario, "-o", png, "--style", edited("colour.yaml", "stroke: \"#d00000\"", "stroke: redish")},
                    "redish");
    check_bad_input({"render", scenario, "-o", png, "--style",
                     edited("font.yaml", "STIXGeneral-Bold.otf", "STIXGeneral-Heavy.otf")},
                    "stix/STIXGeneral-Heavy.otf is not installed; install the Debian package fonts-stix");
    check_bad_input({"paper", "-o", (dir / "p").string(), "--formats", "png,gif"}, "unknown format 'gif'");
    check_bad_input({"paper"}, "no output directory");
    const std::string manifest = (dir / "m.yaml").string();
    std::ofstream(manifest) << "figures:\n  - {name: a, scenario: nowhere.yaml, outputs: [a.png]}\n";
    check_bad_input({"build", manifest}, "nowhere.yaml");
    check_bad_input({"build", k_examples + "paper.manifest.yaml", "--shard", "3/2"}, "expected K/N");
    check_bad_input({"build", k_examples + "paper.manifest.yaml", "--shard", "x"}, "expected K/N");
    // Nothing was written by any of them.
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
      CHECK(e.path().extension() == ".yaml");
    }
  }

  TEST_CASE("build: a bad figure anywhere in the manifest fails before any figure is written") {
    const std::filesystem::path dir = scratch_dir("cli", "build_bad_second");
    const std::string circle_scenario = k_examples + "circle.yaml";
    std::ofstream(dir / "broken.yaml") << "target: {expression: \"x^2 + (y\"}\n"
                                       << "pursuer: {position: [0, -2], speed: 1}\n"
                                       << "evader: {position: [3, 2], speed: 0.6}\n";
    const auto manifest = [&](const std::string& output_dir, const std::string& second) {
      const std::string path = (dir / "m.yaml").string();
      std::ofstream(path) << "output_dir: " << output_dir << "\nfigures:\n"
                          << "  - {name: first, scenario: " << circle_scenario << ", outputs: [a.png]}\n"
                          << "  - {name: second, " << second << "}\n";
      return path;
    };
    for (const auto& bad : std::vector<std::pair<std::string, std::string>>{
             {"scenario: " + circle_scenario + ", outputs: [b.png], size: poster", "poster"},
             {"scenario: " + circle_scenario + ", outputs: [b.png], style: no-such-style", "no-such-style"},
             {"scenario: " + circle_scenario + ", outputs: [b.bmp]", "'.bmp'"},
             {"scenario: broken.yaml, outputs: [b.png]", "figure 'second'"}}) {
      const std::string& second = bad.first;
      const std::string& message = bad.second;
      CAPTURE(second);
      // Into an existing folder: the first figure's old file is left as it was.
      std::filesystem::create_directories(dir / "old");
      std::ofstream(dir / "old" / "a.png") << "old";
      CliResult r = run_cli({"build", manifest("old", second)});
      CHECK(r.status == 2);
      CHECK(r.error_lines() == 1);
      CHECK(r.err.find(message) != std::string::npos);
      CHECK(read_file(dir / "old" / "a.png") == "old");
      CHECK(std::distance(std::filesystem::directory_iterator(dir / "old"), std::filesystem::directory_iterator()) ==
            1);
      // Into a new folder: none is made.
      r = run_cli({"build", manifest("new/figures", second)});
      CHECK(r.status == 2);
      CHECK(!std::filesystem::exists(dir / "new"));
    }
    // The same manifest with a good second figure builds both, so the first one was not the problem.
    const CliResult r = run_cli({"build", manifest("new/figures", "scenario: " + circle_scenario + ", outputs: [b.png]")});
    INFO(r.err);
    CHECK(r.status == 0);
    CHECK(std::filesystem::exists(dir / "new" / "figures" / "a.png"));
    CHECK(std::filesystem::exists(dir / "new" / "figures" / "b.png"));
  }

  TEST_CASE("paper, report: a failed command leaves no output folder behind") {
    const std::filesystem::path dir = scratch_dir("cli", "failed_no_folder");
    std::ofstream(dir / "incomplete.yaml") << "target: {circle: {center: [0, 0], radius: 1}}\n";
    check_bad_input({"paper", "-o", (dir / "paper" / "out").string(), "--style", "poster"}, "poster");
    check_bad_input({"report", (dir / "incomplete.yaml").string(), "-o", (dir / "report" / "out").string(), "--no-pdf"},
                    "incomplete.yaml");
    CHECK(!std::filesystem::exists(dir / "paper"));
    CHECK(!std::filesystem::exists(dir / "report"));
    // A folder that was there before stays, with what it held.
    std::filesystem::create_directories(dir / "kept");
    std::ofstream(dir / "kept" / "note.txt") << "mine";
    check_bad_input({"paper", "-o", (dir / "kept").string(), "--style", "poster"}, "poster");
    CHECK(read_file(dir / "kept" / "note.txt") == "mine");
  }

  TEST_CASE("solve, barrier, simulate: random valid scenarios exit 0 or 2, no sanitizer report, bounded time and memory") {
    const std::filesystem::path dir = scratch_dir("cli", "random_scenarios");
    std::mt19937 random(20261215);  // fixed: the same scenarios every run
    const auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(random); };
    const auto pick = [&](const std::vector<std::string>& options) {
      return options[std::uniform_int_distribution<std::size_t>(0, options.size() - 1)(random)];
    };
    const auto number = [](double v) {
      std::ostringstream s;
      s.precision(17);
      s << v;
      return s.str();
    };
    const auto point = [&](double range) { return "[" + number(uniform(-range, range)) + ", " + number(uniform(-range, range)) + "]"; };
    for (int k = 0; k < 16; ++k) {
      const double size = uniform(0.2, 3), a = uniform(-1, 1), b = uniform(-1, 1);
      const std::string target = pick({
          "circle: {center: " + point(2) + ", radius: " + number(size) + "}",
          "ellipse: {center: " + point(2) + ", semi_axes: [" + number(size) + ", " + number(uniform(0.2, 3)) +
              "], rotation_deg: " + number(uniform(-180, 180)) + "}",
          "expression: \"(x - " + number(a) + ")^2 + (y - " + number(b) + ")^2 - " + number(size * size) + "\"",
          "expression: \"abs(x) + abs(y) - " + number(size) + "\"",
          "expression: \"x^4 + y^4 - " + number(size) + "\"",
          "expression: \"sqrt(x^2 + y^2) - " + number(size) + "\"",
          "expression: \"x^4 + x^2*y^2 - 2*x*y^2 - 2*y^3 + y^4\"",
      });
      const std::string straight = "straight:" + number(uniform(-3, 3)) + "," + number(uniform(-3, 3));
      std::ostringstream yaml;
      yaml << "target: {" << target << "}\n"
           << "pursuer: {position: " << point(6) << ", speed: " << number(uniform(0.5, 2))
           << ", strategy: \"" << pick({"optimal", "pure-pursuit", straight}) << "\"}\n"
           << "evader: {position: " << point(6) << ", speed: " << number(uniform(0.1, 1.5))
           << ", strategy: \"" << pick({"optimal", "pure-evasion", straight}) << "\"}\n"
           << "simulation: {dt: " << number(uniform(1e-3, 0.05)) << ", t_max: " << number(uniform(1, 20)) << "}\n";
      const std::string path = (dir / ("scenario-" + std::to_string(k) + ".yaml")).string();
      std::ofstream(path) << yaml.str();
      for (const std::string command : {"solve", "barrier", "simulate"}) {
        CAPTURE(yaml.str());
        CAPTURE(command);
        const CliResult r = run_cli({command, path, "--format", "json"}, "", {}, 0, 60);  // a hang, not a speed test
        CHECK(!r.timed_out);
        CHECK((r.status == 0 || r.status == 2));
        CHECK(r.err.find("Sanitizer") == std::string::npos);
        CHECK(r.err.find("runtime error") == std::string::npos);
        CHECK(r.peak_rss_kb < 2L * 1024 * 1024);
        if (r.status == 2) {
          CHECK(r.error_lines() == 1);
        } else {
          CHECK(!nlohmann::json::parse(r.out, nullptr, false).is_discarded());
        }
      }
    }
  }

  TEST_CASE("build --check: exit 0 on the committed figures") {
    const CliResult r = run_cli({"build", k_examples + "paper.manifest.yaml", "--check"});
    INFO(r.out, r.err);
    CHECK(r.status == 0);
    CHECK(r.out.find("stale") == std::string::npos);
  }

  TEST_CASE("--help and --version succeed") {
    CHECK(run_cli({"--help"}).status == 0);
    CHECK(run_cli({"solve", "--help"}).out.find("--attack-solver") != std::string::npos);
    CHECK(run_cli({"--version"}).out.rfind("tptdg-figure ", 0) == 0);
  }

  TEST_CASE("solve in 3-D: a sphere or ellipsoid scenario, the JSON keys with 3-vectors, flags X,Y,Z override") {
    const std::string sphere = k_examples + "sphere-3d.yaml";
    const CliResult r = run_cli({"solve", sphere, "--format", "json"});
    INFO(r.err);
    REQUIRE(r.status == 0);
    const auto j = nlohmann::json::parse(r.out);
    for (const char* key : {"projection", "capture_point", "u_pursuer", "u_evader"}) CHECK(j[key].size() == 3);
    CHECK(j["apollonius"]["center"].size() == 3);
    CHECK(j["inputs"]["pursuer"]["position"] == nlohmann::json::array({0, -2, 0.5}));
    CHECK(j["inputs"]["target"]["sphere"]["radius"] == 1);
    // B = |C - c| - rho - R for the unit sphere at the origin.
    const double g = 0.6, g2 = g * g;
    const double xp[3] = {0, -2, 0.5}, xe[3] = {3, 2, 1};
    double c2 = 0.0, d2 = 0.0;
    for (int k = 0; k < 3; ++k) {
      c2 += std::pow((xe[k] - g2 * xp[k]) / (1 - g2), 2);
      d2 += std::pow(xe[k] - xp[k], 2);
    }
    CHECK(j["barrier"].get<double>() == doctest::Approx(std::sqrt(c2) - 1.0 - g * std::sqrt(d2) / (1 - g2)).epsilon(1e-12));
    // The flags move the players in space; the attack game has a 3-D attack point.
    const CliResult a = run_cli({"solve", k_examples + "ellipsoid-3d.yaml", "--pursuer", "-4,-3,2", "--evader",
                                 "2.2,1,0.4", "--format", "json"});
    INFO(a.err);
    REQUIRE(a.status == 0);
    const auto ja = nlohmann::json::parse(a.out);
    CHECK(ja["game"] == "attack");
    CHECK(ja["attack_point"].size() == 3);
    CHECK(ja["attack_solver"]["converged"] == true);
    CHECK(ja["inputs"]["evader"]["position"] == nlohmann::json::array({2.2, 1, 0.4}));
    const CliResult text = run_cli({"solve", sphere});
    CHECK(text.status == 0);
    CHECK(text.out.find("Apollonius sphere") != std::string::npos);
  }

  TEST_CASE("simulate in 3-D: JSON rows [t, xP, yP, zP, xE, yE, zE, B], CSV with z columns, the same keys with 3-vectors") {
    const std::string sphere = k_examples + "sphere-3d.yaml";
    const CliResult r = run_cli({"simulate", sphere, "--format", "json"});
    INFO(r.err);
    REQUIRE(r.status == 0);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j["command"] == "simulate");
    CHECK(j["strategies"]["pursuer"] == "optimal");
    CHECK(j["outcome"] == "capture");
    CHECK(j["final"]["pursuer"].size() == 3);
    CHECK(j["final"]["evader"].size() == 3);
    const auto& rows = j["trajectory"];
    REQUIRE(rows.size() > 2);
    CHECK(rows[0] == nlohmann::json::array({0, 0, -2, 0.5, 3, 2, 1, rows[0][7]}));
    const auto& last = rows.back();
    CHECK(last.size() == 8);
    CHECK(last[0].get<double>() == j["t_final"].get<double>());
    for (int k = 0; k < 3; ++k) {
      CHECK(last[1 + k].get<double>() == j["final"]["pursuer"][k].get<double>());
      CHECK(last[4 + k].get<double>() == j["final"]["evader"][k].get<double>());
    }
    // Optimal play keeps B, and ends where solve says, to the capture radius.
    const auto s = nlohmann::json::parse(run_cli({"solve", sphere, "--format", "json"}).out);
    CHECK(rows[rows.size() / 2][7].get<double>() == doctest::Approx(s["barrier"].get<double>()).epsilon(1e-9));
    double gap = 0.0;
    for (int k = 0; k < 3; ++k) gap += std::pow(last[4 + k].get<double>() - s["capture_point"][k].get<double>(), 2);
    CHECK(std::sqrt(gap) <= 2.0 * j["capture_radius"].get<double>());

    // CSV with z columns; other strategies, the same rows as JSON.
    const std::vector<std::string> chase{"simulate", sphere, "--pursuer-strategy", "pure-pursuit", "--evader-strategy",
                                         "straight:0,0,0", "--dt", "0.01"};
    auto with = [](std::vector<std::string> args, const char* format) {
      args.insert(args.end(), {"--format", format});
      return args;
    };
    const CliResult c = run_cli(with(chase, "csv"));
    INFO(c.err);
    REQUIRE(c.status == 0);
    CHECK(c.out.rfind("t,xP,yP,zP,xE,yE,zE,B\n0,0,-2,0.5,3,2,1,", 0) == 0);
    const auto cj = nlohmann::json::parse(run_cli(with(chase, "json")).out);
    CHECK(cj["strategies"]["evader"] == "straight:0,0,0");
    const std::size_t lines = static_cast<std::size_t>(std::count(c.out.begin(), c.out.end(), '\n'));
    CHECK(lines == cj["trajectory"].size() + 2);  // the header and the summary
    const std::size_t summary = c.out.rfind('\n', c.out.size() - 2) + 1;
    CHECK(c.out.compare(summary, 10 + cj["outcome"].get<std::string>().size(),
                        "# outcome=" + cj["outcome"].get<std::string>()) == 0);
    const CliResult text = run_cli(with(chase, "text"));
    CHECK(text.status == 0);
    CHECK(text.out.find("pursuer pure-pursuit, evader straight:0,0,0") != std::string::npos);
  }

  TEST_CASE("barrier in 3-D: a closed mesh as JSON, PLY and OBJ, about --points vertices, at least 500 by default") {
    const std::string sphere = k_examples + "sphere-3d.yaml";
    const CliResult r = run_cli({"barrier", sphere, "--format", "json"});
    INFO(r.err);
    REQUIRE(r.status == 0);
    const auto j = nlohmann::json::parse(r.out);
    const std::size_t nv = j["vertices"].size(), nt = j["triangles"].size();
    CHECK(nv >= 500);
    CHECK(nt == 2 * nv - 4);  // Euler: a closed surface of genus 0
    std::map<std::pair<int, int>, int> directed;
    for (const auto& t : j["triangles"]) {
      for (int k = 0; k < 3; ++k) ++directed[{t[k].get<int>(), t[(k + 1) % 3].get<int>()}];
    }
    bool closed = true;
    for (const auto& [e, count] : directed) closed = closed && count == 1 && directed.count({e.second, e.first}) == 1;
    CHECK(closed);
    const CliResult ply = run_cli({"barrier", sphere, "--format", "ply", "--points", "2000"});
    REQUIRE(ply.status == 0);
    CHECK(ply.out.rfind("ply\nformat ascii 1.0\n", 0) == 0);
    CHECK(ply.out.find("element vertex 1962\n") != std::string::npos);  // 10 * 14^2 + 2
    CHECK(ply.out.find("element face 3920\n") != std::string::npos);   // 20 * 14^2
    const CliResult obj = run_cli({"barrier", sphere, "--format", "obj", "--points", "2000"});
    REQUIRE(obj.status == 0);
    std::istringstream lines(obj.out);
    int v = 0, f = 0;
    for (std::string line; std::getline(lines, line);) v += line.rfind("v ", 0) == 0, f += line.rfind("f ", 0) == 0;
    CHECK(v == 1962);
    CHECK(f == 3920);
    CHECK(run_cli({"barrier", sphere, "--format", "json"}).out == r.out);  // deterministic
  }

  TEST_CASE("solve and barrier in 3-D with h(x, y, z): the sphere's B, the interior point, warnings in the JSON") {
    const std::vector<std::string> space = {"--pursuer", "0,-2,0.5", "--evader", "8,2,1", "--vp", "1", "--ve", "0.6", "--format", "json"};
    std::vector<std::string> args = {"solve", "--target", "(x - 5)^2 + y^2 + z^2 - 1", "--interior-point", "5.2,0,0"};
    args.insert(args.end(), space.begin(), space.end());
    const CliResult r = run_cli(args);
    INFO(r.err);
    REQUIRE(r.status == 0);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j["inputs"]["target"]["interior_point"] == nlohmann::json::array({5.2, 0, 0}));
    CHECK(j["projection"].size() == 3);
    // B = |C - c| - rho - R for the unit ball at (5, 0, 0).
    const double g = 0.6, g2 = g * g;
    const double xp[3] = {0, -2, 0.5}, xe[3] = {8, 2, 1}, centre[3] = {5, 0, 0};
    double c2 = 0.0, d2 = 0.0;
    for (int k = 0; k < 3; ++k) {
      c2 += std::pow((xe[k] - g2 * xp[k]) / (1 - g2) - centre[k], 2);
      d2 += std::pow(xe[k] - xp[k], 2);
    }
    CHECK(j["barrier"].get<double>() == doctest::Approx(std::sqrt(c2) - 1.0 - g * std::sqrt(d2) / (1 - g2)).epsilon(1e-12));
    std::vector<std::string> peanut = {"solve", "--target", "(x^2 + y^2 + z^2)^2 - 4*x^2 - 0.5"};
    peanut.insert(peanut.end(), space.begin(), space.end());
    const CliResult w = run_cli(peanut);
    REQUIRE(w.status == 0);
    CHECK(w.err.find("warning: target is not convex: its surface curves inward near (") != std::string::npos);
    CHECK(nlohmann::json::parse(w.out)["warnings"].size() == 1);
    const CliResult b = run_cli({"barrier", "--target", "x^4 + y^4 + z^4 - 1", "--pursuer", "0,-3,0.5", "--vp", "1", "--ve", "0.6",
                                 "--format", "json", "--points", "200"});
    REQUIRE(b.status == 0);
    const auto mesh = nlohmann::json::parse(b.out);
    CHECK(mesh["vertices"].size() == 162);
    CHECK(mesh["triangles"].size() == 320);
  }

  TEST_CASE("bad input in 3-D: mixed dimensions, a bad X,Y,Z, an empty sphere or ellipsoid: one line, exit 2") {
    const std::string sphere = k_examples + "sphere-3d.yaml";
    check_bad_input({"solve", sphere, "--evader", "3,2"}, "evader position has 2 coordinates but the target is 3-D");
    check_bad_input({"barrier", sphere, "--pursuer", "0,-2"}, "pursuer position has 2 coordinates but the target is 3-D");
    check_bad_input({"solve", "--target", "x^2 + y^2 - 1", "--pursuer", "0,-2", "--evader", "3,2,1", "--vp", "1", "--ve", "0.5"},
                    "evader position has 3 coordinates but the target is 2-D");
    check_bad_input({"solve", sphere, "--evader", "3,2,z"}, "two finite numbers (X,Y,Z with three in 3-D)");
    check_bad_input({"solve", sphere, "--evader", "3,2,1,0"}, "X,Y,Z with three in 3-D");
    check_bad_input({"solve", sphere, "--interior-point", "0,0"}, "the target is 3-D; give X,Y,Z");
    // h(x, y, z): a z makes the target 3-D, and every position then has three coordinates.
    const std::vector<std::string> space = {"--pursuer", "0,-2,0.5", "--evader", "3,2,1", "--vp", "1", "--ve", "0.6"};
    const auto in_space = [&](std::vector<std::string> head) {
      head.insert(head.end(), space.begin(), space.end());
      return head;
    };
    check_bad_input({"solve", "--target", "x^2 + y^2 + z^2 - 1", "--pursuer", "0,-2", "--evader", "3,2,1", "--vp", "1", "--ve", "0.6"},
                    "pursuer position has 2 coordinates but the target is 3-D");
    check_bad_input(in_space({"solve", "--target", "x^2 + y^2 + z^2 + 1"}), "target is empty: h(x, y, z)");
    check_bad_input(in_space({"barrier", "--target", "x^2 + y^2 - 1 + 0*z"}), "target is unbounded");
    check_bad_input(in_space({"solve", "--target", "(x^2 + y^2 + z^2)^2 - 4*x^2 - 0.5", "--strict"}),
                    "target is not convex: its surface curves inward near");
    check_bad_input(in_space({"solve", "--target", "x^2 + y^2 + z^2 - 1", "--interior-point", "2,0,0"}),
                    "target.interior_point (2, 0, 0) is not inside the target");
    // A straight: point with the other dimension's coordinates, a capture radius in 3-D.
    check_bad_input({"simulate", sphere, "--evader-strategy", "straight:1,2"},
                    "strategy straight:1,2: two coordinates in a 3-D scenario; use straight:X,Y,Z");
    check_bad_input({"simulate", sphere, "--pursuer-strategy", "straight:1,2,x"}, "strategy straight:1,2,x");
    check_bad_input({"simulate", k_examples + "circle.yaml", "--pursuer-strategy", "straight:1,2,3"},
                    "strategy straight:1,2,3: three coordinates in a 2-D scenario; use straight:X,Y");
    check_bad_input({"simulate", sphere, "--pursuer-strategy", "pure-evasion"}, "use optimal, pure-pursuit or straight:X,Y,Z");
    for (const char* format : {"json", "csv", "text"}) {
      check_bad_input({"simulate", sphere, "--capture-radius", "0.1", "--format", format},
                      "the game with a capture radius is 2-D only; leave it out in 3-D");
    }
    check_bad_input({"solve", sphere, "--capture-radius", "0.1"}, "capture radius is not supported in 3-D");
    const std::filesystem::path dir = std::filesystem::path(TPTDG_BINARY_DIR) / "tests";
    const auto bad = [&](const std::string& name, const std::string& text, const std::string& message) {
      const std::string path = (dir / (name + ".yaml")).string();
      std::ofstream(path) << text;
      check_bad_input({"solve", path}, message);
    };
    const std::string players = "pursuer: {position: [0, -2, 0], speed: 1}\nevader: {position: [3, 2, 1], speed: 0.5}\n";
    bad("cli3_empty_sphere", "target: {sphere: {center: [0, 0, 0], radius: 0}}\n" + players, "sphere radius must be a positive");
    bad("cli3_flat_ellipsoid", "target: {ellipsoid: {center: [0, 0, 0], semi_axes: [1, -1, 1]}}\n" + players,
        "ellipsoid semi-axis 2 must be a positive");
    bad("cli3_centre", "target: {sphere: {center: [0, 0], radius: 1}}\n" + players, "expected a point [x, y, z]");
    bad("cli3_mixed", "target: {circle: {center: [0, 0], radius: 1}}\n" + players,
        "expected a point [x, y], found a list of 3 numbers ([x, y, z] needs a 3-D target");
    bad("cli3_position", "target: {sphere: {center: [0, 0, 0], radius: 1}}\npursuer: {position: [0, -2, 0, 1], speed: 1}\n",
        "expected a point [x, y, z] (the target is 3-D), found a list of 4 numbers");
    bad("cli3_flat_position", "target: {sphere: {center: [0, 0, 0], radius: 1}}\npursuer: {position: [0, -2], speed: 1}\n",
        "expected a point [x, y, z] (the target is 3-D), found a list of 2 numbers");
  }
}
