#pragma once
// Which parts of a game figure are drawn (--what).

#include <bitset>
#include <string>

namespace tptdg::figures {

enum class Layer {
  target, barrier, dispersal, apollonius, dominance, trajectories, capture_point, projection, attack_point,
  final_positions, crossing, labels, legend,
  assignment,  ///< team figures: the links from each group's pursuers to its evader
  count
};
using Layers = std::bitset<static_cast<std::size_t>(Layer::count)>;

inline bool has(const Layers& layers, Layer l) { return layers.test(static_cast<std::size_t>(l)); }

/// The layers drawn unless --what says otherwise: every one but `dispersal` (the dispersal curve
/// of a non-convex target, drawn only when asked for, so that the paper's figures stay the paper's).
Layers default_layers();
/// "all" (the default layers), or a comma-separated list of layer names, each optionally prefixed
/// with '-' to remove it from the default ("all,-dominance" or "-dominance"; "all,dispersal" adds
/// the dispersal curve); throws tptdg::Error naming the known names.
Layers parse_layers(const std::string& list);
/// The names, comma-separated, for messages and help.
std::string layer_names();

}  // namespace tptdg::figures
