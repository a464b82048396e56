#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tptdg/error.hpp"
#include "tptdg/scenario.hpp"

using namespace tptdg;

namespace {

std::string write_temp(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::path(TPTDG_BINARY_DIR) / "tests" / ("scenario_" + name + ".yaml");
  std::ofstream(path) << text;
  return path.string();
}

const char* k_complete = R"(target:
  expression: "x^2 + y^2 - 1"
pursuer:
  position: [0, -2]
  speed: 1
evader:
  position: [3, 2]
  speed: 0.5
)";

std::string error_of(const std::string& text) {
  try {
    (void)load_scenario(write_temp("case", text));
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_SUITE("scenario") {
  TEST_CASE("load_scenario: the shipped examples load and are complete") {
    for (const char* name : {"paper-capture", "paper-attack", "circle", "ellipse", "polygon"}) {
      CAPTURE(name);
      const Scenario s = load_scenario(std::string(TPTDG_SOURCE_DIR) + "/examples/" + name + ".yaml");
      CHECK_NOTHROW(s.require_complete());
      CHECK(s.speeds().gamma() < 1.0);
      CHECK_NOTHROW((void)s.target->build());
    }
  }

  TEST_CASE("load_scenario: reads every field") {
    const Scenario s = load_scenario(write_temp("full", R"(title: "A test"
target:
  ellipse: {center: [1, 2], semi_axes: [3, 1], rotation_deg: 10}
pursuer: {position: [0, -2], speed: 1, strategy: pure-pursuit}
evader: {position: [3, 2], speed: 0.5, strategy: "straight:1,2"}
capture_radius: 0.01
attack_solver: newton
simulation: {dt: 0.002, t_max: 9}
figure: {anything: 1}
)"));
    CHECK(s.title == "A test");
    CHECK(s.target->kind == TargetSpec::Kind::ellipse);
    CHECK(s.target->semi_axes == Vec2(3, 1));
    CHECK(s.target->rotation_deg == 10.0);
    CHECK(s.pursuer.strategy == "pure-pursuit");
    CHECK(s.evader.strategy == "straight:1,2");
    CHECK(*s.simulation.capture_radius == 0.01);
    CHECK(*s.attack_solver == AttackSolver::newton);
    CHECK(s.simulation.dt == 0.002);
    CHECK(s.simulation.t_max == 9.0);
    CHECK(s.figure["anything"].as<int>() == 1);
  }

  TEST_CASE("load_scenario: a missing key, a wrong type or an unknown key names line and column") {
    std::string text = k_complete;
    CHECK(error_of(std::string(k_complete).replace(text.find("  speed: 0.5\n"), 13, "")).find(":7:3: evader: missing key 'speed'") != std::string::npos);
    CHECK(error_of(std::string(k_complete).replace(text.find("0.5"), 3, "fast")).find(":8:10: evader.speed: expected a number, found 'fast'") != std::string::npos);
    CHECK(error_of(std::string(k_complete) + "spede: 3\n").find(":9:1: unknown key 'spede' in the document") != std::string::npos);
    CHECK(error_of(std::string(k_complete).replace(text.find("  speed: 1\n"), 11, "  speed: 1\n  colour: red\n"))
              .find(":6:3: unknown key 'colour' in 'pursuer' (expected one of: position, speed, strategy)") != std::string::npos);
    CHECK(error_of(std::string(k_complete).replace(text.find("speed: 1"), 5, "sped")).find(":5:3: pursuer: unknown key 'sped'; did you mean 'speed'?") != std::string::npos);
    CHECK(error_of(std::string(k_complete).replace(text.find("[0, -2]"), 7, "[0, -2, 1]")).find("expected a point [x, y]") != std::string::npos);
    CHECK(error_of("target: [1, 2]\n").find(":1:9: target must be a mapping") != std::string::npos);
    CHECK(error_of("target: {expression: x, circle: {center: [0,0], radius: 1}}\n").find("exactly one of") != std::string::npos);
    CHECK(error_of("pursuer: [\n").find("YAML syntax error") != std::string::npos);
    CHECK(error_of(std::string(k_complete) + "attack_solver: cplex\n").find("use ipopt or newton") != std::string::npos);
  }

  TEST_CASE("load_scenario: a polygon target reads its vertices, bad ones name the line") {
    const Scenario s = load_scenario(write_temp("polygon", "target:\n  polygon: {vertices: [[0, 0], [2, 0], [1, 1.5]]}\n"
                                                             "pursuer: {position: [0, -2], speed: 1}\n"
                                                             "evader: {position: [3, 2], speed: 0.5}\n"));
    REQUIRE(s.target->kind == TargetSpec::Kind::polygon);
    CHECK(s.target->vertices == std::vector<Vec2>{{0, 0}, {2, 0}, {1, 1.5}});
    CHECK(s.target->build()->h({1, 0.5}) < 0.0);
    CHECK(error_of("target: {polygon: {vertices: [[0, 0], [2], [1, 1]]}}\n").find(":1:39: target.polygon.vertices: expected a point [x, y]") != std::string::npos);
    CHECK(error_of("target: {polygon: {vertices: 3}}\n").find("expected a list of points") != std::string::npos);
    CHECK(error_of("target: {polygon: {vertices: [[0, 0], [1, 0], [1, .nan]]}}\n").find("finite numbers") != std::string::npos);
    CHECK(error_of("target: {polygon: {points: []}}\n").find("missing key 'vertices'") != std::string::npos);
  }

  TEST_CASE("load_scenario: target accept: [non-convex] acknowledges the paper's warning, unknown names are errors") {
    const std::string paper = "target:\n  expression: \"x^4 + x^2*y^2 - 2*x*y^2 - 2*y^3 + y^4\"\n";
    const std::string players = "pursuer: {position: [1, -0.5], speed: 1}\nevader: {position: [3, 1], speed: 0.7}\n";
    const auto plain = load_scenario(write_temp("paper_plain", paper + players)).target->build();
    REQUIRE(plain->warnings().size() == 1);
    CHECK(plain->accepted_warnings().empty());
    TargetSpec strict = *load_scenario(write_temp("paper_strict", paper + "  strict: true\n" + players)).target;
    CHECK_THROWS_WITH_AS(strict.build(), doctest::Contains("not convex"), Error);
    const Scenario accepted = load_scenario(write_temp("paper_accept", paper + "  accept: [non-convex]\n  strict: true\n" + players));
    CHECK(accepted.target->accept_non_convex);
    const auto quiet = accepted.target->build();  // strict, yet no error: the warning is acknowledged
    CHECK(quiet->warnings().empty());
    CHECK(quiet->accepted_warnings() == plain->warnings());
    CHECK(!quiet->is_convex());  // still treated as non-convex (global projection, arrival by sampling)
    // non-smooth is a separate kind: accepting it leaves the non-convexity warning.
    const auto other = load_scenario(write_temp("paper_smooth", paper + "  accept: [non-smooth]\n" + players)).target->build();
    CHECK(other->warnings().size() == 1);
    CHECK(error_of(paper + "  accept: [convex]\n" + players).find(":3:11: target.accept: unknown warning 'convex'; accept non-convex or non-smooth") != std::string::npos);
    CHECK(error_of(paper + "  accept: non-convex\n" + players).find("target.accept: expected a list such as [non-convex]") != std::string::npos);
  }

  TEST_CASE("load_scenario: a missing file is an error naming it") {
    CHECK_THROWS_WITH_AS(load_scenario("/nonexistent/scenario.yaml"), doctest::Contains("/nonexistent/scenario.yaml"), Error);
  }

  TEST_CASE("Scenario::require_complete: names the missing piece and the flag") {
    Scenario s;
    s.source = "command line";
    CHECK_THROWS_WITH_AS(s.require_complete(), doctest::Contains("--target"), Error);
    s.target = TargetSpec{};
    CHECK_THROWS_WITH_AS(s.require_complete(), doctest::Contains("--pursuer"), Error);
  }
}
