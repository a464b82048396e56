#pragma once
/// \file
/// The target set Omega = { z : h(z) <= 0 }: h with derivatives, the nearest-point projection,
/// the boundary as closed curves, an interior point, and what the load-time checks found.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tptdg/boundary.hpp"
#include "tptdg/target_set.hpp"

namespace tptdg {

/// How an expression target h(x, y) is loaded.
using TargetOptions = TargetOptionsOf<2>;

/// A compact target set. Built once (with its checks), then immutable and safe to share between
/// threads. Lengths are in scenario units.
class Target : public TargetSet<2> {
 public:
  ~Target() override;

  /// The global nearest point, by a search of the boundary curves unless a subclass has a
  /// closed form.
  Projection project(const Vec2& c) const override;
  /// Every nearest point of Omega to c: those within `tolerance` of dist(c, Omega), found by the
  /// global boundary search (several where c lies where the projection is not unique: a
  /// dispersal point; one for a convex target, which has a unique projection).
  std::vector<Vec2> nearest_points(const Vec2& c, double tolerance) const;
  /// The support point in the unit direction n (docs/math.md, "Equal speeds"): closed forms for
  /// the circle, the ellipse and the polygon, a search along the boundary otherwise (global over
  /// every part).
  Support support(const Vec2& n) const override;

  /// The boundary: one closed curve per connected part of Omega, the main part first.
  const std::vector<std::unique_ptr<BoundaryCurve>>& boundary() const { return boundary_; }
  /// Smallest axis-aligned box holding the boundary samples: {min, max}.
  const std::pair<Vec2, Vec2>& bounding_box() const { return box_; }

 protected:
  /// Subclasses fill the boundary and the interior point, then call finish_construction().
  void finish_construction();

  std::vector<std::unique_ptr<BoundaryCurve>> boundary_;

 private:
  std::pair<Vec2, Vec2> box_;
};

/// h(x, y) given as text. Checks that Omega is non-empty and bounded (else throws tptdg::Error),
/// and that it is convex with a smooth boundary (else warnings(); a tptdg::Error under strict).
std::shared_ptr<const Target> make_expression_target(const std::string& expression,
                                                     const TargetOptions& options = {});
/// The disk |z - center| <= radius; radius > 0, else tptdg::Error.
std::shared_ptr<const Target> make_circle_target(const Vec2& center, double radius);
/// The ellipse with semi-axes (a, b) > 0 along its own axes, rotated counter-clockwise by
/// `rotation_deg` degrees about `center`.
std::shared_ptr<const Target> make_ellipse_target(const Vec2& center, const Vec2& semi_axes,
                                                  double rotation_deg);
/// The convex polygon with these vertices, in either orientation. Fewer than three, a repeated
/// vertex, a vertex on its neighbours' line, a reflex vertex or crossing edges throw tptdg::Error.
/// h is the largest signed distance to the edge lines; the projection is exact (nearest edge
/// point), and each vertex is a corner with the cone of its edges' normals.
std::shared_ptr<const Target> make_polygon_target(const std::vector<Vec2>& vertices);

}  // namespace tptdg
