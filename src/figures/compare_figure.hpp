#pragma once
// The figure of `compare`: where another tool's value array names the wrong winner, as markers
// over the exact barrier curve and the target, on the evader's plane with the pursuer fixed.

#include <string>
#include <vector>

#include "tptdg/barrier_curve.hpp"
#include "tptdg/render/figure.hpp"
#include "tptdg/render/style.hpp"
#include "tptdg/target.hpp"

namespace tptdg::figures {

struct CompareFigureData {
  const Target& target;
  Vec2 pursuer = Vec2::Zero();
  BarrierCurve barrier;  ///< exact, for `pursuer`
  render::Rect box;      ///< the lattice's box: the bounds shown
  std::vector<Vec2> wrongly_pursuer;  ///< evader nodes the values give the pursuer, which the evader wins
  std::vector<Vec2> wrongly_evader;   ///< and the other way round
  std::string caption;   ///< markup
};

/// One panel over `box`: target, exact barrier, the pursuer, and the wrong nodes as crosses in
/// the colours of the winner the values wrongly name (capture_point: pursuer, attack_point:
/// evader); a legend and `caption`.
render::Figure compare_figure(const CompareFigureData& data, const render::Style& style);

}  // namespace tptdg::figures
