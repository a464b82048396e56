#include "tptdg/grid/grid_format.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "tptdg/error.hpp"
#include "tptdg/format.hpp"

namespace tptdg::grid {

GridFormat grid_format_of(const std::string& path, const std::string& flag, bool readable) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".npy") return GridFormat::npy;
  if (ext == ".h5" || ext == ".hdf5") return GridFormat::h5;
  if (ext == ".mat") return GridFormat::mat;
  if (ext == ".csv" && !readable) return GridFormat::csv;
  throw Error(flag + " " + quote_input(path) + ": unknown grid format; use FILE.npy, FILE.h5, FILE.mat" +
              (readable ? "" : " or FILE.csv"));
}

std::string npy_sidecar_path(const std::string& npy_path) { return npy_path + ".json"; }

}  // namespace tptdg::grid
