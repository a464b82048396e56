// CSV grid files: a header row (the axis names, then the quantity), then one row per node in
// flat C order: its coordinates and its value, each the shortest text that reads back exactly
// (NaN as "nan"). For spreadsheets and pandas; the metadata is the other formats' business.

#include <fstream>

#include "grid_files.hpp"
#include "tptdg/format.hpp"

namespace tptdg::grid::detail {
namespace {

class CsvWriter final : public GridWriter {
 public:
  CsvWriter(const std::string& path, const GridMetadata& m)
      : path_(path), out_(path, std::ios::binary | std::ios::trunc), lattice_(m.lattice),
        next_(m.shard ? m.shard->first : 0) {
    if (!out_) throw std::runtime_error("cannot create " + path);
    for (const auto& name : lattice_.axis_names()) out_ << name << ",";
    out_ << to_string(m.quantity) << "\n";
    for (std::size_t a = 0; a < lattice_.shape.size(); ++a) nodes_.push_back(lattice_.axis_nodes(a));
  }

  void write(std::span<const double> values) override {
    std::string line;
    for (const double v : values) {
      line.clear();
      std::uint64_t rest = next_++;
      std::string coordinates;
      for (std::size_t a = lattice_.shape.size(); a-- > 0;) {
        coordinates.insert(0, format_shortest(nodes_[a][rest % lattice_.shape[a]]) + ",");
        rest /= lattice_.shape[a];
      }
      line = coordinates + format_shortest(v) + "\n";
      out_ << line;
    }
  }

  void finish() override {
    out_.flush();
    out_.close();
    if (out_.fail()) throw std::runtime_error("writing " + path_ + " failed (is the disk full?)");
  }

 private:
  std::string path_;
  std::ofstream out_;
  Lattice lattice_;
  std::vector<std::vector<double>> nodes_;
  std::uint64_t next_;
};

}  // namespace

std::unique_ptr<GridWriter> open_csv_writer(const std::string& path, const GridMetadata& metadata) {
  return std::make_unique<CsvWriter>(path, metadata);
}

}  // namespace tptdg::grid::detail
