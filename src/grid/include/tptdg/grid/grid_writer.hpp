#pragma once
/// \file
/// Writing a value grid as it is computed: values arrive in flat C order, piece by piece, and go
/// to the file at once (.npy, .h5, .csv: flat memory for any size); a .mat (v5, which MATLAB,
/// Octave and scipy.io.loadmat all read) is assembled in memory and is limited to 2^31 bytes of
/// values, the v5 format's own limit per variable. The same values and metadata give the same
/// bytes, whatever the pieces were.

#include <memory>
#include <span>
#include <string>

#include "tptdg/grid/grid_format.hpp"
#include "tptdg/grid/grid_metadata.hpp"

namespace tptdg::grid {

class GridWriter {
 public:
  virtual ~GridWriter() = default;
  /// The next values, in flat C order of array_shape(metadata).
  virtual void write(std::span<const double> values) = 0;
  /// After the last value: completes the file. Throws render-independent std::runtime_error
  /// for a failed write (a full disk).
  virtual void finish() = 0;
};

/// Creates `path` (any name: the caller may write to a temporary file and rename it) in
/// `format`, for the values of `metadata`'s array. Throws tptdg::Error before writing anything
/// for a grid the format cannot hold (.mat over 2^31 bytes). The .npy's sidecar (to_json) is
/// the caller's to write (npy_sidecar_path).
std::unique_ptr<GridWriter> open_grid_writer(const std::string& path, GridFormat format, const GridMetadata& metadata);

}  // namespace tptdg::grid
