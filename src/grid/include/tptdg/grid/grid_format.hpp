#pragma once
/// \file
/// The file formats of value grids, chosen by the file's extension.

#include <string>

namespace tptdg::grid {

/// .npy: NumPy's own format ('<f8', C order), the metadata in the sidecar FILE.npy.json.
/// .h5:  HDF5: the array as dataset "values", the axes as datasets, the metadata as attributes.
/// .mat: MATLAB v5 (matio): variables "values" (indexed as the array), the axes and "metadata".
/// .csv: one row per node: its coordinates, then the value (written only, never read).
enum class GridFormat { npy, h5, mat, csv };

/// The format of `path` by its extension (case-insensitive; .hdf5 is .h5); throws tptdg::Error
/// naming `flag` otherwise. `readable` formats exclude .csv.
GridFormat grid_format_of(const std::string& path, const std::string& flag, bool readable = false);

/// The sidecar of a .npy file that holds its metadata: PATH.json.
std::string npy_sidecar_path(const std::string& npy_path);

}  // namespace tptdg::grid
