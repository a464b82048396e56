#include "layers.hpp"

#include <array>
#include <sstream>
#include <vector>

#include "tptdg/error.hpp"
#include "tptdg/format.hpp"

namespace tptdg::figures {
namespace {

constexpr std::array<const char*, static_cast<std::size_t>(Layer::count)> k_names = {
    "target", "barrier", "dispersal", "apollonius", "dominance", "trajectories", "capture-point", "projection",
    "attack-point", "final-positions", "crossing", "labels", "legend", "assignment"};

}  // namespace

Layers default_layers() { return Layers().set().reset(static_cast<std::size_t>(Layer::dispersal)); }

std::string layer_names() {
  std::string out;
  for (const char* n : k_names) out += (out.empty() ? "" : ", ") + std::string(n);
  return out;
}

Layers parse_layers(const std::string& list) {
  Layers out;
  std::stringstream in(list);
  bool only_removals = true;
  std::string item;
  std::vector<std::pair<bool, std::size_t>> changes;
  while (std::getline(in, item, ',')) {
    const bool remove = !item.empty() && item.front() == '-';
    const std::string name = remove ? item.substr(1) : item;
    if (name == "all" && !remove) {
      out = default_layers();
      only_removals = false;
      continue;
    }
    std::size_t index = k_names.size();
    for (std::size_t i = 0; i < k_names.size(); ++i) {
      if (name == k_names[i]) index = i;
    }
    if (index == k_names.size()) {
      throw Error("unknown figure layer " + quote_input(name) + " in " + quote_input(list) + "; use all or " + layer_names() +
                  " (a leading '-' removes one)");
    }
    only_removals &= remove;
    changes.emplace_back(remove, index);
  }
  if (changes.empty() && out.none()) throw Error("empty list of figure layers; use all or " + layer_names());
  if (only_removals) out = default_layers();
  for (const auto& [remove, index] : changes) out.set(index, !remove);
  return out;
}

}  // namespace tptdg::figures
