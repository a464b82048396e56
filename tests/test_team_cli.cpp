// `tptdg-figure solve` on team scenarios (issue 8): the JSON keys and values, the text tables, the
// flags, a list of one each being today's two-player game byte for byte, and the bad inputs.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"

namespace fs = std::filesystem;
using nlohmann::ordered_json;

namespace {

const std::string k_examples = std::string(TPTDG_SOURCE_DIR) + "/examples/";
const std::string k_team = k_examples + "team-3v2.yaml";

void write_text(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

ordered_json solve_json(const std::vector<std::string>& args) {
  std::vector<std::string> a = {"solve"};
  a.insert(a.end(), args.begin(), args.end());
  a.insert(a.end(), {"--format", "json"});
  const CliResult r = run_cli(a);
  REQUIRE_MESSAGE(r.status == 0, r.err);
  return ordered_json::parse(r.out);
}

}  // namespace

TEST_SUITE("team_cli") {
  TEST_CASE("solve --format json on a team: the keys, the pairwise barriers of the two-player game, the assignment") {
    const ordered_json j = solve_json({k_team});
    std::vector<std::string> keys;
    for (const auto& [k, v] : j.items()) keys.push_back(k);
    CHECK(keys == std::vector<std::string>{"tptdg", "command", "inputs", "max_group", "pursuers", "evaders",
                                           "pairwise_barrier", "team_barrier", "assignment", "guaranteed_captures",
                                           "free_evaders", "warnings"});
    REQUIRE(j["pursuers"].size() == 3);
    REQUIRE(j["evaders"].size() == 2);
    CHECK(j["pursuers"][1]["name"] == "P2");
    CHECK(j["pursuers"][1]["speed"] == 1.2);
    CHECK(j["evaders"][0]["position"] == ordered_json::array({3, 0}));
    // pairwise_barrier[i][j] is the two-player solve's B, to the last digit.
    for (int i = 0; i < 3; ++i) {
      for (int e = 0; e < 2; ++e) {
        const auto& p = j["pursuers"][i];
        const auto& v = j["evaders"][e];
        const auto pos = [](const ordered_json& x) { return x[0].dump() + "," + x[1].dump(); };
        const ordered_json two = solve_json({"--target", "x^2 + y^2 - 1", "--pursuer", pos(p["position"]), "--vp",
                                             p["speed"].dump(), "--evader", pos(v["position"]), "--ve", v["speed"].dump()});
        CHECK(j["pairwise_barrier"][i][e] == two["barrier"]);
      }
    }
    // No pursuer alone stops E1; P1 and P3 together do; P2 alone stops E2.
    for (int i = 0; i < 3; ++i) CHECK(j["pairwise_barrier"][i][0].get<double>() < 0.0);
    CHECK(j["team_barrier"][0].get<double>() > 0.0);
    REQUIRE(j["assignment"].size() == 2);
    CHECK(j["assignment"][0]["evader"] == 0);
    CHECK(j["assignment"][0]["pursuers"] == ordered_json::array({0, 2}));
    CHECK(j["assignment"][0]["barrier"].get<double>() > 0.0);
    CHECK(j["assignment"][1]["pursuers"] == ordered_json::array({1}));
    CHECK(j["assignment"][1]["barrier"] == j["pairwise_barrier"][1][1]);
    CHECK(j["guaranteed_captures"] == 2);
    CHECK(j["free_evaders"] == ordered_json::array());
    // With groups of one, E1 goes free.
    const ordered_json single = solve_json({k_team, "--max-group", "1"});
    CHECK(single["guaranteed_captures"] == 1);
    CHECK(single["free_evaders"] == ordered_json::array({0}));
  }

  TEST_CASE("solve: repeated --pursuer/--evader and --vp/--ve lists make the same team as the file") {
    const ordered_json file = solve_json({k_team});
    const ordered_json flags = solve_json({"--target", "x^2 + y^2 - 1", "--pursuer", "1.5,-2", "--pursuer", "-2.5,-1",
                                           "--pursuer", "2,2.5", "--vp", "1,1.2,1", "--evader", "3,0", "--evader",
                                           "-1.5,2.5", "--ve", "0.85", "--ve", "0.6"});
    for (const char* key : {"pursuers", "evaders", "pairwise_barrier", "team_barrier", "assignment", "free_evaders"}) {
      CAPTURE(key);
      CHECK(file[key] == flags[key]);
    }
    // One --vp for all; flags replace the file's positions, keeping names and speeds.
    const ordered_json moved = solve_json({k_team, "--evader", "3,0.1", "--evader", "-1.5,2.5"});
    CHECK(moved["evaders"][0]["name"] == "E1");
    CHECK(moved["evaders"][0]["speed"] == 0.85);
    CHECK(moved["evaders"][0]["position"] == ordered_json::array({3, 0.1}));
  }

  TEST_CASE("solve, simulate, barrier: lists of one pursuer and one evader are the two-player game, byte for byte") {
    const fs::path two = scratch_dir("team_cli", "two"), lists = scratch_dir("team_cli", "lists");
    fs::copy_file(k_examples + "circle.yaml", two / "s.yaml");
    write_text(lists / "s.yaml",
               "title: \"Circular target\"\ntarget:\n  circle: {center: [0, 0], radius: 1}\n"
               "pursuers:\n  - {name: Hunter, position: [0, -2], speed: 1}\n"
               "evaders:\n  - {position: [3, 2], speed: 0.6}\nsimulation:\n  dt: 0.001\n  t_max: 30\n");
    for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
             {"solve", "s.yaml"}, {"solve", "s.yaml", "--format", "json"}, {"simulate", "s.yaml", "--format", "json"},
             {"barrier", "s.yaml", "--format", "json"}}) {
      CAPTURE(args[0]);
      const CliResult a = run_cli(args, two.string()), b = run_cli(args, lists.string());
      CHECK(a.status == 0);
      CHECK(b.status == 0);
      CHECK(a.out == b.out);
      CHECK(a.err == b.err);
    }
  }

  TEST_CASE("solve --format text on a team: the players, the barrier matrix and the assignment as tables") {
    const CliResult r = run_cli({"solve", k_team});
    REQUIRE(r.status == 0);
    CHECK(r.out.find("guaranteed captures  2") != std::string::npos);
    CHECK(r.out.find("\n               E1           E2\n") != std::string::npos);
    CHECK(r.out.find("\nteam    ") != std::string::npos);
    CHECK(r.out.find("\nE1        P1, P3  ") != std::string::npos);
    CHECK(r.out.find("\nP2       (-2.5, -1)    1.2\n") != std::string::npos);
    // Same input, same bytes.
    CHECK(run_cli({"solve", k_team}).out == r.out);
  }

  TEST_CASE("bad team input: one line naming the problem, exit code 2, nothing on stdout") {
    const fs::path dir = scratch_dir("team_cli", "bad");
    const std::string head = "target:\n  circle: {center: [0, 0], radius: 1}\n";
    const std::string two_pursuers = "pursuers:\n  - {position: [0, -2], speed: 1}\n  - {position: [2, 0], speed: 1}\n";
    const std::string evaders = "evaders:\n  - {position: [3, 2], speed: 0.5}\n";
    const std::vector<std::pair<std::string, std::string>> files = {
        {head + "pursuers: []\n" + evaders, "the list is empty"},
        {head + "pursuers:\n  - {speed: 1}\n  - {position: [2, 0], speed: 1}\n" + evaders, "missing key 'position'"},
        {head + "pursuers:\n  - {position: [0, -2], speed: 1}\n  - {position: [0, -2], speed: 1}\n" + evaders,
         "players P1 and P2 start at the same point"},
        {head + "pursuers:\n  - {position: [0, -2], speed: 1}\n  - {name: Slow, position: [2, 0], speed: 0.5}\n" + evaders,
         "evader E1 (speed 0.5) is not slower than pursuer Slow (speed 0.5)"},
        {head + two_pursuers + "pursuer: {position: [1, 1], speed: 1}\n" + evaders, "give either 'pursuer' or 'pursuers'"},
    };
    std::vector<std::pair<std::vector<std::string>, std::string>> runs;
    for (std::size_t k = 0; k < files.size(); ++k) {
      const fs::path f = dir / ("bad" + std::to_string(k) + ".yaml");
      write_text(f, files[k].first);
      runs.push_back({{"solve", f.string()}, files[k].second});
    }
    const fs::path good = dir / "good.yaml";
    write_text(good, head + two_pursuers + evaders);
    runs.push_back({{"solve", good.string(), "--max-group", "0"}, "--max-group 0"});
    runs.push_back({{"solve", good.string(), "--vp", "1,1,1"}, "--vp has 3 values for 2 pursuers"});
    runs.push_back({{"barrier", good.string()}, "only `solve`, `simulate`, `render`, `animate`, `build` and `report` play team games"});
    runs.push_back({{"simulate", good.string(), "--reassign", "often"}, "--reassign 'often': use events or never"});
    runs.push_back({{"simulate", good.string(), "--format", "csv"}, "a team game is written as json or text"});
    runs.push_back({{"simulate", good.string(), "--evader-strategy", "pure-evasion"}, "a team evader plays optimal or straight:X,Y"});
    runs.push_back({{"solve", k_team, "--format", "json", "--max-group", "x"}, "--max-group"});
    for (const auto& run : runs) {
      const auto& args = run.first;  // (clang 14 cannot CAPTURE a structured binding)
      const auto& expected = run.second;
      const CliResult r = run_cli(args);
      CAPTURE(args.back());
      CAPTURE(r.err);
      CHECK(r.status == 2);
      CHECK(r.out.empty());
      CHECK(r.error_lines() == 1);
      CHECK(r.err.find(expected) != std::string::npos);
    }
  }

  TEST_CASE("simulate --format json on a team: per-evader outcomes, final positions, rows of every player") {
    const CliResult r = run_cli({"simulate", k_team, "--dt", "0.01", "--t-max", "40"});
    REQUIRE_MESSAGE(r.status == 0, r.err);
    const ordered_json j = ordered_json::parse(r.out);
    for (const char* key : {"trajectory", "evaders", "pursuers", "t_final", "capture_radius", "warnings"}) {
      CAPTURE(key);
      CHECK(j.contains(key));
    }
    REQUIRE(j["evaders"].size() == 2);
    REQUIRE(j["pursuers"].size() == 3);
    // The assignment stops both (solve's guaranteed_captures is 2): both are captured, by a member of their group.
    CHECK(j["evaders"][0]["outcome"] == "captured");
    CHECK(j["evaders"][1]["outcome"] == "captured");
    const auto by0 = j["evaders"][0]["by"][0].get<int>();
    CHECK((by0 == 0 || by0 == 2));
    CHECK(j["evaders"][1]["by"] == ordered_json::array({1}));
    const auto& rows = j["trajectory"];
    REQUIRE(rows.size() > 10);
    CHECK(rows[0].size() == 1 + 2 * 3 + 2 * 2);
    CHECK(rows[0][1] == 1.5);
    CHECK(rows.back()[0] == j["t_final"]);
    CHECK(j["pursuers"][2]["final"] == ordered_json::array({rows.back()[5], rows.back()[6]}));
    CHECK(run_cli({"simulate", k_team, "--dt", "0.01", "--t-max", "40"}).out == r.out);
  }

  TEST_CASE("render and animate on a team: exit 0, the files written, the same bytes twice") {
    const fs::path dir = scratch_dir("team_cli", "render");
    for (const char* ext : {"png", "svg", "pdf"}) {
      CAPTURE(ext);
      const fs::path a = dir / (std::string("a.") + ext), b = dir / (std::string("b.") + ext);
      for (const fs::path& out : {a, b}) {
        const CliResult r = run_cli({"render", k_team, "-o", out.string()});
        REQUIRE_MESSAGE(r.status == 0, r.err);
        CHECK(r.out.empty());
      }
      REQUIRE(fs::file_size(a) > 1000);
      CHECK(read_file(a) == read_file(b));
    }
    const fs::path g1 = dir / "g1.png";
    CHECK(run_cli({"render", k_team, "--max-group", "1", "--region-speed", "0.6", "--preset", "ieee-column", "-o", g1.string()}).status == 0);
    CHECK(fs::file_size(g1) > 1000);
    CHECK(read_file(g1) != read_file(dir / "a.png"));
    std::vector<std::string> frames[2];
    for (int k = 0; k < 2; ++k) {
      const fs::path out = dir / ("frames" + std::to_string(k));
      const CliResult r = run_cli({"animate", k_team, "-o", out.string() + "/", "--fps", "3", "--duration", "1", "--width", "320",
                                   "--height", "180", "--quiet"});
      REQUIRE_MESSAGE(r.status == 0, r.err);
      for (int f = 1; f <= 4; ++f) {
        const fs::path frame = out / ("frame_00000" + std::to_string(f) + ".png");
        REQUIRE(fs::exists(frame));
        frames[k].push_back(read_file(frame));
      }
    }
    CHECK(frames[0] == frames[1]);
    CHECK(frames[0][0] != frames[0][3]);  // the players move
  }

  TEST_CASE("team figure options that make no sense: one line, exit code 2, nothing written") {
    const fs::path dir = scratch_dir("team_cli", "render_bad");
    const std::string circle = k_examples + "circle.yaml";
    const fs::path two_player_region = dir / "two.yaml";
    write_text(two_player_region, read_file(circle) + "\nfigure:\n  region_speed: 0.5\n");
    const fs::path out = dir / "out.png";
    const std::vector<std::pair<std::vector<std::string>, std::string>> runs = {
        {{"render", k_team, "--region-speed", "1.1", "-o", out.string()}, "region speed 1.1"},
        {{"render", k_team, "--region-speed", "-1", "-o", out.string()}, "region speed -1"},
        {{"render", circle, "--region-speed", "0.5", "-o", out.string()}, "--region-speed applies to team scenarios"},
        {{"render", circle, "--max-group", "2", "-o", out.string()}, "--max-group applies to team scenarios"},
        {{"render", two_player_region.string(), "-o", out.string()}, "region_speed: applies to team scenarios"},
        {{"render", k_team, "--max-group", "0", "-o", out.string()}, "--max-group"},
        {{"render", k_team, "--view", "landscape", "-o", out.string()}, "a team scenario is drawn in the plane"},
        {{"render", k_team, "--what", "all,dispersal", "-o", out.string()}, "a team figure has no dispersal curve"},
        {{"animate", k_team, "--view", "tube", "--orbit", "-o", (dir / "v.mp4").string()}, "a team scenario is animated in the plane"},
        {{"animate", k_team, "--region-speed", "0.5", "-o", (dir / "f").string() + "/"}, "region-speed"},
    };
    for (const auto& run : runs) {
      const auto& args = run.first;
      const auto& expected = run.second;
      CAPTURE(args[2]);
      const CliResult r = run_cli(args);
      CAPTURE(r.err);
      CHECK(r.status == 2);
      CHECK(r.error_lines() == 1);
      CHECK(r.err.find(expected) != std::string::npos);
      CHECK(!fs::exists(out));
    }
  }
}
