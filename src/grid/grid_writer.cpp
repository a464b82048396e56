#include "tptdg/grid/grid_writer.hpp"

#include <stdexcept>

#include "grid_files.hpp"

namespace tptdg::grid {

void detail::close_written(std::ofstream& out, const std::string& path) {
  out.flush();
  out.close();
  if (out.fail()) throw std::runtime_error("writing " + path + " failed (is the disk full?)");
}

std::unique_ptr<GridWriter> open_grid_writer(const std::string& path, GridFormat format, const GridMetadata& metadata) {
  switch (format) {
    case GridFormat::npy: return detail::open_npy_writer(path, metadata);
    case GridFormat::h5: return detail::open_hdf5_writer(path, metadata);
    case GridFormat::mat: return detail::open_mat_writer(path, metadata);
    case GridFormat::csv: return detail::open_csv_writer(path, metadata);
  }
  return nullptr;
}

}  // namespace tptdg::grid
