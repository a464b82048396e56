#include "tptdg/grid/grid_metadata.hpp"

#include <nlohmann/json.hpp>

#include "tptdg/error.hpp"

namespace tptdg::grid {
namespace {

using Json = nlohmann::ordered_json;

[[noreturn]] void bad(const std::string& what, const std::string& why) {
  throw Error(what + ": " + why + "; it is not a tptdg grid's metadata (write it with tptdg-figure grid)");
}

}  // namespace

std::string to_json(const GridMetadata& m) {
  Json j;
  j["format"] = "tptdg-grid";
  j["version"] = 1;
  j["quantity"] = to_string(m.quantity);
  j["over"] = to_string(m.lattice.over);
  j["box"] = m.lattice.box;
  j["shape"] = m.lattice.shape;
  j["axes"] = m.lattice.axis_names();
  j["order"] = "C";
  j["scenario"] = Json::parse(m.scenario);
  if (m.shard) {
    j["shard"] = {{"k", m.shard->index + 1}, {"n", m.shard->count}, {"first", m.shard->first}, {"end", m.shard->end}};
  }
  return j.dump();
}

GridMetadata metadata_from_json(const std::string& text, const std::string& what) {
  const Json j = Json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) bad(what, "not a JSON object");
  GridMetadata m;
  try {
    if (j.at("format") != "tptdg-grid" || j.at("version") != 1) bad(what, "not format tptdg-grid version 1");
    m.quantity = parse_quantity(j.at("quantity").get<std::string>());
    m.lattice.over = parse_over(j.at("over").get<std::string>());
    m.lattice.box = j.at("box").get<Box>();
    m.lattice.shape = j.at("shape").get<std::vector<std::uint64_t>>();
    if (!j.at("scenario").is_object()) bad(what, "\"scenario\" is not an object");
    m.scenario = j.at("scenario").dump();
    validate(m.lattice);
    if (j.contains("shard")) {
      const Json& s = j.at("shard");
      const int k = s.at("k").get<int>();
      const int n = s.at("n").get<int>();
      if (!(n >= 1 && n <= 1000 && k >= 1 && k <= n)) bad(what, "shard K/N out of range");
      Shard shard{k - 1, n, s.at("first").get<std::uint64_t>(), s.at("end").get<std::uint64_t>()};
      if (std::pair{shard.first, shard.end} != shard_range(m.lattice.node_count(), k - 1, n)) {
        bad(what, "the shard's node range is not that of shard " + std::to_string(k) + "/" + std::to_string(n));
      }
      m.shard = shard;
    }
  } catch (const Error& e) {
    if (std::string(e.what()).rfind(what, 0) == 0) throw;
    bad(what, e.what());
  } catch (const nlohmann::json::exception&) {
    bad(what, "a key is missing or has the wrong type");
  }
  return m;
}

std::vector<std::uint64_t> array_shape(const GridMetadata& m) {
  if (m.shard) return {m.shard->end - m.shard->first};
  return m.lattice.shape;
}

}  // namespace tptdg::grid
