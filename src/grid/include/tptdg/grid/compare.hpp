#pragma once
/// \file
/// Scoring another tool's value array against the exact barrier (docs/math.md, "Compare"):
/// which nodes name the wrong winner, how far (in cells) each lies from the exact barrier, and how
/// far the array's zero level lies from the exact barrier curve.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "tptdg/grid/grid_reader.hpp"
#include "tptdg/grid/lattice.hpp"

namespace tptdg::grid {

/// Which sign of the other tool's value means the pursuer wins. pursuer_positive: v > 0 (tptdg's
/// barrier and value; an HJ value function whose reach set, v <= 0, is the evader's win);
/// evader_positive: v < 0 (a value function whose reach set is the pursuer's capture set).
/// A value of 0 goes to the side that does not win strictly; NaN names no winner (always wrong).
enum class Sign { pursuer_positive, evader_positive };
const char* to_string(Sign sign);
/// "pursuer-positive" or "evader-positive"; throws tptdg::Error naming --sign otherwise.
Sign parse_sign(const std::string& text);

/// The wrong nodes listed by index (the first ones in C order).
inline constexpr std::size_t k_listed_wrong_nodes = 100;

struct WrongNode {
  std::uint64_t flat = 0;
  std::vector<std::uint64_t> index;  ///< per axis, 0-based
  std::vector<double> coordinates;   ///< the node's state, per axis
  double value = 0.0;                ///< the other tool's
  double barrier = 0.0;              ///< the exact B
  double cells_from_barrier = 0.0;   ///< cells_from_barrier() of the node
};

/// Wrong nodes whose distance to the barrier, in cells, is in [from, to).
struct HistogramBin {
  double from = 0.0;
  double to = 0.0;
  std::uint64_t count = 0;
};

/// The distance from the exact barrier curve's samples to the array's zero level.
struct ZeroLevelError {
  std::uint64_t samples = 0;  ///< curve points inside the box (those outside are not measured)
  double max_distance = 0.0;  ///< length units
  double mean_distance = 0.0;
  double max_cells = 0.0;     ///< the same over the smaller cell side
  double mean_cells = 0.0;
};

struct Comparison {
  std::uint64_t nodes = 0;
  std::uint64_t wrong = 0;
  double wrong_share = 0.0;
  std::vector<WrongNode> first_wrong;  ///< up to k_listed_wrong_nodes
  double max_cells_from_barrier = 0.0;  ///< 0 when no node is wrong
  std::vector<HistogramBin> histogram;  ///< [0, 1), [1, 2), [2, 4), ... up to the last non-empty bin
  std::optional<ZeroLevelError> zero_level;
  std::string zero_level_note;  ///< why zero_level is missing, or which slice it was measured on
};

struct CompareProblem {
  const Target& target;
  Lattice lattice;
  Vec2 pursuer = Vec2::Zero();  ///< Over::evader's fixed pursuer, and the slice of Over::state
  double gamma = 0.5;
  Sign sign = Sign::pursuer_positive;
  std::string values_name = "the values";  ///< names the array in messages
};

/// Compares the array of `values` (its shape must be the lattice's, else tptdg::Error naming
/// both) node by node with the exact winner, streaming it in pieces of k_grid_piece nodes on
/// `threads` threads (< 1: all cores); `on_wrong` (if set) gets each wrong node's flat index and
/// exact B in order, `progress` the nodes done. The zero-level error is measured on the evader plane:
/// the whole array (Over::evader) or the slice at `pursuer` if it is a lattice node (Over::state).
Comparison compare_values(const CompareProblem& problem, GridReader& values, int threads,
                          const std::function<void(std::uint64_t, double)>& on_wrong = {},
                          const std::function<void(std::uint64_t)>& progress = {});

/// The distance of node `flat` to the exact barrier in cells: |B| / |g|, with g the gradient of
/// B in cell units (h_a dB/dx_a on axis a) by central differences (one-sided at the box's edge);
/// 0 where B = 0; capped at the largest extent of the lattice in cells (its value where g vanishes).
double cells_from_barrier(const CompareProblem& problem, std::uint64_t flat, double barrier_at_node);

/// The flat index of the first node of the Over::state lattice's slice at pursuer `at` (the
/// slice is the shape[2] x shape[3] nodes from there on), or nullopt when `at` is no lattice
/// node (within 1e-9 of a cell on each axis).
std::optional<std::uint64_t> pursuer_slice(const Lattice& lattice, const Vec2& at);

/// An array in memory as a GridReader (no metadata): `values` (C order) must outlive it.
std::unique_ptr<GridReader> array_reader(std::vector<std::uint64_t> shape, std::span<const double> values);

}  // namespace tptdg::grid
