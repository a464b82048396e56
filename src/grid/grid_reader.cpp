#include "tptdg/grid/grid_reader.hpp"

#include <filesystem>
#include <limits>

#include "grid_files.hpp"
#include "tptdg/error.hpp"
#include "tptdg/format.hpp"

namespace tptdg::grid {

namespace detail {

void unreadable(const std::string& path, const std::string& why) {
  throw Error(quote_input(path) + ": " + why);
}

std::uint64_t checked_size(const std::string& path, const std::vector<std::uint64_t>& shape) {
  if (shape.empty() || shape.size() > 8) unreadable(path, "the array has " + std::to_string(shape.size()) + " axes; a grid has 1 to 8");
  std::uint64_t n = 1;
  for (const auto s : shape) {
    if (s == 0) unreadable(path, "the array is empty (an axis of length 0)");
    if (n > (std::uint64_t{1} << 62) / s) unreadable(path, "the array's size overflows; the file is corrupt");
    n *= s;
  }
  return n;
}

std::uint64_t file_size(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) unreadable(path, "no such file (or not a regular file)");
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) unreadable(path, "cannot read its size: " + ec.message());
  return size;
}

GridMetadata checked_metadata(const std::string& path, const std::vector<std::uint64_t>& shape, const std::string& json) {
  GridMetadata m = metadata_from_json(json, quote_input(path) + " metadata");
  if (array_shape(m) != shape) unreadable(path, "the array's shape does not match its metadata's lattice");
  return m;
}

}  // namespace detail

std::uint64_t GridReader::size() const {
  std::uint64_t n = 1;
  for (const auto s : shape_) n *= s;
  return n;
}

std::unique_ptr<GridReader> open_grid_reader(const std::string& path) {
  switch (grid_format_of(path, "grid file", true)) {
    case GridFormat::npy: return detail::open_npy_reader(path);
    case GridFormat::h5: return detail::open_hdf5_reader(path);
    case GridFormat::mat: return detail::open_mat_reader(path);
    case GridFormat::csv: break;
  }
  throw Error("unreachable");
}

GridArray read_grid(const std::string& path) {
  const auto reader = open_grid_reader(path);
  GridArray a;
  a.shape = reader->shape();
  a.values.resize(reader->size());
  reader->read(0, a.values);
  a.metadata = reader->metadata();
  return a;
}

}  // namespace tptdg::grid
