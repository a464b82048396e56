// The 3-D game (docs/math.md, "The game in R^n"): B for an ellipsoid and for expression
// targets h(x, y, z), the attack point with Ipopt, the barrier surface mesh, loading an
// expression target. The 2-D solver's numbers are bench_solver's.

#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "tptdg/game.hpp"
#include "tptdg/simulate.hpp"
#include "tptdg/surface_mesh.hpp"
#include "tptdg/target3.hpp"

using namespace tptdg;

namespace {

const TargetSet<3>& ellipsoid() {
  static const auto t = make_ellipsoid_target({0, 0, 0}, {2, 1, 0.7}, {30, 20, 10});
  return *t;
}

// The same ellipsoid as h(x, y, z) = (z - c)^T M (z - c) - 1 written out, and a rounded box
// (examples/superellipsoid-3d.yaml).
const char* const k_ellipsoid_text =
    "0.65242726480941715*x^2 + 0.83477161958632395*y^2 + 1.8036174421348712*z^2 - 0.55933445023129602*x*y"
    " + 1.1466796034205058*x*z + 0.27577468436830144*y*z - 1";
const char* const k_superellipsoid_text = "(0.8*x + 0.6*y)^4 + ((-0.6*x + 0.8*y)/1.2)^4 + (z/0.8)^4 - 1";

const TargetSet<3>& ellipsoid_expression() {
  static const auto t = make_expression_target3(k_ellipsoid_text);
  return *t;
}

const TargetSet<3>& superellipsoid() {
  static const auto t = make_expression_target3(k_superellipsoid_text);
  return *t;
}

// B from the pursuer (0.5, -2.5, 1) to evaders around (3.5, 2, 1.5), in turn.
void barrier_loop(benchmark::State& state, const TargetSet<3>& target) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Vec3> es;
  for (int i = 0; i < 1024; ++i) es.emplace_back(3.5 + u(rng), 2.0 + u(rng), 1.5 + u(rng));
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(barrier(target, GameState3{{0.5, -2.5, 1}, es[i++ & 1023]}, 0.7));
  }
  state.SetItemsProcessed(state.iterations());
}

void barrier_ellipsoid(benchmark::State& state) { barrier_loop(state, ellipsoid()); }
BENCHMARK(barrier_ellipsoid);
// The table search and the KKT Newton steps of the 3-D expression target (docs/math.md).
void barrier_expression_ellipsoid(benchmark::State& state) { barrier_loop(state, ellipsoid_expression()); }
BENCHMARK(barrier_expression_ellipsoid);
void barrier_expression_superellipsoid(benchmark::State& state) { barrier_loop(state, superellipsoid()); }
BENCHMARK(barrier_expression_superellipsoid);

// Parsing, the interior point, the table of 10242 rays and every check.
void load_expression_superellipsoid(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(make_expression_target3(k_superellipsoid_text));
}
BENCHMARK(load_expression_superellipsoid)->Unit(benchmark::kMillisecond);

// The surface scan and Ipopt, or Newton on the optimality system, at an attack-set state.
void attack_point_ellipsoid(benchmark::State& state, AttackSolver solver) {
  for (auto _ : state) {
    benchmark::DoNotOptimize(solve_attack_point(ellipsoid(), {-4, -3, 2}, {2.2, 1, 0.4}, 0.7, solver));
  }
}
BENCHMARK_CAPTURE(attack_point_ellipsoid, ipopt, AttackSolver::ipopt)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(attack_point_ellipsoid, newton, AttackSolver::newton)->Unit(benchmark::kMillisecond);

void attack_point_expression_superellipsoid(benchmark::State& state) {
  for (auto _ : state) {
    benchmark::DoNotOptimize(solve_attack_point(superellipsoid(), {-4, -3, 2}, {1.6, 0.8, 0.4}, 0.7, AttackSolver::ipopt));
  }
}
BENCHMARK(attack_point_expression_superellipsoid)->Unit(benchmark::kMillisecond);

// The whole game of examples/ellipsoid-3d.yaml (attack set) and a capture-set state, dt = 1e-3,
// both players optimal (the per-step solves on the Newton path, as the simulate command's).
void simulate_game_3d(benchmark::State& state, GameState3 start) {
  const auto pursuer = make_strategy<3>(Role::pursuer, "optimal");
  const auto evader = make_strategy<3>(Role::evader, "optimal");
  SimulationOptions o;
  o.attack_solver = AttackSolver::newton;
  for (auto _ : state) {
    benchmark::DoNotOptimize(simulate(ellipsoid(), start, {1.0, 0.7}, *pursuer, *evader, o, [](const TrajectorySample3&) {}));
  }
}
BENCHMARK_CAPTURE(simulate_game_3d, optimal_attack, GameState3{{0.5, -2.5, 1}, {3, 1.5, 1}})->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(simulate_game_3d, optimal_capture, GameState3{{2.5, 0.5, 1.5}, {3.5, 2, -0.5}})->Unit(benchmark::kMillisecond);

// 10 * 32^2 + 2 = 10242 vertices, 20480 triangles.
void barrier_surface_20480_triangles(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(barrier_surface(ellipsoid(), {0.5, -2.5, 1}, 0.7, 10242));
}
BENCHMARK(barrier_surface_20480_triangles)->Unit(benchmark::kMillisecond);
void barrier_surface_expression_20480_triangles(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(barrier_surface(superellipsoid(), {0.5, -2.5, 1}, 0.7, 10242));
}
BENCHMARK(barrier_surface_expression_20480_triangles)->Unit(benchmark::kMillisecond);

}  // namespace
