#include "tptdg/render/gl_mesh.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <string>

#include "tptdg/error.hpp"

namespace tptdg::render {
namespace {

constexpr std::uint32_t k_none = std::numeric_limits<std::uint32_t>::max();

}  // namespace

GlMesh make_height_field(const GlGrid& grid, const GlVertexColor& color) {
  if (grid.nx < 2 || grid.ny < 2) {
    throw Error("height field: grid is " + std::to_string(grid.nx) + "x" +
                std::to_string(grid.ny) + " points; use at least 2x2");
  }
  const std::size_t nx = static_cast<std::size_t>(grid.nx);
  const std::size_t ny = static_cast<std::size_t>(grid.ny);
  if (grid.z.size() != nx * ny) {
    throw Error("height field: z has " + std::to_string(grid.z.size()) + " values for a " +
                std::to_string(nx) + "x" + std::to_string(ny) + " grid; give nx * ny values, " +
                "row by row (z[j * nx + i])");
  }
  if (!(std::isfinite(grid.x_min) && std::isfinite(grid.x_max) && grid.x_min < grid.x_max &&
        std::isfinite(grid.y_min) && std::isfinite(grid.y_max) && grid.y_min < grid.y_max)) {
    throw Error("height field: x and y ranges must be finite with min < max");
  }
  if (nx * ny >= k_none) throw Error("height field: grid too large (>= 2^32 points)");

  GlMesh mesh;
  std::vector<std::uint32_t> index(nx * ny, k_none);
  const double dx = (grid.x_max - grid.x_min) / static_cast<double>(nx - 1);
  const double dy = (grid.y_max - grid.y_min) / static_cast<double>(ny - 1);
  for (std::size_t j = 0; j < ny; ++j) {
    for (std::size_t i = 0; i < nx; ++i) {
      const double z = grid.z[j * nx + i];
      if (!std::isfinite(z)) continue;
      // The last sample sits exactly on x_max / y_max, not x_min + (n-1) * dx rounded.
      const double x = i + 1 == nx ? grid.x_max : grid.x_min + static_cast<double>(i) * dx;
      const double y = j + 1 == ny ? grid.y_max : grid.y_min + static_cast<double>(j) * dy;
      index[j * nx + i] = static_cast<std::uint32_t>(mesh.positions.size());
      mesh.positions.emplace_back(x, y, z);
    }
  }
  mesh.triangles.reserve((nx - 1) * (ny - 1) * 6);
  auto emit = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    mesh.triangles.insert(mesh.triangles.end(), {a, b, c});
  };
  for (std::size_t j = 0; j + 1 < ny; ++j) {
    for (std::size_t i = 0; i + 1 < nx; ++i) {
      // Corners counter-clockwise seen from +z: a (i, j), b (i+1, j), c (i+1, j+1), d (i, j+1).
      const std::uint32_t a = index[j * nx + i];
      const std::uint32_t b = index[j * nx + i + 1];
      const std::uint32_t c = index[(j + 1) * nx + i + 1];
      const std::uint32_t d = index[(j + 1) * nx + i];
      const int missing = (a == k_none) + (b == k_none) + (c == k_none) + (d == k_none);
      if (missing >= 2) continue;
      if (missing == 1) {
        if (a == k_none) emit(b, c, d);
        if (b == k_none) emit(a, c, d);
        if (c == k_none) emit(a, b, d);
        if (d == k_none) emit(a, b, c);
        continue;
      }
      // Split along the diagonal whose ends differ less in z: it follows the surface better
      // (fewer creases across ridges and valleys) than a fixed diagonal.
      const double ac = std::abs(mesh.positions[a].z() - mesh.positions[c].z());
      const double bd = std::abs(mesh.positions[b].z() - mesh.positions[d].z());
      if (ac <= bd) {
        emit(a, b, c);
        emit(a, c, d);
      } else {
        emit(a, b, d);
        emit(b, c, d);
      }
    }
  }
  if (mesh.triangles.empty()) {
    throw Error("height field: no grid cell has three finite corners; the function is undefined "
                "almost everywhere on the grid (check the ranges)");
  }
  if (color) {
    mesh.colors.reserve(mesh.positions.size());
    for (const auto& p : mesh.positions) mesh.colors.push_back(color(p));
  }
  return mesh;
}

GlMesh make_tube(const std::vector<std::vector<Vec3>>& rings, const GlRingColor& color) {
  if (rings.size() < 2) {
    throw Error("tube: " + std::to_string(rings.size()) + " rings; give at least 2");
  }
  const std::size_t n = rings.front().size();
  if (n < 3) throw Error("tube: ring 0 has " + std::to_string(n) + " points; give at least 3");
  for (std::size_t r = 0; r < rings.size(); ++r) {
    if (rings[r].size() != n) {
      throw Error("tube: ring " + std::to_string(r) + " has " + std::to_string(rings[r].size()) +
                  " points but ring 0 has " + std::to_string(n) +
                  "; resample the rings to one point count");
    }
    for (const auto& p : rings[r]) {
      if (!p.allFinite()) {
        throw Error("tube: ring " + std::to_string(r) + " has a non-finite point; drop the ring");
      }
    }
  }
  if (rings.size() * n >= k_none) throw Error("tube: too many points (>= 2^32)");
  GlMesh mesh;
  mesh.positions.reserve(rings.size() * n);
  for (const auto& ring : rings) mesh.positions.insert(mesh.positions.end(), ring.begin(), ring.end());
  mesh.triangles.reserve((rings.size() - 1) * n * 6);
  for (std::size_t r = 0; r + 1 < rings.size(); ++r) {
    for (std::size_t i = 0; i < n; ++i) {
      const auto a = static_cast<std::uint32_t>(r * n + i);
      const auto b = static_cast<std::uint32_t>(r * n + (i + 1) % n);
      const auto c = static_cast<std::uint32_t>((r + 1) * n + (i + 1) % n);
      const auto d = static_cast<std::uint32_t>((r + 1) * n + i);
      mesh.triangles.insert(mesh.triangles.end(), {a, b, c, a, c, d});
    }
  }
  if (color) {
    mesh.colors.reserve(mesh.positions.size());
    for (std::size_t r = 0; r < rings.size(); ++r)
      for (std::size_t i = 0; i < n; ++i) mesh.colors.push_back(color(r, i, rings[r][i]));
  }
  return mesh;
}

std::vector<Vec3> compute_normals(const GlMesh& mesh, const Vec3& scale) {
  std::vector<Vec3> normals(mesh.positions.size(), Vec3::Zero());
  for (std::size_t t = 0; t + 2 < mesh.triangles.size(); t += 3) {
    const std::uint32_t ia = mesh.triangles[t];
    const std::uint32_t ib = mesh.triangles[t + 1];
    const std::uint32_t ic = mesh.triangles[t + 2];
    const Vec3 a = mesh.positions[ia].cwiseProduct(scale);
    const Vec3 b = mesh.positions[ib].cwiseProduct(scale);
    const Vec3 c = mesh.positions[ic].cwiseProduct(scale);
    const Vec3 n = (b - a).cross(c - a);  // length = twice the area: area weighting for free
    normals[ia] += n;
    normals[ib] += n;
    normals[ic] += n;
  }
  for (auto& n : normals) {
    const double len = n.norm();
    n = len > 0.0 ? Vec3(n / len) : Vec3::UnitZ();
  }
  return normals;
}

}  // namespace tptdg::render
