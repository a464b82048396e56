#pragma once
/// \file
/// A trajectory kept sparsely, for drawing: a sample is dropped when interpolating linearly in time
/// between the kept samples around it reproduces both players' positions to within a tolerance, so
/// a figure of a 10^6-step game holds only the samples its curves need (docs/math.md,
/// "Simulation").

#include <array>
#include <optional>
#include <vector>

#include "tptdg/simulate.hpp"

namespace tptdg {

class ThinnedTrajectory {
 public:
  /// `tolerance` (> 0, length units) bounds each coordinate of either player's position.
  explicit ThinnedTrajectory(double tolerance);

  /// The next sample; times must not decrease.
  void add(const TrajectorySample& sample);

  /// The kept samples: the first, the last, and every sample where the chord from the previous
  /// kept one would pass farther than the tolerance from a dropped one. At every dropped sample's
  /// time, the interpolated positions are within the tolerance of its own, coordinate by
  /// coordinate. O(1) work per sample. Leaves the object empty, ready for another trajectory.
  std::vector<TrajectorySample> take();

 private:
  void reset_slopes();
  void restart_from_pending();
  void narrow(const TrajectorySample& sample);

  double tolerance_;
  std::vector<TrajectorySample> kept_;
  std::optional<TrajectorySample> pending_;  ///< the last sample, kept only if the next needs it
  // Slopes (per unit time, from the last kept sample) that keep every dropped sample in tolerance.
  std::array<double, 4> low_{}, high_{};
};

}  // namespace tptdg
