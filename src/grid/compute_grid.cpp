#include "tptdg/grid/compute_grid.hpp"

#include <thread>
#include <vector>

#include "tptdg/error.hpp"
#include "tptdg/grid/parallel_states.hpp"

namespace tptdg::grid {

void compute_values(const GridProblem& p, std::uint64_t first, std::span<double> out, int threads) {
  const std::uint64_t nodes = p.lattice.node_count();
  if (first > nodes || out.size() > nodes - first) throw Error("grid: nodes outside the lattice were asked for");
  const int count = threads > 0 ? threads : static_cast<int>(std::thread::hardware_concurrency());
  for_each_state(out.size(), count, [&](std::size_t i) {
    out[i] = quantity_at(p.quantity, p.target, p.lattice.state_at(first + i, p.pursuer), p.gamma);
  });
}

void compute_grid(const GridProblem& p, std::uint64_t first, std::uint64_t end, int threads,
                  const std::function<void(std::span<const double>)>& sink,
                  const std::function<void(std::uint64_t)>& progress) {
  std::vector<double> piece(static_cast<std::size_t>(std::min(end - first, k_grid_piece)));
  for (std::uint64_t at = first; at < end;) {
    const auto n = static_cast<std::size_t>(std::min(end - at, k_grid_piece));
    const std::span<double> values(piece.data(), n);
    compute_values(p, at, values, threads);
    sink(values);
    at += n;
    if (progress) progress(at - first);
  }
}

}  // namespace tptdg::grid
