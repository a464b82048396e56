// The attack point in 3-D: a scan of the target's surface certifies the global minimum, Ipopt
// (three variables, the same problem as in the plane) or Newton's method on the optimality
// system (AttackSolver::newton, the simulation's per-step solves) refines it (docs/math.md, "The
// game in R^n").

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include "attack_objective.hpp"
#include "attack_point_ipopt.hpp"
#include "tptdg/attack_point.hpp"
#include "tptdg/dominance.hpp"
#include "tptdg/surface_mesh.hpp"

namespace tptdg {
namespace {

// The scan's unit normals (a geodesic sphere of 10 * 32^2 + 2 = 10242 vertices, about 1.1 degrees
// apart) and each vertex's neighbours, built once.
struct NormalScan {
  TriangleMesh sphere = geodesic_sphere(32);
  std::vector<std::vector<int>> neighbours = vertex_neighbours(sphere);
};

const NormalScan& normal_scan() {
  static const NormalScan scan;
  return scan;
}

// Local solves from at most this many of the scan's lowest local minima (and extra seeds).
constexpr int k_max_seeds = 4;

// Newton's method on the optimality system of min f on h = 0 from a scan seed: grad f + lambda
// grad h = 0, h = 0, the multiplier by least squares at each iterate. Its answer counts when it
// converged on the boundary, within the Apollonius ball (f <= 0), with the Lagrangian's Hessian
// positive definite on the tangent plane (a strict local minimum) and no worse than the seed;
// otherwise none (Ipopt then refines the seed).
std::optional<std::pair<Vec3, int>> newton_on_surface(const TargetSet<3>& target, const AttackObjectiveOf<3>& f,
                                                      Vec3 z, double seed_value, double scale, double tolerance) {
  constexpr int k_iterations = 30;
  for (int it = 1; it <= k_iterations; ++it) {
    const JetOf<3> h = target.jet(z);
    const JetOf<3> g = f.jet(z);
    const double n2 = h.gradient.squaredNorm();
    if (!(n2 > 0.0)) return std::nullopt;
    const double lambda = -g.gradient.dot(h.gradient) / n2;
    const Mat3 lagrangian = g.hessian + lambda * h.hessian;
    Eigen::Matrix4d k = Eigen::Matrix4d::Zero();
    k.topLeftCorner<3, 3>() = lagrangian;
    k.topRightCorner<3, 1>() = h.gradient;
    k.bottomLeftCorner<1, 3>() = h.gradient.transpose();
    Eigen::Vector4d r;
    r.head<3>() = g.gradient + lambda * h.gradient;
    r(3) = h.value;
    const Vec3 step = k.partialPivLu().solve(-r).head<3>();
    if (!is_finite<3>(step)) return std::nullopt;
    z += step;
    if (step.norm() > 1e-12 * scale) continue;
    // Converged: the second-order condition on the tangent plane (two directions normal to grad h).
    const Vec3 n = h.gradient / std::sqrt(n2);
    const Vec3 t1 = (std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).cross(n).normalized();
    const Vec3 t2 = n.cross(t1);
    Eigen::Matrix2d reduced;
    reduced << t1.dot(lagrangian * t1), t1.dot(lagrangian * t2), t2.dot(lagrangian * t1), t2.dot(lagrangian * t2);
    const bool minimum = reduced(0, 0) > 0.0 && reduced.determinant() > 0.0;
    const double v = f.value(z);
    const bool feasible = std::abs(target.h(z)) <= 1e-9 * scale && v <= tolerance;
    if (minimum && feasible && v <= seed_value + tolerance) return std::make_pair(z, it);
    return std::nullopt;
  }
  return std::nullopt;
}

}  // namespace

AttackPointOf<3> solve_attack_point(const TargetSet<3>& target, const Vec3& pursuer, const Vec3& evader, double gamma,
                                    AttackSolver solver) {
  const AttackObjectiveOf<3> f{pursuer, evader, gamma};
  const double scale = target.size() + (evader - target.interior_point()).norm() +
                       (pursuer - target.interior_point()).norm();
  const double tolerance = 1e-11 * scale;
  AttackPointOf<3> out;

  // gamma f at every scanned surface point; the feasible (f <= 0) local minima over the mesh
  // (ties broken by index, so a flat patch gives one) seed the local solver.
  const NormalScan& scan = normal_scan();
  const int n = static_cast<int>(scan.sphere.vertices.size());
  std::vector<Vec3> points(n);
  std::vector<double> value(n);
  for (int i = 0; i < n; ++i) {
    points[i] = target.support(scan.sphere.vertices[i]).point;
    value[i] = (points[i] - evader).norm() - gamma * (points[i] - pursuer).norm();
  }
  // The longest mesh edge between scanned points: every surface point is about that close to
  // one, and |grad f| <= 1 + 1/gamma.
  double spacing = 0.0;
  for (const auto& t : scan.sphere.triangles) {
    for (int k = 0; k < 3; ++k) spacing = std::max(spacing, (points[t[k]] - points[t[(k + 1) % 3]]).squaredNorm());
  }
  spacing = std::sqrt(spacing);
  std::vector<std::pair<double, Vec3>> seeds;
  for (int i = 0; i < n; ++i) {
    if (value[i] > 0.0) continue;
    bool minimum = true;
    for (const int j : scan.neighbours[i]) minimum = minimum && (value[i] < value[j] || (value[i] == value[j] && i < j));
    if (minimum) seeds.emplace_back(f.value(points[i]), points[i]);
  }
  out.local_minima = static_cast<int>(seeds.size());
  // As in the plane: f has a sharp minimum near the evader's nearest surface point, and just
  // inside the barrier the feasible patch can fall between scan points around the point
  // nearest the Apollonius centre. They are seeds where they beat every scanned point (where
  // they do not, the scan's own seeds hold the minimum: see `reach` below).
  double scan_best = std::numeric_limits<double>::infinity();
  for (const auto& seed : seeds) scan_best = std::min(scan_best, seed.first);
  const ProjectionOf<3> near = target.project(evader);
  if (!near.inside && f.value(near.point) <= 0.0 && f.value(near.point) < scan_best) {
    seeds.emplace_back(f.value(near.point), near.point);
  }
  const DominanceContactOf<3> contact = dominance_contact<3>(target, pursuer, evader, gamma);
  if (contact.barrier <= 0.0 && !contact.centre_inside && f.value(contact.point) <= 0.0 &&
      f.value(contact.point) < scan_best) {
    seeds.emplace_back(f.value(contact.point), contact.point);
  }
  if (seeds.empty()) {
    out.point = evader;
    out.objective = f.value(evader);
    out.status = "no boundary point is reached by the evader first: the state is not in the attack set";
    return out;
  }
  std::sort(seeds.begin(), seeds.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  if (seeds.size() > k_max_seeds) seeds.resize(k_max_seeds);
  // From the lowest seed up. The scanned point nearest the global minimum z is within `spacing`
  // of it, so its value is at most f(z) + (1 + 1/gamma) spacing, and so is that of the seed the
  // scan descends to from it: seeds above the best answer by more than that are not tried.
  const double reach = (1.0 + 1.0 / gamma) * spacing;
  bool first = true;
  for (const auto& [v, seed] : seeds) {
    if (!first && out.converged && v > out.objective + reach) break;
    AttackPointOf<3> trial = out;
    const auto newton = solver == AttackSolver::newton
                            ? newton_on_surface(target, f, seed, v, scale, tolerance)
                            : std::nullopt;
    if (newton) {
      trial.point = newton->first;
      trial.objective = f.value(newton->first);
      trial.iterations = newton->second;
      trial.converged = true;
      trial.solver = AttackSolver::newton;
      trial.status = "optimal";
    } else {
      trial.solver = AttackSolver::ipopt;
      finish_with_ipopt<3>(target, f, seed, v, scale, tolerance, "the surface scan", trial);
    }
    const bool better = (trial.converged && !out.converged) ||
                        (trial.converged == out.converged && trial.objective < out.objective);
    if (first || better) out = trial;
    first = false;
  }
  return out;
}

}  // namespace tptdg
