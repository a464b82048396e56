#pragma once
// Private: geometry the figure layout and the Cairo canvas must agree on, so a box the layout
// reserves is exactly what the canvas draws.

#include <cmath>

#include "tptdg/render/scene.hpp"

namespace tptdg::render::detail {

/// marker_half_extent() is public (scene.hpp); the shapes' proportions are in scene.cpp.

/// Arrow heads: length `h` along the direction, half-width k_arrow_half_width * h, centred on
/// the anchor point.
inline constexpr double k_arrow_half_width = 0.38;

/// The head length an arrow item draws with.
inline double arrow_head_length(const ArrowShape& arrow, const Look& look) {
  return arrow.head_pt > 0.0 ? arrow.head_pt : look.arrow_size_pt;
}

/// The top-left corner of a w x h box whose `anchor` point sits at `p` (page points, y down).
inline Vec2 anchored_top_left(const Vec2& p, double w, double h, Anchor anchor) {
  switch (anchor) {
    case Anchor::center: return {p.x() - w / 2, p.y() - h / 2};
    case Anchor::north: return {p.x() - w / 2, p.y()};
    case Anchor::south: return {p.x() - w / 2, p.y() - h};
    case Anchor::east: return {p.x() - w, p.y() - h / 2};
    case Anchor::west: return {p.x(), p.y() - h / 2};
    case Anchor::north_east: return {p.x() - w, p.y()};
    case Anchor::north_west: return {p.x(), p.y()};
    case Anchor::south_east: return {p.x() - w, p.y() - h};
    case Anchor::south_west: return {p.x(), p.y() - h};
  }
  return p;
}

}  // namespace tptdg::render::detail
