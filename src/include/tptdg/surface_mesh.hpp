#pragma once
/// \file
/// Closed triangle meshes of surfaces in space: the geodesic sphere of unit normals, the surface
/// of a smooth convex 3-D target by its Gauss map, and the barrier surface B = 0 for a fixed
/// pursuer (docs/math.md, "The game in R^n"). A renderer draws them as they are.

#include <array>
#include <memory>
#include <vector>

#include "tptdg/target_set.hpp"

namespace tptdg {

/// Vertices and triangles; every triangle is counter-clockwise seen from outside, every edge is
/// in exactly two triangles (once in each direction).
struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;
  /// The outward unit normal at each vertex when it is known exactly (the target's surface);
  /// empty otherwise.
  std::vector<Vec3> normals;
};

/// The geodesic sphere of frequency m >= 1: each face of an icosahedron cut into m^2 triangles,
/// their corners pushed out onto the unit sphere. 10 m^2 + 2 vertices, 20 m^2 triangles;
/// `normals` are the vertices.
TriangleMesh geodesic_sphere(int frequency);

/// Each vertex's neighbours along the mesh's edges, in the order the triangles list them (each
/// edge of a closed mesh is seen once each way, so each neighbour is listed once).
std::vector<std::vector<int>> vertex_neighbours(const TriangleMesh& mesh);

/// The frequency whose geodesic sphere has the vertex count nearest `vertices` (at least 1).
int geodesic_frequency(int vertices);

/// The surface of a smooth, strictly convex target as the image of the geodesic sphere under
/// the inverse Gauss map: the vertex of normal n is the support point of n, so the mesh is
/// closed and oriented as the sphere is. About `vertices` vertices.
TriangleMesh target_surface_mesh(const TargetSet<3>& target, int vertices);

/// The barrier surface B = 0 for the pursuer at `pursuer`: each vertex of target_surface_mesh()
/// mapped by barrier_point<3>() (the closed form of the 2-D barrier curve). For 0 < gamma <= 1.
TriangleMesh barrier_surface(const TargetSet<3>& target, const Vec3& pursuer, double gamma, int vertices);

}  // namespace tptdg
