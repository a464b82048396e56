#pragma once
/// \file
/// Computing a value grid: every node on its own (so the values do not depend on the thread
/// count, the pieces or the shards: the same node, the same double), on all cores.

#include <cstdint>
#include <functional>
#include <span>

#include "tptdg/grid/lattice.hpp"
#include "tptdg/grid/quantity.hpp"

namespace tptdg::grid {

/// What to compute: `quantity` on `lattice` for `target` at speed ratio `gamma`; `pursuer` is
/// the fixed pursuer of Over::evader (unused for Over::state).
struct GridProblem {
  const Target& target;
  Lattice lattice;
  Quantity quantity = Quantity::barrier;
  Vec2 pursuer = Vec2::Zero();
  double gamma = 0.5;
};

/// The values of flat C-order nodes [first, first + out.size()) into `out`, on `threads` threads
/// (< 1: all cores). Throws tptdg::Error if the range is outside the lattice.
void compute_values(const GridProblem& problem, std::uint64_t first, std::span<double> out, int threads = 0);

/// Nodes per piece of compute_grid: 2^16 (512 KiB of values).
inline constexpr std::uint64_t k_grid_piece = std::uint64_t{1} << 16;

/// The values of nodes [first, end), computed in pieces of k_grid_piece nodes and handed to `sink`
/// in order as each is done (so memory stays flat for any size); `progress` (if set) gets the
/// number of nodes done after each piece.
void compute_grid(const GridProblem& problem, std::uint64_t first, std::uint64_t end, int threads,
                  const std::function<void(std::span<const double>)>& sink,
                  const std::function<void(std::uint64_t)>& progress = {});

}  // namespace tptdg::grid
