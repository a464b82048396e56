#pragma once
// The target in a 3-D view: its boundary curves as outlines and as a flat filled patch at one
// height (the base of a landscape, t = 0 of a tube).

#include <vector>

#include "tptdg/render/gl_scene.hpp"
#include "tptdg/render/style.hpp"
#include "tptdg/target.hpp"

namespace tptdg::figures {

/// One closed outline per boundary curve at height `z`, in the style's "target" look (width in
/// points, as View3dContent wants); parts hidden behind other geometry show at half opacity.
std::vector<render::GlPolyline> target_outlines(const Target& target, double z,
                                                const render::Style& style);

/// The target filled flat and unlit at height `z` in `color`: each boundary curve fanned from
/// its centroid (the curves are traced along rays from an interior point, so star-shaped).
render::GlMesh target_patch(const Target& target, double z, const render::GlColor& color);

}  // namespace tptdg::figures
