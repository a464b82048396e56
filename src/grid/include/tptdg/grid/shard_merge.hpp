#pragma once
/// \file
/// Joining the shards of a grid (tptdg-figure grid --shard K/N) into the whole grid's file.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "tptdg/grid/grid_reader.hpp"
#include "tptdg/grid/grid_writer.hpp"

namespace tptdg::grid {

/// The shards of one run, open, in the order of K.
struct ShardSet {
  GridMetadata whole;  ///< the run's metadata without the shard: the merged file's
  std::vector<std::unique_ptr<GridReader>> shards;
};

/// Opens `paths` (any order, .npy, .h5, .mat) and checks that they are the shards of one run:
/// each has shard metadata, all have the same lattice, quantity, scenario and N, and every K of
/// 1..N is there once. Throws tptdg::Error naming the offending file (or the missing K/N).
ShardSet open_shards(const std::vector<std::string>& paths);

/// Writes the values of `set`'s shards, in order, to `writer` (which then holds the whole grid;
/// finishing it is the caller's), reading in pieces of k_grid_piece; `progress` (if set) gets
/// the number of values written after each piece.
void copy_shards(ShardSet& set, GridWriter& writer, const std::function<void(std::uint64_t)>& progress = {});

}  // namespace tptdg::grid
