#pragma once
/// \file
/// The lattice of a value grid: which states (`over`), the box and the nodes per axis. Nodes are
/// linspace(min, max, N) on each axis, both ends included, computed as NumPy's linspace does (so
/// np.linspace gives the same doubles); the flat index of a node is C order (last axis fastest).

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "tptdg/game.hpp"

namespace tptdg::grid {

/// `evader`: the pursuer is fixed, the array is (NX, NY) indexed [x, y] of the evader;
/// `state`: the full state, (NXP, NYP, NXE, NYE) indexed [xP, yP, xE, yE], both players over the box.
enum class Over { evader, state };
const char* to_string(Over over);
/// "evader" or "state"; throws tptdg::Error naming --over otherwise.
Over parse_over(const std::string& text);

/// [xmin, ymin, xmax, ymax], finite, min < max on both axes.
using Box = std::array<double, 4>;

struct Lattice {
  Over over = Over::evader;
  Box box{};
  std::vector<std::uint64_t> shape;  ///< 2 axes (evader) or 4 (state), each >= 2 nodes

  /// The product of `shape` (checked not to overflow by validate()).
  std::uint64_t node_count() const;
  /// The coordinate of node `i` of axis `axis`: x axes (even) span box[0]..box[2], y axes (odd)
  /// box[1]..box[3]; NumPy's linspace: min + i * ((max - min) / (N - 1)), the last node max exactly.
  double coordinate(std::size_t axis, std::uint64_t i) const;
  /// All nodes of one axis.
  std::vector<double> axis_nodes(std::size_t axis) const;
  /// Axis names: "x", "y" (evader) or "xP", "yP", "xE", "yE" (state).
  std::vector<std::string> axis_names() const;
  /// The state at flat index `flat` (C order); `pursuer` is the fixed pursuer of Over::evader.
  GameState state_at(std::uint64_t flat, const Vec2& pursuer) const;

  bool operator==(const Lattice&) const = default;
};

/// Throws tptdg::Error (naming --box or --shape and the fix) unless the box is finite with
/// min < max within limits::coordinate, `shape` has 2 (evader) or 4 (state) axes of at least 2
/// nodes, and the node count fits in 2^62 (so offsets in bytes fit in 64 bits).
void validate(const Lattice& lattice);

/// "XMIN,YMIN,XMAX,YMAX" as given to --box.
Box parse_box(const std::string& text);
/// "N1,N2[,N3,N4]" as given to --shape (whole numbers >= 2).
std::vector<std::uint64_t> parse_shape(const std::string& text);

/// The first flat index and one past the last of shard `index` (0-based) of `count`: the
/// contiguous C-order range [floor(index * n / count), floor((index + 1) * n / count)), so the
/// shards in order are the whole grid.
std::pair<std::uint64_t, std::uint64_t> shard_range(std::uint64_t nodes, int index, int count);

}  // namespace tptdg::grid
