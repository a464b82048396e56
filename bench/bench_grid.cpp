// Value grids (issue 16): the 4-D winner grid at 49^4 (5.8 million states) for a circle target
// under 3 s on the 2 cores (ToolboxLS: 274 s); the same grid on one thread; a barrier grid of the
// evader's plane for an ellipse; and writing 2^20 values to each file format.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <vector>

#include "tptdg/grid/compute_grid.hpp"
#include "tptdg/grid/grid_writer.hpp"

namespace {

using namespace tptdg;
using namespace tptdg::grid;

// The whole lattice through compute_grid, as tptdg-figure grid runs it (without the file).
void run_grid(benchmark::State& state, const Target& target, const Lattice& lattice, Quantity q, int threads) {
  const GridProblem p{target, lattice, q, {0.0, -2.0}, 0.6};
  double sum = 0.0;
  for (auto _ : state) {
    compute_grid(p, 0, lattice.node_count(), threads, [&](std::span<const double> v) { sum += v[0]; });
  }
  benchmark::DoNotOptimize(sum);
  state.counters["states/s"] = benchmark::Counter(static_cast<double>(lattice.node_count()) * static_cast<double>(state.iterations()),
                                                  benchmark::Counter::kIsRate);
}

const Lattice k_state_49{Over::state, {-3.0, -3.0, 3.0, 3.0}, {49, 49, 49, 49}};

void winner_grid_49_4_circle(benchmark::State& state) {
  static const auto circle = make_circle_target({0.0, 0.0}, 1.0);
  run_grid(state, *circle, k_state_49, Quantity::winner, static_cast<int>(state.range(0)));
}
BENCHMARK(winner_grid_49_4_circle)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void barrier_grid_500_2_ellipse(benchmark::State& state) {
  static const auto ellipse = make_ellipse_target({0.0, 0.0}, {2.0, 0.8}, 30.0);
  run_grid(state, *ellipse, {Over::evader, {-4.0, -4.0, 5.0, 5.0}, {500, 500}}, Quantity::barrier, 2);
}
BENCHMARK(barrier_grid_500_2_ellipse)->Unit(benchmark::kMillisecond)->UseRealTime();

void write_grid_file(benchmark::State& state, const char* name) {
  const std::string path = (std::filesystem::temp_directory_path() / name).string();
  const GridMetadata m{{Over::evader, {-1.0, -1.0, 1.0, 1.0}, {1024, 1024}}, Quantity::barrier, "{}", std::nullopt};
  std::vector<double> piece(k_grid_piece, 0.5);
  for (auto _ : state) {
    const auto w = open_grid_writer(path, grid_format_of(path, "-o"), m);
    for (int k = 0; k < 16; ++k) w->write(piece);
    w->finish();
  }
  std::filesystem::remove(path);
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * (1 << 20) * 8);
}
BENCHMARK_CAPTURE(write_grid_file, npy, "tptdg-bench-grid.npy")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(write_grid_file, h5, "tptdg-bench-grid.h5")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(write_grid_file, mat, "tptdg-bench-grid.mat")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(write_grid_file, csv, "tptdg-bench-grid.csv")->Unit(benchmark::kMillisecond);

}  // namespace
