// Solver speed targets (issue 2): B for the quartic >= 1e6 evaluations/s per core (issue 10: on a
// 12-vertex polygon >= 5e6/s; B1 at gamma = 1 at least as fast as B; B_l with a capture radius
// >= 5e5/s); projection onto
// an ellipse < 1 us; barrier curve of 1000 points < 2 ms for the quartic; attack point with Ipopt
// < 3 ms median and with the Newton fast path < 30 us. Whole simulated games (issue 15): no
// regression beyond 5%.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "tptdg/attack_point.hpp"
#include "tptdg/barrier_curve.hpp"
#include "tptdg/game.hpp"
#include "tptdg/limits.hpp"
#include "tptdg/scenario.hpp"
#include "tptdg/simulate.hpp"
#include "tptdg/yaml_reader.hpp"

namespace {

using namespace tptdg;

const Target& paper() {
  static const auto t = make_expression_target("x^4 + x^2*y^2 - 2*x*y^2 - 2*y^3 + y^4");
  return *t;
}

// Evader positions around the paper's state, fixed so every run sees the same work.
std::vector<Vec2> evaders(int n) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Vec2> out;
  for (int i = 0; i < n; ++i) out.emplace_back(3.0 + u(rng), 1.0 + u(rng));
  return out;
}

// B (or B1 at gamma = 1) from the pursuer (1, -0.5) to the evaders above, in turn.
void barrier_loop(benchmark::State& state, const Target& target, double gamma) {
  const auto es = evaders(1024);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(barrier(target, {{1, -0.5}, es[i++ & 1023]}, gamma));
  }
  state.SetItemsProcessed(state.iterations());
}

const Target& polygon_12() {
  static const auto t = [] {
    std::vector<Vec2> vertices;
    for (int k = 0; k < 12; ++k) vertices.emplace_back(1.2 * std::cos(k * M_PI / 6.0), 1.2 * std::sin(k * M_PI / 6.0));
    return make_polygon_target(vertices);
  }();
  return *t;
}

const Target& ellipse() {
  static const auto t = make_ellipse_target({0.5, -1}, {3, 1}, 35);
  return *t;
}

void barrier_quartic(benchmark::State& state) { barrier_loop(state, paper(), 0.7); }
BENCHMARK(barrier_quartic);

// B on a regular 12-gon of radius 1.2 (issue 10: >= 5 M/s per core), the same evaders.
void barrier_polygon_12(benchmark::State& state) { barrier_loop(state, polygon_12(), 0.7); }
BENCHMARK(barrier_polygon_12);

void barrier_ellipse(benchmark::State& state) { barrier_loop(state, ellipse(), 0.7); }
BENCHMARK(barrier_ellipse);

// B1 at equal speeds (issue 10: at least as fast as B): the support point instead of the
// projection of the Apollonius centre.
void barrier1_quartic(benchmark::State& state) { barrier_loop(state, paper(), 1.0); }
BENCHMARK(barrier1_quartic);
void barrier1_polygon_12(benchmark::State& state) { barrier_loop(state, polygon_12(), 1.0); }
BENCHMARK(barrier1_polygon_12);
void barrier1_ellipse(benchmark::State& state) { barrier_loop(state, ellipse(), 1.0); }
BENCHMARK(barrier1_ellipse);

// B_l with a capture radius (issue 10: >= 500,000/s per core): l = 0.2 on the same states, to be
// read beside barrier_* (the l = 0 path) from the same run.
void barrier_radius_loop(benchmark::State& state, const Target& target, double gamma, double l) {
  const auto es = evaders(1024);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(barrier(target, {{1, -0.5}, es[i++ & 1023]}, gamma, l));
  }
  state.SetItemsProcessed(state.iterations());
}
void barrier_radius_quartic(benchmark::State& state) { barrier_radius_loop(state, paper(), 0.7, 0.2); }
BENCHMARK(barrier_radius_quartic);
void barrier_radius_polygon_12(benchmark::State& state) { barrier_radius_loop(state, polygon_12(), 0.7, 0.2); }
BENCHMARK(barrier_radius_polygon_12);
void barrier_radius_ellipse(benchmark::State& state) { barrier_radius_loop(state, ellipse(), 0.7, 0.2); }
BENCHMARK(barrier_radius_ellipse);

void projection_ellipse(benchmark::State& state) {
  const auto cs = evaders(1024);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(ellipse().project(cs[i++ & 1023] * 2.0));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(projection_ellipse);

void barrier_curve_quartic_1000(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(barrier_curve(paper(), {1, -0.5}, 0.7, 1000));
}
BENCHMARK(barrier_curve_quartic_1000)->Unit(benchmark::kMillisecond);

void attack_point(benchmark::State& state, AttackSolver solver) {
  // Attack-set states near the paper's (2.5, 1).
  std::vector<Vec2> es;
  for (const Vec2& e : evaders(256)) {
    const Vec2 q = e - Vec2(0.5, 0.0);
    if (barrier(paper(), {{1, -0.5}, q}, 0.7) < -0.05 && paper().project(q).distance > 0.2) es.push_back(q);
  }
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(solve_attack_point(paper(), {1, -0.5}, es[i++ % es.size()], 0.7, solver));
  }
}
BENCHMARK_CAPTURE(attack_point, ipopt, AttackSolver::ipopt)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK_CAPTURE(attack_point, newton, AttackSolver::newton)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);

// One whole game from the paper's states: optimal play solves the game every step; pure pursuit
// against an evader running straight for the target is the stepping and event location alone.
void simulate_game(benchmark::State& state, GameState start, const char* pursuer, const char* evader) {
  const auto p = make_strategy(Role::pursuer, pursuer);
  const auto e = make_strategy(Role::evader, evader);
  SimulationOptions o;
  o.t_max = 20;
  // Point capture (a radius that is set is the game's and costs B_l per step: issue 10); 0 is met
  // exactly by the interception within a step, as 1e-7 was before.
  o.capture_radius = 0.0;
  for (auto _ : state) benchmark::DoNotOptimize(simulate(paper(), start, {1.0, 0.7}, *p, *e, o));
}
BENCHMARK_CAPTURE(simulate_game, optimal_capture, GameState{{1, -0.5}, {3, 1}}, "optimal", "optimal")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(simulate_game, optimal_attack, GameState{{1, -0.5}, {2.5, 1}}, "optimal", "optimal")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(simulate_game, pursuit_straight, GameState{{-3, -2}, {3, 3}}, "pure-pursuit", "straight:0.8,0.6")->Unit(benchmark::kMillisecond);

// What `tptdg-figure solve examples/paper-capture.yaml` does: load (with the limit checks), build
// the target (its checks), solve.
const std::string k_paper_scenario = std::string(TPTDG_SOURCE_DIR) + "/examples/paper-capture.yaml";

void solve_paper_scenario(benchmark::State& state) {
  for (auto _ : state) {
    const Scenario s = load_scenario(k_paper_scenario);
    benchmark::DoNotOptimize(solve_game(*s.target->build(), s.state(), s.speeds()));
  }
}
BENCHMARK(solve_paper_scenario)->Unit(benchmark::kMillisecond);

// The limit checks of that run alone (issue 14: under 1% of the above): the YAML tree walk, the
// expression length, text, point and step checks. The parser's per-node constant checks are a
// type test each and are inside the solve above.
void limit_checks_paper_scenario(benchmark::State& state) {
  const YAML::Node root = load_yaml_file(k_paper_scenario);
  const Scenario s = load_scenario(k_paper_scenario);
  for (auto _ : state) {
    check_yaml_tree(root, k_paper_scenario);
    limits::check(limits::expression_length, static_cast<double>(s.target->expression.size()), "expression", "");
    limits::check_text(s.title, "title");
    limits::check_point(*s.pursuer.position, "pursuer");
    limits::check_point(*s.evader.position, "evader");
    validate(s.simulation);
  }
}
BENCHMARK(limit_checks_paper_scenario)->Unit(benchmark::kMicrosecond);

}  // namespace
