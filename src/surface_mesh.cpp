#include "tptdg/surface_mesh.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <map>

#include "tptdg/barrier_curve.hpp"
#include "tptdg/error.hpp"

namespace tptdg {
namespace {

// The 12 vertices (0, +-1, +-phi) and their cyclic permutations, and the 20 faces: the triples
// of vertices at mutual distance 2 (the edge), each ordered counter-clockwise from outside.
void icosahedron(std::vector<Vec3>& vertices, std::vector<std::array<int, 3>>& faces) {
  const double phi = 0.5 * (1.0 + std::sqrt(5.0));
  for (const double a : {-1.0, 1.0}) {
    for (const double b : {-phi, phi}) {
      vertices.emplace_back(0.0, a, b);
      vertices.emplace_back(a, b, 0.0);
      vertices.emplace_back(b, 0.0, a);
    }
  }
  const auto edge = [&](int i, int j) { return std::abs((vertices[i] - vertices[j]).squaredNorm() - 4.0) < 1e-9; };
  const int n = static_cast<int>(vertices.size());
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      for (int k = j + 1; k < n; ++k) {
        if (!(edge(i, j) && edge(j, k) && edge(i, k))) continue;
        const Vec3& a = vertices[i];
        const bool outward = (vertices[j] - a).cross(vertices[k] - a).dot(a + vertices[j] + vertices[k]) > 0.0;
        faces.push_back(outward ? std::array{i, j, k} : std::array{i, k, j});
      }
    }
  }
}

}  // namespace

// A point of face (A, B, C) with integer weights (wA, wB, wC) summing to m is keyed by its
// (icosahedron vertex, weight) pairs with non-zero weight, sorted: a point on an edge or corner
// shared by several faces gets one key, and its position is computed from that key alone, so
// every face sees the same bits.
TriangleMesh geodesic_sphere(int frequency) {
  if (frequency < 1) throw Error("geodesic sphere: the frequency must be at least 1");
  std::vector<Vec3> corners;
  std::vector<std::array<int, 3>> faces;
  icosahedron(corners, faces);
  const int m = frequency;
  TriangleMesh mesh;
  std::map<std::array<int, 6>, int> index;
  const auto vertex = [&](const std::array<int, 3>& face, int wb, int wc) {
    std::array<std::pair<int, int>, 3> pairs{{{face[0], m - wb - wc}, {face[1], wb}, {face[2], wc}}};
    std::sort(pairs.begin(), pairs.end());
    std::array<int, 6> key{};
    Vec3 p = Vec3::Zero();
    int slot = 0;
    for (const auto& [v, w] : pairs) {
      if (w == 0) continue;
      key[2 * slot] = v + 1;
      key[2 * slot + 1] = w;
      ++slot;
      p += w * corners[v];
    }
    const auto [it, added] = index.try_emplace(key, static_cast<int>(mesh.vertices.size()));
    if (added) mesh.vertices.push_back(p.normalized());
    return it->second;
  };
  for (const auto& face : faces) {
    for (int i = 0; i < m; ++i) {
      for (int j = 0; i + j < m; ++j) {
        mesh.triangles.push_back({vertex(face, i, j), vertex(face, i + 1, j), vertex(face, i, j + 1)});
        if (i + j + 1 < m) {
          mesh.triangles.push_back({vertex(face, i + 1, j), vertex(face, i + 1, j + 1), vertex(face, i, j + 1)});
        }
      }
    }
  }
  mesh.normals = mesh.vertices;
  return mesh;
}

std::vector<std::vector<int>> vertex_neighbours(const TriangleMesh& mesh) {
  std::vector<std::vector<int>> neighbours(mesh.vertices.size());
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) neighbours[t[k]].push_back(t[(k + 1) % 3]);
  }
  return neighbours;
}

int geodesic_frequency(int vertices) {
  return std::max(1, static_cast<int>(std::lround(std::sqrt(std::max(0.0, (vertices - 2.0) / 10.0)))));
}

TriangleMesh target_surface_mesh(const TargetSet<3>& target, int vertices) {
  TriangleMesh mesh = geodesic_sphere(geodesic_frequency(vertices));
  for (Vec3& v : mesh.vertices) v = target.support(v).point;
  return mesh;
}

TriangleMesh barrier_surface(const TargetSet<3>& target, const Vec3& pursuer, double gamma, int vertices) {
  if (!(gamma > 0.0 && gamma <= 1.0)) throw Error("barrier surface: gamma = vE/vP must be in (0, 1]");
  TriangleMesh mesh = target_surface_mesh(target, vertices);
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    mesh.vertices[i] = barrier_point<3>(mesh.vertices[i], mesh.normals[i], pursuer, gamma);
  }
  mesh.normals.clear();  // the barrier's own normals are not the target's
  return mesh;
}

}  // namespace tptdg
