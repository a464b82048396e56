#pragma once
/// \file
/// The orbit camera of the 3-D canvas and the view it gives for one image size: world to pixel
/// projection, the same one the canvas renders with, so 2-D labels can be placed on the image.

#include <Eigen/Core>
#include <optional>

#include "tptdg/render/gl_scene.hpp"

namespace tptdg::render {

/// Perspective (a camera at a finite distance) or orthographic (parallel) projection.
enum class GlProjection { perspective, orthographic };

/// How the framing box is fitted into the image.
enum class GlFit {
  /// The box's eight projected corners fill the fit rectangle (up to the margin) at this angle.
  tight,
  /// The box's bounding sphere fills it: the same scale at every angle, for turning animations.
  sphere,
};

/// A rectangle in image pixels, x right, y down from the top-left corner.
struct GlRect {
  double x = 0.0;
  double y = 0.0;
  double width = 0.0;
  double height = 0.0;
};

/// An orbit camera looking at the centre of the framing box (GlCamera::bounds or the scene's
/// bounds), z up. Azimuth and elevation follow matplotlib's view_init: the camera sits in direction
/// (cos e cos a, cos e sin a, sin e) from the centre; azimuth -90, elevation 90 looks straight down
/// with x to the right and y up the image.
struct GlCamera {
  /// Degrees, counter-clockwise from +x about +z; any value.
  double azimuth_deg = -60.0;
  /// Degrees above the x-y plane; any value (90: from above, -90: from below).
  double elevation_deg = 30.0;
  GlProjection projection = GlProjection::perspective;
  /// Perspective strength as the full angle in degrees the box's bounding sphere subtends, in
  /// (0, 120); smaller looks flatter. The image is fitted to the box whatever this is.
  double fov_deg = 30.0;
  /// If set, each axis is scaled so the framing box's extents are proportional to it (like
  /// matplotlib's set_box_aspect, e.g. (1, 1, 0.6)); all components > 0. Axes where the box is
  /// flat keep the scale of the others.
  std::optional<Vec3> box_aspect;
  /// Without box_aspect: x and y keep their data ratio and z is multiplied by this (> 0).
  double z_scale = 1.0;
  /// The box to centre on and fit; unset: scene_bounds(scene). Fix it across animation frames so
  /// the framing does not move.
  std::optional<GlBox> bounds;
  GlFit fit = GlFit::tight;
  /// The part of the image to fit the box into; unset: the whole image.
  std::optional<GlRect> fit_rect;
  /// Space kept free inside the fit rectangle on every side, pixels (>= 0).
  double margin_px = 8.0;
  /// Extra magnification after fitting (> 0; 1 = fitted exactly).
  double zoom = 1.0;
};

/// A world point projected into the image: pixel coordinates (x right, y down from the top-left
/// corner; pixel (i, j) covers [i, i+1) x [j, j+1)) and window depth in [0, 1] (0 nearest).
struct GlProjected {
  double x = 0.0;
  double y = 0.0;
  double depth = 0.0;
  /// false if the point is behind the camera (then x, y are meaningless).
  bool in_front = true;
};

/// The framing of one scene by one camera at one image size; the canvas renders with exactly
/// these matrices. Cheap to copy.
class GlView {
 public:
  /// Image size in pixels.
  int width() const { return width_; }
  int height() const { return height_; }
  /// Projects a world point into the image (see GlProjected).
  GlProjected project(const Vec3& world) const;
  /// World to model space: m = scale * (world - centre); the GPU gets model coordinates.
  const Vec3& centre() const { return centre_; }
  const Vec3& scale() const { return scale_; }
  /// Model space to eye space (camera at the origin looking down -z, y up).
  const Eigen::Matrix4d& view_matrix() const { return view_; }
  /// Eye space to clip space, fitting included.
  const Eigen::Matrix4d& projection_matrix() const { return projection_; }
  /// Unit vector in world directions from the centre toward the camera.
  const Vec3& eye_direction() const { return eye_direction_; }
  /// Camera position in world coordinates (for orthographic views, a point far along
  /// eye_direction()).
  const Vec3& eye_position() const { return eye_position_; }
  bool orthographic() const { return orthographic_; }

 private:
  friend GlView make_view(const GlBox&, const GlBox&, const GlCamera&, int, int);
  int width_ = 0;
  int height_ = 0;
  Vec3 centre_ = Vec3::Zero();
  Vec3 scale_ = Vec3::Ones();
  Eigen::Matrix4d view_ = Eigen::Matrix4d::Identity();
  Eigen::Matrix4d projection_ = Eigen::Matrix4d::Identity();
  Vec3 eye_direction_ = Vec3::UnitZ();
  Vec3 eye_position_ = Vec3::UnitZ();
  bool orthographic_ = false;
};

/// Frames `scene` with `camera` in a width x height image. Throws tptdg::Error for a bad size
/// (check_image_size), an empty scene or an out-of-range camera field (named in the message).
GlView make_view(const GlScene& scene, const GlCamera& camera, int width, int height);

/// The same, for a scene whose bounds are `content` (clipping planes are set to keep all of it);
/// `frame` is the box to centre and fit (camera.bounds is ignored).
GlView make_view(const GlBox& content, const GlBox& frame, const GlCamera& camera, int width,
                 int height);

}  // namespace tptdg::render
