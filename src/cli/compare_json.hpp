#pragma once
// The results of `compare --format json` (also the dict of the Python package's tptdg.compare).

#include "json_output.hpp"
#include "tptdg/grid/compare.hpp"

namespace tptdg::cli {

/// "lattice" {over, box, shape, axes, nodes}, "sign", "wrong_share", "wrong_nodes" (the count),
/// "first_wrong_nodes" [{index, state, value, barrier, cells_from_barrier}], "max_cells_from_barrier",
/// "cells_from_barrier_histogram" [{from, to, count}], "zero_level_error" ({samples,
/// max_distance, mean_distance, max_cells, mean_cells} or null) and "zero_level_note".
Json compare_json(const grid::Comparison& comparison, const grid::Lattice& lattice, grid::Sign sign);

}  // namespace tptdg::cli
