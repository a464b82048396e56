#pragma once
/// \file
/// A trajectory kept sparsely, for drawing: a sample is dropped when interpolating linearly in time
/// between the kept samples around it reproduces both players' positions to within a tolerance, so
/// a figure of a 10^6-step game holds only the samples its curves need (docs/math.md,
/// "Simulation"). In the plane and in space (D = 2, 3).

#include <array>
#include <optional>
#include <vector>

#include "tptdg/simulate.hpp"

namespace tptdg {

template <int D>
class ThinnedTrajectoryOf {
 public:
  /// `tolerance` (> 0, length units) bounds each coordinate of either player's position.
  explicit ThinnedTrajectoryOf(double tolerance);

  /// The next sample; times must not decrease.
  void add(const TrajectorySampleOf<D>& sample);

  /// The kept samples: the first, the last, and every sample where the chord from the previous
  /// kept one would pass farther than the tolerance from a dropped one. At every dropped sample's
  /// time, the interpolated positions are within the tolerance of its own, coordinate by
  /// coordinate. O(1) work per sample. Leaves the object empty, ready for another trajectory.
  std::vector<TrajectorySampleOf<D>> take();

 private:
  void reset_slopes();
  void restart_from_pending();
  void narrow(const TrajectorySampleOf<D>& sample);

  double tolerance_;
  std::vector<TrajectorySampleOf<D>> kept_;
  std::optional<TrajectorySampleOf<D>> pending_;  ///< the last sample, kept only if the next needs it
  // Slopes (per unit time, from the last kept sample) that keep every dropped sample in tolerance.
  std::array<double, 2 * D> low_{}, high_{};
};
using ThinnedTrajectory = ThinnedTrajectoryOf<2>;
using ThinnedTrajectory3 = ThinnedTrajectoryOf<3>;
extern template class ThinnedTrajectoryOf<2>;
extern template class ThinnedTrajectoryOf<3>;

}  // namespace tptdg
