#pragma once
/// \file
/// What a grid file says about itself: the lattice, the quantity, the scenario it was computed
/// for and, for a shard, which part of the grid it holds. Stored as one JSON object (to_json) in
/// every format: the sidecar FILE.npy.json of a .npy, an attribute of a .h5, a variable of a .mat.

#include <cstdint>
#include <optional>
#include <string>

#include "tptdg/grid/lattice.hpp"
#include "tptdg/grid/quantity.hpp"

namespace tptdg::grid {

/// Shard `index` (0-based; K = index + 1 in --shard K/N) of `count`: the flat C-order nodes
/// [first, end) of the lattice (shard_range), stored as a 1-D array of end - first values.
struct Shard {
  int index = 0;
  int count = 1;
  std::uint64_t first = 0;
  std::uint64_t end = 0;
  bool operator==(const Shard&) const = default;
};

struct GridMetadata {
  Lattice lattice;
  Quantity quantity = Quantity::barrier;
  /// The scenario's inputs as a JSON object's text ("target", "pursuer", "evader", speeds), as
  /// the --format json documents spell them; compared as text when shards are merged.
  std::string scenario = "{}";
  std::optional<Shard> shard;
  bool operator==(const GridMetadata&) const = default;
};

/// The JSON object, keys in a fixed order: "format": "tptdg-grid", "version": 1, "quantity",
/// "over", "box", "shape", "axes", "order": "C", "scenario", and "shard": {"k", "n", "first",
/// "end"} for a shard. Compact (one line), so the same metadata is the same bytes.
std::string to_json(const GridMetadata& metadata);

/// Parses to_json()'s text; throws tptdg::Error ("`what`: ...") for anything else, including a
/// lattice that validate() refuses or a shard range that is not shard_range()'s.
GridMetadata metadata_from_json(const std::string& text, const std::string& what);

/// The shape of the array a file with `metadata` holds: the lattice's, or (end - first) for a shard.
std::vector<std::uint64_t> array_shape(const GridMetadata& metadata);

}  // namespace tptdg::grid
