#include "tptdg/team/team_barrier.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "tptdg/apollonius.hpp"
#include "tptdg/dominance.hpp"

namespace tptdg::team {
namespace {

// The distance between the lens and Omega when they are apart, with the point of Omega that
// attains it: a pair (x in Omega, y in the lens) of mutually nearest points is a certificate
// (the lines through x and y normal to x - y separate the sets). The lens point nearest Omega is
// on an arc, where x is the projection of that arc's centre, or at a corner, where x - y lies in
// the corner's cone of normals; every candidate of both kinds is checked. nullopt: no
// certificate, the sets meet (or touch).
std::optional<TeamBarrier> separation(const Target& target, const Lens& lens) {
  std::optional<TeamBarrier> best;
  const auto offer = [&](double gap, const Vec2& x) {
    if (gap > 0.0 && (!best || gap < best->value)) best = TeamBarrier{gap, x, TeamBarrierMethod::separation};
  };
  for (const LensArc& a : lens.arcs()) {
    const Disk& d = lens.disks()[a.disk];
    const Projection p = target.project(d.center);
    if (p.inside || p.distance <= d.radius) continue;
    const Vec2 u = p.point - d.center;
    if (angle_from(std::atan2(u.y(), u.x()), a.from) <= a.to) offer(p.distance - d.radius, p.point);
  }
  for (const LensCorner& c : lens.corners()) {
    const Projection p = target.project(c.point);
    if (p.inside) continue;
    const Vec2 v = p.point - c.point;
    const double slack = 1e-12 * v.norm();  // a projection on the cone's edge is an arc's candidate too
    if (cross(c.normal_before, v) >= -slack && cross(v, c.normal_after) >= -slack) offer(p.distance, p.point);
  }
  return best;
}

// A point of a non-empty lens: the mean of its arcs' midpoints (a convex set holds its points' means).
Vec2 inner_point(const Lens& lens) {
  Vec2 sum = Vec2::Zero();
  for (const LensArc& a : lens.arcs()) {
    const Disk& d = lens.disks()[a.disk];
    const double mid = 0.5 * (a.from + a.to);
    sum += d.center + d.radius * Vec2(std::cos(mid), std::sin(mid));
  }
  return sum / static_cast<double>(lens.arcs().size());
}

// The pairwise contacts and the disks of the group.
struct Pairwise {
  std::vector<Disk> disks;
  DominanceContact best;  // the largest pairwise B (first on ties): B_S,j >= it
  std::vector<Vec2> contacts;
};

Pairwise pairwise(const Target& target, std::span<const Player> group, const Player& evader) {
  Pairwise p;
  for (std::size_t i = 0; i < group.size(); ++i) {
    const DominanceContact c = dominance_contact(target, group[i].position, evader.position, evader.speed / group[i].speed);
    if (i == 0 || c.barrier > p.best.barrier) p.best = c;
    p.disks.push_back(apollonius_disk(group[i], evader));
    p.contacts.push_back(c.point);
  }
  return p;
}

double length_scale(const Target& target, const std::vector<Disk>& disks) {
  double r = 0.0;
  for (const Disk& d : disks) r = std::max(r, d.radius);
  return target.size() + r;
}

enum class Need { value, sign };

std::optional<TeamBarrier> solve(const Target& target, std::span<const Player> group, const Player& evader, Need need) {
  const Pairwise pw = pairwise(target, group, evader);
  const TeamBarrier pairwise_answer{pw.best.barrier, pw.best.point, TeamBarrierMethod::pairwise};
  if (group.size() == 1) return pairwise_answer;
  const Lens lens(pw.disks);
  const double tolerance = 1e-13 * length_scale(target, pw.disks);
  // B_S,j lies between the largest pairwise B and sd_L at any point of Omega.
  if (lens.signed_distance(pw.best.point) <= pw.best.barrier + tolerance) return pairwise_answer;
  if (auto s = separation(target, lens)) return s;
  if (need == Need::sign) return std::nullopt;
  // L meets Omega: B = min over Omega of the disk margin g = the least t at which the disks
  // shrunk by -t still have a common point in Omega, which the separation test decides.
  std::vector<Disk> bounding;
  for (const int i : lens.bounding_disks()) bounding.push_back(lens.disks()[i]);
  double lo = pw.best.barrier, hi = INFINITY;
  Vec2 point = pw.best.point;
  for (const Vec2& x : pw.contacts) {
    if (const double g = lens.disk_margin(x); g < hi) {
      hi = g;
      point = x;
    }
  }
  std::vector<Disk> shrunk(bounding.size());
  for (int iteration = 0; iteration < 200 && hi - lo > tolerance; ++iteration) {
    const double t = 0.5 * (lo + hi);
    bool none = false;
    for (std::size_t i = 0; i < bounding.size(); ++i) {
      shrunk[i] = {bounding[i].center, bounding[i].radius + t};
      none = none || shrunk[i].radius <= 0.0;
    }
    const Lens k = none ? Lens({}) : Lens(shrunk);
    if (none || k.empty()) {
      lo = t;
    } else if (const auto s = separation(target, k)) {
      lo = t;
      if (const double g = lens.disk_margin(s->point); g < hi) {
        hi = g;
        point = s->point;
      }
    } else {
      hi = t;
      // When the deepest point of L lies inside Omega the lens shrinks to it: a point of the
      // lens (the mean of its arcs' midpoints) that is in Omega is then the better witness.
      if (const Vec2 c = inner_point(k); target.project(c).inside && lens.disk_margin(c) < lens.disk_margin(point)) point = c;
    }
  }
  return TeamBarrier{hi, point, TeamBarrierMethod::bisection};
}

}  // namespace

Disk apollonius_disk(const Player& pursuer, const Player& evader) {
  const ApolloniusCircle c = apollonius_circle(pursuer.position, evader.position, evader.speed / pursuer.speed);
  return {c.center, c.radius};
}

TeamBarrier team_barrier(const Target& target, std::span<const Player> group, const Player& evader) {
  return *solve(target, group, evader, Need::value);
}

std::optional<TeamBarrier> positive_team_barrier(const Target& target, std::span<const Player> group,
                                                 const Player& evader) {
  auto b = solve(target, group, evader, Need::sign);
  if (b && b->value <= 0.0) return std::nullopt;
  return b;
}

}  // namespace tptdg::team
