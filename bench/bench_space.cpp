// The 3-D game (docs/math.md, "The game in R^n"): B for an ellipsoid, the attack point with
// Ipopt, the barrier surface mesh. The 2-D solver's numbers are bench_solver's.

#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "tptdg/game.hpp"
#include "tptdg/surface_mesh.hpp"
#include "tptdg/target3.hpp"

using namespace tptdg;

namespace {

const TargetSet<3>& ellipsoid() {
  static const auto t = make_ellipsoid_target({0, 0, 0}, {2, 1, 0.7}, {30, 20, 10});
  return *t;
}

// B from the pursuer (0.5, -2.5, 1) to evaders around (3.5, 2, 1.5), in turn.
void barrier_ellipsoid(benchmark::State& state) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Vec3> es;
  for (int i = 0; i < 1024; ++i) es.emplace_back(3.5 + u(rng), 2.0 + u(rng), 1.5 + u(rng));
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(barrier(ellipsoid(), GameState3{{0.5, -2.5, 1}, es[i++ & 1023]}, 0.7));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(barrier_ellipsoid);

// The surface scan and Ipopt, at an attack-set state.
void attack_point_ellipsoid(benchmark::State& state) {
  for (auto _ : state) {
    benchmark::DoNotOptimize(solve_attack_point(ellipsoid(), {-4, -3, 2}, {2.2, 1, 0.4}, 0.7, AttackSolver::ipopt));
  }
}
BENCHMARK(attack_point_ellipsoid)->Unit(benchmark::kMillisecond);

// 10 * 32^2 + 2 = 10242 vertices, 20480 triangles.
void barrier_surface_20480_triangles(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(barrier_surface(ellipsoid(), {0.5, -2.5, 1}, 0.7, 10242));
}
BENCHMARK(barrier_surface_20480_triangles)->Unit(benchmark::kMillisecond);

}  // namespace
