#pragma once
/// \file
/// Polylines thinned for drawing: the PGF canvas writes fewer points, animation frames stroke
/// fewer.

#include <vector>

#include "tptdg/render/scene.hpp"

namespace tptdg::render {

/// The points of `points` to keep so that every point lies within `tolerance` of the polyline
/// through the kept ones (Ramer-Douglas-Peucker, distances to segments); the first and last
/// points are always kept.
std::vector<Vec2> thin_polyline(const std::vector<Vec2>& points, double tolerance);

}  // namespace tptdg::render
