#include "tptdg/grid/shard_merge.hpp"

#include <optional>

#include "tptdg/error.hpp"
#include "tptdg/format.hpp"
#include "tptdg/grid/compute_grid.hpp"

namespace tptdg::grid {

ShardSet open_shards(const std::vector<std::string>& paths) {
  if (paths.empty()) throw Error("no shard files: merge takes the files of grid --shard K/N");
  std::optional<GridMetadata> whole;
  std::vector<std::unique_ptr<GridReader>> by_index;
  for (const std::string& path : paths) {
    auto reader = open_grid_reader(path);
    if (!reader->metadata() || !reader->metadata()->shard) {
      throw Error(quote_input(path) + " is not a shard (no tptdg shard metadata); merge the files of grid --shard K/N");
    }
    GridMetadata m = *reader->metadata();
    const Shard s = *m.shard;
    m.shard.reset();
    if (!whole) {
      whole = m;
      by_index.resize(static_cast<std::size_t>(s.count));
    } else if (m != *whole || by_index.size() != static_cast<std::size_t>(s.count)) {
      throw Error(quote_input(path) + " is a shard of another grid than " + quote_input(paths.front()) +
                  " (lattice, quantity, scenario or N differ); merge the shards of one run");
    }
    auto& slot = by_index[static_cast<std::size_t>(s.index)];
    if (slot) {
      throw Error(quote_input(path) + ": shard " + std::to_string(s.index + 1) + "/" + std::to_string(s.count) +
                  " is given twice");
    }
    slot = std::move(reader);
  }
  std::string missing;
  for (std::size_t k = 0; k < by_index.size(); ++k) {
    if (!by_index[k]) missing += (missing.empty() ? "" : ", ") + std::to_string(k + 1) + "/" + std::to_string(by_index.size());
  }
  if (!missing.empty()) throw Error("shards missing: " + missing + "; pass every shard of the run");
  return {*whole, std::move(by_index)};
}

void copy_shards(ShardSet& set, GridWriter& writer, const std::function<void(std::uint64_t)>& progress) {
  std::vector<double> piece(static_cast<std::size_t>(std::min(k_grid_piece, set.whole.lattice.node_count())));
  std::uint64_t done = 0;
  for (const auto& shard : set.shards) {
    for (std::uint64_t first = 0; first < shard->size();) {
      const auto n = static_cast<std::size_t>(std::min<std::uint64_t>(shard->size() - first, piece.size()));
      const std::span<double> values(piece.data(), n);
      shard->read(first, values);
      writer.write(values);
      first += n;
      done += n;
      if (progress) progress(done);
    }
  }
}

}  // namespace tptdg::grid
