#include "tptdg/render/gl_camera.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include "tptdg/error.hpp"
#include "tptdg/render/image.hpp"

namespace tptdg::render {
namespace {

constexpr double k_degree = std::numbers::pi / 180.0;
// Clipping planes sit this much beyond the content's bounding sphere, so tick marks and
// markers a little outside the box are not cut.
constexpr double k_clip_pad = 1.25;

[[noreturn]] void bad_camera(const std::string& field, const std::string& fix) {
  throw Error("gl camera: " + field + " " + fix);
}

bool finite_box(const GlBox& b) {
  return b.min.allFinite() && b.max.allFinite() && (b.min.array() <= b.max.array()).all();
}

void validate_camera(const GlCamera& c) {
  if (!std::isfinite(c.azimuth_deg)) bad_camera("azimuth_deg", "must be finite");
  if (!std::isfinite(c.elevation_deg)) bad_camera("elevation_deg", "must be finite");
  if (!(c.fov_deg > 0.0 && c.fov_deg < 120.0)) {
    bad_camera("fov_deg", "must be in (0, 120) degrees; use 20 to 45 for a natural look");
  }
  if (!(std::isfinite(c.z_scale) && c.z_scale > 0.0)) bad_camera("z_scale", "must be > 0");
  if (c.box_aspect &&
      !(c.box_aspect->allFinite() && (c.box_aspect->array() > 0.0).all())) {
    bad_camera("box_aspect", "components must be finite and > 0, e.g. (1, 1, 0.6)");
  }
  if (c.bounds && !finite_box(*c.bounds)) {
    bad_camera("bounds", "must be finite with min <= max on every axis");
  }
  if (!(std::isfinite(c.margin_px) && c.margin_px >= 0.0)) bad_camera("margin_px", "must be >= 0");
  if (!(std::isfinite(c.zoom) && c.zoom > 0.0)) bad_camera("zoom", "must be > 0");
  if (c.fit_rect) {
    const GlRect& r = *c.fit_rect;
    if (!(std::isfinite(r.x) && std::isfinite(r.y) && std::isfinite(r.width) &&
          std::isfinite(r.height) && r.width > 0.0 && r.height > 0.0)) {
      bad_camera("fit_rect", "must be finite with width and height > 0 pixels");
    }
  }
}

std::array<Vec3, 8> corners(const Vec3& half) {
  std::array<Vec3, 8> out;
  for (int k = 0; k < 8; ++k) {
    out[static_cast<std::size_t>(k)] = Vec3((k & 1) ? half.x() : -half.x(),
                                            (k & 2) ? half.y() : -half.y(),
                                            (k & 4) ? half.z() : -half.z());
  }
  return out;
}

Vec3 axis_scale(const GlCamera& camera, const Vec3& extent) {
  Vec3 s(1.0, 1.0, camera.z_scale);
  if (camera.box_aspect) {
    double sum = 0.0;
    int count = 0;
    for (int i = 0; i < 3; ++i) {
      if (extent[i] > 0.0) {
        s[i] = (*camera.box_aspect)[i] / extent[i];
        sum += s[i];
        ++count;
      }
    }
    // A flat axis has no extent to scale; give it the others' mean so markers off it still show.
    for (int i = 0; i < 3; ++i) {
      if (!(extent[i] > 0.0)) s[i] = count > 0 ? sum / count : 1.0;
    }
  }
  const double largest = s.cwiseProduct(extent).maxCoeff();
  // Normalise so the framing box is about unit size in model space: floats keep full precision.
  return largest > 0.0 ? Vec3(s / largest) : s;
}

}  // namespace

GlProjected GlView::project(const Vec3& world) const {
  const Vec3 m = scale_.cwiseProduct(world - centre_);
  const Eigen::Vector4d clip = projection_ * (view_ * Eigen::Vector4d(m.x(), m.y(), m.z(), 1.0));
  GlProjected out;
  out.in_front = clip.w() > 0.0;
  const double w = clip.w() != 0.0 ? clip.w() : 1e-300;
  out.x = (clip.x() / w + 1.0) * 0.5 * width_;
  out.y = (1.0 - clip.y() / w) * 0.5 * height_;
  out.depth = (clip.z() / w + 1.0) * 0.5;
  return out;
}

GlView make_view(const GlScene& scene, const GlCamera& camera, int width, int height) {
  validate_camera(camera);
  GlBox content;
  bool has_content = false;
  for (const auto& mesh : scene.meshes) has_content = has_content || !mesh.positions.empty();
  for (const auto& line : scene.lines) has_content = has_content || !line.points.empty();
  for (const auto& m : scene.markers) has_content = has_content || !m.points.empty();
  if (has_content || !camera.bounds) {
    content = scene_bounds(scene);
    if (camera.bounds) {
      content.min = content.min.cwiseMin(camera.bounds->min);
      content.max = content.max.cwiseMax(camera.bounds->max);
    }
  } else {
    content = *camera.bounds;
  }
  return make_view(content, camera.bounds ? *camera.bounds : content, camera, width, height);
}

GlView make_view(const GlBox& content, const GlBox& frame, const GlCamera& camera, int width,
                 int height) {
  check_image_size(width, height, "gl view");
  validate_camera(camera);
  if (!finite_box(content)) bad_camera("content box", "must be finite with min <= max");
  if (!finite_box(frame)) bad_camera("bounds", "must be finite with min <= max on every axis");

  GlView view;
  view.width_ = width;
  view.height_ = height;
  view.orthographic_ = camera.projection == GlProjection::orthographic;
  view.centre_ = 0.5 * (frame.min + frame.max);
  const Vec3 extent = frame.max - frame.min;
  view.scale_ = axis_scale(camera, extent);
  const Vec3 half = 0.5 * view.scale_.cwiseProduct(extent);
  double r_frame = half.norm();
  if (!(r_frame > 0.0)) r_frame = 0.5;  // a single point: frame a unit-size neighbourhood
  double r_all = r_frame;
  for (const Vec3& c : corners(Vec3::Ones())) {
    const Vec3 corner((c.x() < 0 ? content.min : content.max).x(),
                      (c.y() < 0 ? content.min : content.max).y(),
                      (c.z() < 0 ? content.min : content.max).z());
    r_all = std::max(r_all, view.scale_.cwiseProduct(corner - view.centre_).norm());
  }

  const double az = camera.azimuth_deg * k_degree;
  const double el = camera.elevation_deg * k_degree;
  const Vec3 back(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  const Vec3 right(-std::sin(az), std::cos(az), 0.0);
  const Vec3 up = back.cross(right);  // continuous through elevation +-90: no gimbal flip

  const double aspect = static_cast<double>(width) / static_cast<double>(height);
  const double half_fov = 0.5 * camera.fov_deg * k_degree;
  double distance = 0.0;
  double near = 0.0;
  double far = 0.0;
  Eigen::Matrix4d projection = Eigen::Matrix4d::Zero();
  if (view.orthographic_) {
    distance = 3.0 * r_all;
    near = distance - k_clip_pad * r_all;
    far = distance + k_clip_pad * r_all;
    projection(0, 0) = 1.0 / (aspect * r_frame);
    projection(1, 1) = 1.0 / r_frame;
    projection(2, 2) = -2.0 / (far - near);
    projection(2, 3) = -(far + near) / (far - near);
    projection(3, 3) = 1.0;
  } else {
    distance = std::max(r_frame / std::sin(half_fov), 1.5 * k_clip_pad * r_all);
    near = distance - k_clip_pad * r_all;
    far = distance + k_clip_pad * r_all;
    const double f = 1.0 / std::tan(half_fov);
    projection(0, 0) = f / aspect;
    projection(1, 1) = f;
    projection(2, 2) = (far + near) / (near - far);
    projection(2, 3) = 2.0 * far * near / (near - far);
    projection(3, 2) = -1.0;
  }
  Eigen::Matrix4d v = Eigen::Matrix4d::Identity();
  v.block<1, 3>(0, 0) = right.transpose();
  v.block<1, 3>(1, 0) = up.transpose();
  v.block<1, 3>(2, 0) = back.transpose();
  v(2, 3) = -distance;
  view.view_ = v;

  // Fit: a 2-D scale and shift after projection mapping the box's projected extent onto the fit
  // rectangle (a lens shift and zoom; depth is untouched).
  const GlRect rect = camera.fit_rect.value_or(GlRect{0.0, 0.0, double(width), double(height)});
  const double tw = rect.width - 2.0 * camera.margin_px;
  const double th = rect.height - 2.0 * camera.margin_px;
  if (!(tw > 0.0 && th > 0.0)) {
    bad_camera("margin_px", "leaves no room in the fit rectangle; use a smaller margin");
  }
  const double tx = 2.0 * (rect.x + 0.5 * rect.width) / width - 1.0;
  const double ty = 1.0 - 2.0 * (rect.y + 0.5 * rect.height) / height;
  double x0 = 0.0;
  double x1 = 0.0;
  double y0 = 0.0;
  double y1 = 0.0;
  if (camera.fit == GlFit::tight) {
    x0 = y0 = 1e300;
    x1 = y1 = -1e300;
    for (const Vec3& c : corners(half)) {
      const Eigen::Vector4d clip = projection * (v * Eigen::Vector4d(c.x(), c.y(), c.z(), 1.0));
      const double px = clip.x() / clip.w();
      const double py = clip.y() / clip.w();
      x0 = std::min(x0, px);
      x1 = std::max(x1, px);
      y0 = std::min(y0, py);
      y1 = std::max(y1, py);
    }
  } else {
    // The sphere of radius r_frame around the centre projects to a disc centred on the axis.
    const double t = view.orthographic_
                         ? 1.0
                         : r_frame / std::sqrt(distance * distance - r_frame * r_frame) /
                               std::tan(half_fov);
    x0 = -t / aspect;
    x1 = t / aspect;
    y0 = -t;
    y1 = t;
  }
  const double bw = (x1 - x0) * 0.5 * width;  // projected extent in pixels
  const double bh = (y1 - y0) * 0.5 * height;
  double s = 1e300;
  if (bw > 1e-12 * width) s = std::min(s, tw / bw);
  if (bh > 1e-12 * height) s = std::min(s, th / bh);
  if (s == 1e300) s = 1.0;
  s *= camera.zoom;
  const double cx = 0.5 * (x0 + x1);
  const double cy = 0.5 * (y0 + y1);
  Eigen::Matrix4d fit = Eigen::Matrix4d::Identity();
  fit(0, 0) = s;
  fit(1, 1) = s;
  fit(0, 3) = tx - s * cx;
  fit(1, 3) = ty - s * cy;
  view.projection_ = fit * projection;

  const Vec3 inv_scale = view.scale_.cwiseInverse();
  view.eye_direction_ = inv_scale.cwiseProduct(back).normalized();
  view.eye_position_ = view.centre_ + inv_scale.cwiseProduct(distance * back);
  return view;
}

}  // namespace tptdg::render
