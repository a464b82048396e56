#include "tptdg/thinned_trajectory.hpp"

#include <cmath>
#include <limits>
#include <utility>

#include "tptdg/error.hpp"
#include "tptdg/format.hpp"

namespace tptdg {
namespace {

// Both players' coordinates, the pursuer's first.
template <int D>
std::array<double, 2 * D> coordinates(const TrajectorySampleOf<D>& s) {
  std::array<double, 2 * D> c;
  for (int k = 0; k < D; ++k) {
    c[static_cast<std::size_t>(k)] = s.state.pursuer[k];
    c[static_cast<std::size_t>(D + k)] = s.state.evader[k];
  }
  return c;
}

}  // namespace

template <int D>
ThinnedTrajectoryOf<D>::ThinnedTrajectoryOf(double tolerance) : tolerance_(tolerance) {
  if (!(std::isfinite(tolerance) && tolerance > 0.0)) {
    throw Error("ThinnedTrajectory: the tolerance must be a positive length, got " + format_number(tolerance));
  }
  reset_slopes();
}

template <int D>
void ThinnedTrajectoryOf<D>::reset_slopes() {
  low_.fill(-std::numeric_limits<double>::infinity());
  high_.fill(std::numeric_limits<double>::infinity());
}

template <int D>
void ThinnedTrajectoryOf<D>::restart_from_pending() {
  kept_.push_back(*pending_);
  pending_.reset();
  reset_slopes();
}

// The slopes from the last kept sample that pass within the tolerance of `sample`.
template <int D>
void ThinnedTrajectoryOf<D>::narrow(const TrajectorySampleOf<D>& sample) {
  const TrajectorySampleOf<D>& anchor = kept_.back();
  const double span = sample.t - anchor.t;
  const auto a = coordinates(anchor), q = coordinates(sample);
  for (std::size_t i = 0; i < 2 * D; ++i) {
    low_[i] = std::max(low_[i], (q[i] - tolerance_ - a[i]) / span);
    high_[i] = std::min(high_[i], (q[i] + tolerance_ - a[i]) / span);
  }
}

template <int D>
void ThinnedTrajectoryOf<D>::add(const TrajectorySampleOf<D>& sample) {
  if (kept_.empty()) {
    kept_.push_back(sample);
    return;
  }
  if (pending_) {
    // Dropping the pending sample makes the chord from the anchor to this one: it must pass every
    // dropped sample, the pending one included, within tolerance, so its slope must lie in every
    // interval they allow. If it does not, the pending sample is kept and becomes the anchor.
    const TrajectorySampleOf<D>& anchor = kept_.back();
    const double span = sample.t - anchor.t;
    bool fits = span > 0.0;  // a repeated time (an event at a step's start) ends the chord
    if (fits) {
      narrow(*pending_);
      const auto a = coordinates(anchor), q = coordinates(sample);
      for (std::size_t i = 0; i < 2 * D; ++i) {
        const double slope = (q[i] - a[i]) / span;
        fits = fits && slope >= low_[i] && slope <= high_[i];
      }
    }
    if (!fits) restart_from_pending();
  }
  if (sample.t > kept_.back().t) {
    pending_ = sample;
  } else {
    kept_.push_back(sample);  // the same time twice: both kept, the chord starts afresh
  }
}

template <int D>
std::vector<TrajectorySampleOf<D>> ThinnedTrajectoryOf<D>::take() {
  if (pending_) kept_.push_back(*pending_);
  pending_.reset();
  reset_slopes();
  return std::exchange(kept_, {});
}

template class ThinnedTrajectoryOf<2>;
template class ThinnedTrajectoryOf<3>;

}  // namespace tptdg
