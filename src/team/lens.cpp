#include "tptdg/team/lens.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tptdg::team {
namespace {

constexpr double k_two_pi = 2.0 * std::numbers::pi;

Vec2 on_circle(const Disk& d, double a) { return d.center + d.radius * Vec2(std::cos(a), std::sin(a)); }

// The arc of circle `of` inside disk `by`: centre angle and half-width in [0, pi]. Half-width pi:
// the whole circle is inside; nullopt: none of it (but for touching points).
struct Window {
  double centre = 0.0, half = 0.0;
};
std::optional<Window> inside_window(const Disk& of, const Disk& by) {
  const Vec2 v = by.center - of.center;
  const double d = v.norm();
  if (d + of.radius <= by.radius) return Window{0.0, std::numbers::pi};
  if (d + by.radius <= of.radius || d >= of.radius + by.radius) return std::nullopt;
  const double c = ((of.radius - by.radius) * (of.radius + by.radius) + d * d) / (2.0 * of.radius * d);
  return Window{std::atan2(v.y(), v.x()), std::acos(std::clamp(c, -1.0, 1.0))};
}

// The arcs of one circle intersected with a window of disk `cut`.
void restrict_arcs(std::vector<LensArc>& arcs, const Window& w, int cut) {
  if (w.half >= std::numbers::pi) return;
  std::vector<LensArc> out;
  for (const LensArc& a : arcs) {
    // The window's start, taken to the first turn at or after the arc's start minus one turn, so
    // the window's copies shifted by whole turns cover every overlap.
    const double start = angle_from(w.centre - w.half, a.from) - k_two_pi;
    for (int k = 0; k < 3; ++k) {
      const double lo = start + k * k_two_pi, hi = lo + 2.0 * w.half;
      const double from = std::max(a.from, lo), to = std::min(a.to, hi);
      if (to <= from) continue;
      out.push_back({a.disk, from, to, from == a.from ? a.from_cut : cut, to == a.to ? a.to_cut : cut});
    }
  }
  arcs = std::move(out);
}

}  // namespace

double angle_from(double a, double from) {
  double r = std::fmod(a - from, k_two_pi);
  if (r < 0.0) r += k_two_pi;
  return from + r;
}

Lens::Lens(std::span<const Disk> disks) : disks_(disks.begin(), disks.end()) {
  // The arcs of the disks added so far; each new disk cuts them and is cut by the disks bounding
  // the lens so far (any other disk contains their intersection, so cuts none of its boundary).
  for (int k = 0; k < static_cast<int>(disks_.size()); ++k) {
    const Disk& disk = disks_[k];
    bool duplicate = false;
    std::vector<LensArc> mine = {{k, -std::numbers::pi, std::numbers::pi, -1, -1}};
    const std::vector<int> bounding = bounding_disks();
    for (const int i : bounding) {
      if (disks_[i].center == disk.center && disks_[i].radius == disk.radius) duplicate = true;
      if (mine.empty() || duplicate) break;
      const auto w = inside_window(disk, disks_[i]);
      if (!w) mine.clear();
      else restrict_arcs(mine, *w, i);
    }
    if (duplicate) continue;
    std::vector<LensArc> kept;
    for (const int i : bounding) {
      std::vector<LensArc> theirs;
      for (const LensArc& a : arcs_) {
        if (a.disk == i) theirs.push_back(a);
      }
      const auto w = inside_window(disks_[i], disk);
      if (!w) continue;
      restrict_arcs(theirs, *w, k);
      kept.insert(kept.end(), theirs.begin(), theirs.end());
    }
    kept.insert(kept.end(), mine.begin(), mine.end());
    arcs_ = std::move(kept);
    if (arcs_.empty()) return;  // empty: nothing more can make it non-empty
  }
}

std::vector<int> Lens::bounding_disks() const {
  std::vector<int> out;
  for (const LensArc& a : arcs_) {
    if (out.empty() || out.back() != a.disk) out.push_back(a.disk);
  }
  return out;
}

std::vector<LensCorner> Lens::corners() const {
  std::vector<LensCorner> out;
  for (const LensArc& a : arcs_) {
    if (a.from_cut < 0) continue;
    const Disk& d = disks_[a.disk];
    const Vec2 p = on_circle(d, a.from);
    const Disk& other = disks_[a.from_cut];
    out.push_back({p, a.from_cut, a.disk, (p - other.center) / other.radius, (p - d.center) / d.radius});
  }
  return out;
}

double Lens::disk_margin(const Vec2& x) const {
  double m = -INFINITY;
  for (const int i : bounding_disks()) m = std::max(m, (x - disks_[i].center).norm() - disks_[i].radius);
  return m;
}

Vec2 Lens::nearest_point(const Vec2& x) const {
  if (disk_margin(x) <= 0.0) return x;
  Vec2 best = x;
  double best_distance = INFINITY;
  for (const LensArc& a : arcs_) {
    const Disk& d = disks_[a.disk];
    const Vec2 v = x - d.center;
    // The radial projection if its angle lies on the arc, else the nearer end.
    const double angle = angle_from(std::atan2(v.y(), v.x()), a.from);
    const Vec2 candidates[2] = {angle <= a.to ? on_circle(d, angle) : on_circle(d, a.from), on_circle(d, a.to)};
    for (const Vec2& c : candidates) {
      const double dist = (c - x).norm();
      if (dist < best_distance) {
        best_distance = dist;
        best = c;
      }
    }
  }
  return best;
}

double Lens::signed_distance(const Vec2& x) const {
  const double m = disk_margin(x);
  return m <= 0.0 ? m : (nearest_point(x) - x).norm();
}

}  // namespace tptdg::team
