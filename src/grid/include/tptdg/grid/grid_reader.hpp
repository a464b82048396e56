#pragma once
/// \file
/// Reading value arrays back: ours (tptdg-figure grid) and other tools' (NumPy, h5py, MATLAB,
/// hj_reachability, OptimizedDP, helperOC exports), as float64 in C order (last index fastest),
/// whatever the file's own real or integer type and order.
///
/// .npy: descr '<f8', '>f8', '<f4', '>f4', '|i1', '|u1', '<i2', '<i4', '<i8'; C or Fortran order
///       (fortran_order files are read whole); metadata from PATH.json if that file exists.
/// .h5:  the dataset "values", or the only dataset at the root; metadata from the root
///       attribute "metadata" if present.
/// .mat: v5 or v7.3; the variable "values", or the only numeric variable; MATLAB's column-major
///       order is turned into C order, so a(i, j) in MATLAB is a[i - 1, j - 1] here; metadata from
///       the char variable "metadata" if present.
/// A corrupt, truncated or unsupported file is a one-line tptdg::Error naming the file; sizes are
/// checked against the file's size before anything is allocated.

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "tptdg/grid/grid_metadata.hpp"

namespace tptdg::grid {

/// An open grid file: its array's shape and metadata, its values read in flat C-order pieces.
class GridReader {
 public:
  virtual ~GridReader() = default;
  /// The array's shape, C order (1 to 8 axes).
  const std::vector<std::uint64_t>& shape() const { return shape_; }
  /// The product of shape().
  std::uint64_t size() const;
  /// The file's tptdg metadata, if it has any (checked: its array_shape() is shape()).
  const std::optional<GridMetadata>& metadata() const { return metadata_; }
  /// Reads the values of flat indices [first, first + out.size()) into `out`; throws
  /// tptdg::Error if that is out of range or the file is unreadable there.
  virtual void read(std::uint64_t first, std::span<double> out) = 0;

 protected:
  std::vector<std::uint64_t> shape_;
  std::optional<GridMetadata> metadata_;
};

/// Opens `path` (.npy, .h5/.hdf5, .mat by extension) and checks its header; throws tptdg::Error.
std::unique_ptr<GridReader> open_grid_reader(const std::string& path);

/// A whole array in memory.
struct GridArray {
  std::vector<std::uint64_t> shape;   ///< C order
  std::vector<double> values;         ///< flat, C order
  std::optional<GridMetadata> metadata;
};

/// Reads all of `path` (open_grid_reader, then read).
GridArray read_grid(const std::string& path);

}  // namespace tptdg::grid
