#include "tptdg/render/gl_scene.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "tptdg/error.hpp"

namespace tptdg::render {
namespace {

bool finite(const Vec3& p) { return p.allFinite(); }

bool color_ok(const GlColor& c) {
  return !std::isnan(c.r) && !std::isnan(c.g) && !std::isnan(c.b) && !std::isnan(c.a);
}

bool positive(double v) { return std::isfinite(v) && v > 0.0; }

[[noreturn]] void fail(const std::string& item, const std::string& problem) {
  throw Error("gl scene: " + item + ": " + problem);
}

}  // namespace

GlBox scene_bounds(const GlScene& scene) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  GlBox box{Vec3::Constant(inf), Vec3::Constant(-inf)};
  bool any = false;
  auto add = [&](const Vec3& p) {
    if (!finite(p)) return;
    box.min = box.min.cwiseMin(p);
    box.max = box.max.cwiseMax(p);
    any = true;
  };
  for (const auto& mesh : scene.meshes)
    for (const auto& p : mesh.positions) add(p);
  for (const auto& line : scene.lines)
    for (const auto& p : line.points) add(p);
  for (const auto& markers : scene.markers)
    for (const auto& p : markers.points) add(p);
  if (!any) {
    throw Error("gl scene: nothing to draw (no finite point in any mesh, line or marker); add "
                "geometry or set GlCamera::bounds");
  }
  return box;
}

void validate_scene(const GlScene& scene) {
  if (!color_ok(scene.background)) fail("background", "colour has a NaN component");
  if (!(scene.light.allFinite() && scene.light.norm() > 0.0)) {
    fail("light", "direction must be finite and non-zero, e.g. (0, 0, 1) for a headlight");
  }
  for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
    const GlMesh& mesh = scene.meshes[m];
    const std::string item = "mesh " + std::to_string(m);
    const std::size_t n = mesh.positions.size();
    if (mesh.triangles.empty()) fail(item, "has no triangles; add triangles or drop the mesh");
    if (mesh.triangles.size() % 3 != 0) {
      fail(item, std::to_string(mesh.triangles.size()) +
                     " triangle indices is not a multiple of 3; give 3 indices per triangle");
    }
    if (n > std::numeric_limits<std::uint32_t>::max()) fail(item, "has too many vertices (> 2^32)");
    for (std::size_t i = 0; i < n; ++i) {
      if (!finite(mesh.positions[i])) {
        fail(item, "position " + std::to_string(i) +
                       " is not finite; drop undefined vertices (make_height_field skips them)");
      }
    }
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      if (mesh.triangles[t] >= n) {
        fail(item, "triangle index " + std::to_string(t) + " = " +
                       std::to_string(mesh.triangles[t]) + " is out of range (" +
                       std::to_string(n) + " vertices)");
      }
    }
    if (!mesh.normals.empty() && mesh.normals.size() != n) {
      fail(item, std::to_string(mesh.normals.size()) + " normals for " + std::to_string(n) +
                     " vertices; give one per vertex or none (computed)");
    }
    for (const auto& v : mesh.normals) {
      if (!finite(v)) fail(item, "a normal is not finite; give finite normals or none");
    }
    if (!mesh.colors.empty() && mesh.colors.size() != n) {
      fail(item, std::to_string(mesh.colors.size()) + " colours for " + std::to_string(n) +
                     " vertices; give one per vertex or none (uses GlMesh::color)");
    }
    if (!color_ok(mesh.color)) fail(item, "colour has a NaN component");
    for (const auto& c : mesh.colors) {
      if (!color_ok(c)) fail(item, "a vertex colour has a NaN component");
    }
    if (!mesh.values.empty()) {
      if (mesh.values.size() != n) {
        fail(item, std::to_string(mesh.values.size()) + " values for " + std::to_string(n) +
                       " vertices; give one per vertex or none");
      }
      for (double v : mesh.values) {
        if (!std::isfinite(v)) fail(item, "a value is not finite; drop undefined vertices");
      }
      const std::size_t stops = mesh.colormap.size();
      if (stops < 2 || stops > static_cast<std::size_t>(k_max_color_stops)) {
        fail(item, "colormap has " + std::to_string(stops) + " stops; give 2 to " +
                       std::to_string(k_max_color_stops) + " with the values");
      }
      for (std::size_t k = 0; k < stops; ++k) {
        if (!std::isfinite(mesh.colormap[k].value) ||
            (k > 0 && mesh.colormap[k].value < mesh.colormap[k - 1].value)) {
          fail(item, "colormap stop values must be finite and non-decreasing");
        }
        if (!color_ok(mesh.colormap[k].color)) fail(item, "a colormap colour has a NaN component");
      }
    }
    const GlMaterial& mat = mesh.material;
    if (!(std::isfinite(mat.ambient) && std::isfinite(mat.diffuse) &&
          std::isfinite(mat.specular) && mat.shininess >= 1.0f && std::isfinite(mat.shininess))) {
      fail(item, "material needs finite coefficients and shininess >= 1");
    }
  }
  for (std::size_t l = 0; l < scene.lines.size(); ++l) {
    const GlPolyline& line = scene.lines[l];
    const std::string item = "line " + std::to_string(l);
    if (!positive(line.width_px)) fail(item, "width_px must be > 0 and finite");
    if (!color_ok(line.color)) fail(item, "colour has a NaN component");
    if (line.hidden_color && !color_ok(*line.hidden_color)) {
      fail(item, "hidden_color has a NaN component");
    }
  }
  for (std::size_t k = 0; k < scene.markers.size(); ++k) {
    const GlMarkers& markers = scene.markers[k];
    const std::string item = "markers " + std::to_string(k);
    if (!positive(markers.size_px)) fail(item, "size_px must be > 0 and finite");
    if (!(std::isfinite(markers.edge_width_px) && markers.edge_width_px >= 0.0)) {
      fail(item, "edge_width_px must be >= 0 and finite");
    }
    if (!color_ok(markers.color) || !color_ok(markers.edge_color)) {
      fail(item, "colour has a NaN component");
    }
    for (const auto& p : markers.points) {
      if (!finite(p)) fail(item, "a point is not finite; drop it");
    }
  }
}

}  // namespace tptdg::render
