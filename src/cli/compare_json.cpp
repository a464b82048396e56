#include "compare_json.hpp"

namespace tptdg::cli {

Json compare_json(const grid::Comparison& c, const grid::Lattice& l, grid::Sign sign) {
  Json j;
  j["lattice"] = {{"over", grid::to_string(l.over)}, {"box", l.box}, {"shape", l.shape}, {"axes", l.axis_names()},
                  {"nodes", c.nodes}};
  j["sign"] = grid::to_string(sign);
  j["wrong_share"] = c.wrong_share;
  j["wrong_nodes"] = c.wrong;
  j["first_wrong_nodes"] = Json::array();
  for (const auto& w : c.first_wrong) {
    j["first_wrong_nodes"].push_back({{"index", w.index}, {"state", w.coordinates}, {"value", w.value},
                                      {"barrier", w.barrier}, {"cells_from_barrier", w.cells_from_barrier}});
  }
  j["max_cells_from_barrier"] = c.max_cells_from_barrier;
  j["cells_from_barrier_histogram"] = Json::array();
  for (const auto& b : c.histogram) j["cells_from_barrier_histogram"].push_back({{"from", b.from}, {"to", b.to}, {"count", b.count}});
  if (c.zero_level) {
    const auto& z = *c.zero_level;
    j["zero_level_error"] = {{"samples", z.samples}, {"max_distance", z.max_distance}, {"mean_distance", z.mean_distance},
                             {"max_cells", z.max_cells}, {"mean_cells", z.mean_cells}};
  } else {
    j["zero_level_error"] = nullptr;
  }
  j["zero_level_note"] = c.zero_level_note;
  return j;
}

}  // namespace tptdg::cli
