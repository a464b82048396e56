#pragma once
/// \file
/// Mesh builders for the 3-D canvas: a height field z = f(x, y) sampled on a regular grid, and a
/// tube through a stack of closed rings.

#include <cstddef>
#include <functional>
#include <vector>

#include "tptdg/render/gl_scene.hpp"

namespace tptdg::render {

/// Samples of z = f(x, y) at x_i = x_min + i (x_max - x_min) / (nx - 1), i < nx, and likewise
/// y_j; z[j * nx + i] is the value at (x_i, y_j). NaN (or any non-finite value) marks a point
/// where f is undefined.
struct GlGrid {
  double x_min = 0.0;
  double x_max = 1.0;
  double y_min = 0.0;
  double y_max = 1.0;
  int nx = 0;
  int ny = 0;
  std::vector<double> z;
};

/// Colour of a vertex from its world position.
using GlVertexColor = std::function<GlColor(const Vec3& position)>;

/// A lit triangle mesh of the grid's surface, two triangles per cell, each kept only if its three
/// corners are finite (so undefined values leave holes); vertices are coloured by `color` (unset:
/// the GlMesh default). Throws tptdg::Error if nx or ny < 2, z.size() != nx * ny, the ranges are
/// not finite and increasing, or no triangle is finite.
GlMesh make_height_field(const GlGrid& grid, const GlVertexColor& color = {});

/// Colour of a tube vertex from its ring index, its index in the ring and its position.
using GlRingColor = std::function<GlColor(std::size_t ring, std::size_t point, const Vec3& position)>;

/// A lit tube through closed rings (each ring's last point joins its first; do not repeat it):
/// consecutive rings are joined point i to point i, two triangles per quad; the ends stay open.
/// Rings should be consistently parametrised (point i of each ring near point i of the next) or
/// the tube twists. Throws tptdg::Error unless there are >= 2 rings, all of the same size >= 3,
/// with finite points.
GlMesh make_tube(const std::vector<std::vector<Vec3>>& rings, const GlRingColor& color = {});

/// Area-weighted vertex normals of `mesh` in world coordinates after scaling each axis by
/// `scale` (normals of the surface as the camera shows it); for tests and custom meshes.
std::vector<Vec3> compute_normals(const GlMesh& mesh, const Vec3& scale = Vec3::Ones());

}  // namespace tptdg::render
