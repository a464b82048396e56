#pragma once
// What the load-time checks of an expression target say, in the plane and in space: the
// openings of the two kinds of warning a scenario can accept, and what the options do to them.

#include <string>
#include <vector>

#include "tptdg/error.hpp"
#include "tptdg/target_set.hpp"

namespace tptdg {

inline const std::string k_not_convex = "target is not convex: ";
inline const std::string k_not_smooth = "target boundary is not smooth";

/// Moves the warnings of the properties the options acknowledge to `accepted`; then, under
/// `strict`, the first warning left is a tptdg::Error.
template <int D>
void apply_target_options(const TargetOptionsOf<D>& options, std::vector<std::string>& warnings,
                          std::vector<std::string>& accepted) {
  std::vector<std::string> kept;
  for (auto& w : warnings) {
    const bool acknowledged = (options.accept_non_convex && w.rfind(k_not_convex, 0) == 0) ||
                              (options.accept_non_smooth && w.rfind(k_not_smooth, 0) == 0);
    (acknowledged ? accepted : kept).push_back(std::move(w));
  }
  warnings = std::move(kept);
  if (options.strict && !warnings.empty()) {
    throw Error(warnings.front() + " (an error under --strict; drop --strict to solve anyway)");
  }
}

}  // namespace tptdg
