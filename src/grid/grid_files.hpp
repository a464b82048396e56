#pragma once
// The readers and writers of each format, behind open_grid_reader and open_grid_writer.

#include <cstdint>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "tptdg/grid/grid_reader.hpp"
#include "tptdg/grid/grid_writer.hpp"

namespace tptdg::grid::detail {

std::unique_ptr<GridReader> open_npy_reader(const std::string& path);
std::unique_ptr<GridReader> open_hdf5_reader(const std::string& path);
std::unique_ptr<GridReader> open_mat_reader(const std::string& path);

std::unique_ptr<GridWriter> open_npy_writer(const std::string& path, const GridMetadata& metadata);
std::unique_ptr<GridWriter> open_hdf5_writer(const std::string& path, const GridMetadata& metadata);
std::unique_ptr<GridWriter> open_mat_writer(const std::string& path, const GridMetadata& metadata);
std::unique_ptr<GridWriter> open_csv_writer(const std::string& path, const GridMetadata& metadata);

/// Flushes and closes a writer's stream; throws std::runtime_error if anything written was lost.
void close_written(std::ofstream& out, const std::string& path);

/// "FILE: WHY; FIX" for a file that cannot be read as a grid.
[[noreturn]] void unreadable(const std::string& path, const std::string& why);

/// The product of `shape`, or an error (`path`) if it overflows 2^62 or an axis is empty.
std::uint64_t checked_size(const std::string& path, const std::vector<std::uint64_t>& shape);

/// The size of the file at `path` in bytes (an error if it is not a regular file).
std::uint64_t file_size(const std::string& path);

/// A compressed variable (HDF5, MAT) holds at most this many bytes per byte of file (zlib's
/// ratio is at most about 1032:1): what a header may declare before anything is allocated.
inline constexpr std::uint64_t k_max_compression = 1100;

/// The metadata in `json`, found in `path`, checked against the file's array `shape`.
GridMetadata checked_metadata(const std::string& path, const std::vector<std::uint64_t>& shape, const std::string& json);


}  // namespace tptdg::grid::detail
