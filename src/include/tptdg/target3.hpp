#pragma once
/// \file
/// Targets in space (3-D scenarios): the ball, the rotated ellipsoid and h(x, y, z) <= 0, with
/// exact projection and support (docs/math.md, "The game in R^n").

#include <memory>
#include <string>

#include "tptdg/target_set.hpp"
#include "tptdg/vec2.hpp"

namespace tptdg {

/// The ball |z - center| <= radius; radius > 0 and finite, else tptdg::Error.
std::shared_ptr<const TargetSet<3>> make_sphere_target(const Vec3& center, double radius);

/// The rotation of an ellipsoid from its ZYX Euler angles in degrees: R = Rz(a) Ry(b) Rx(c) for
/// angles (a, b, c); the ellipsoid's own axis k is column k of R. (a, 0, 0) turns it
/// counter-clockwise about z, as a 2-D ellipse's rotation_deg.
Mat3 rotation_from_euler_zyx_deg(const Vec3& angles_deg);

/// The ellipsoid with semi-axes (a, b, c) > 0 along its own axes, turned by
/// rotation_from_euler_zyx_deg(rotation_deg) about `center`; a semi-axis that is not positive
/// and finite throws tptdg::Error.
std::shared_ptr<const TargetSet<3>> make_ellipsoid_target(const Vec3& center, const Vec3& semi_axes,
                                                          const Vec3& rotation_deg);

/// h(x, y, z) given as text (docs/math.md, "Expression targets in space"). Checks that Omega is
/// non-empty and bounded (else throws tptdg::Error), and that it is convex with a smooth surface
/// (else warnings() saying where; a tptdg::Error under options.strict). The projection and the
/// support points are those of the part around the interior point.
std::shared_ptr<const TargetSet<3>> make_expression_target3(const std::string& expression,
                                                            const TargetOptionsOf<3>& options = {});

}  // namespace tptdg
