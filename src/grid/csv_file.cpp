// CSV grid files: a header row (the axis names, then the quantity), then one row per node in
// flat C order: its coordinates and its value, each the shortest text that reads back exactly
// (NaN as "nan"). For spreadsheets and pandas; the metadata is the other formats' business.

#include <array>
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
    // Each node's text once: a row is then its axes' texts and the value's.
    for (std::size_t a = 0; a < lattice_.shape.size(); ++a) {
      std::vector<std::string> texts;
      for (const double x : lattice_.axis_nodes(a)) texts.push_back(format_shortest(x) + ",");
      nodes_.push_back(std::move(texts));
    }
  }

  void write(std::span<const double> values) override {
    const std::size_t rank = lattice_.shape.size();
    std::array<std::uint64_t, 4> index{};
    std::string rows;
    for (const double v : values) {
      std::uint64_t rest = next_++;
      for (std::size_t a = rank; a-- > 0;) {
        index[a] = rest % lattice_.shape[a];
        rest /= lattice_.shape[a];
      }
      for (std::size_t a = 0; a < rank; ++a) rows += nodes_[a][index[a]];
      rows += format_shortest(v);
      rows += '\n';
    }
    out_ << rows;
  }

  void finish() override { close_written(out_, path_); }

 private:
  std::string path_;
  std::ofstream out_;
  Lattice lattice_;
  std::vector<std::vector<std::string>> nodes_;
  std::uint64_t next_;
};

}  // namespace

std::unique_ptr<GridWriter> open_csv_writer(const std::string& path, const GridMetadata& metadata) {
  return std::make_unique<CsvWriter>(path, metadata);
}

}  // namespace tptdg::grid::detail
