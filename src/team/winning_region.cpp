#include "tptdg/team/winning_region.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "tptdg/error.hpp"
#include "tptdg/format.hpp"

namespace tptdg::team {
namespace {

// The grid of B_all values and the refined zero on each grid edge whose ends differ in sign.
// Edge ids: 2 (i + nx j) is the edge from node (i, j) to (i + 1, j), 2 (i + nx j) + 1 the one to (i, j + 1).
class RegionGrid {
 public:
  RegionGrid(const Target& target, std::span<const Player> pursuers, double speed, const Vec2& lo, const Vec2& hi,
             int nodes)
      : target_(target), pursuers_(pursuers), speed_(speed), lo_(lo) {
    const Vec2 extent = hi - lo;
    const double longer = std::max(extent.x(), extent.y());
    const auto count = [&](double side) { return std::max(3, static_cast<int>(std::ceil((nodes - 1) * side / longer)) + 1); };
    nx_ = count(extent.x());
    ny_ = count(extent.y());
    step_ = Vec2(extent.x() / (nx_ - 1), extent.y() / (ny_ - 1));
    values_.resize(static_cast<std::size_t>(nx_) * ny_);
    for (int j = 0; j < ny_; ++j) {
      for (int i = 0; i < nx_; ++i) values_[index(i, j)] = barrier(node(i, j));
    }
    zeros_.resize(2 * values_.size());
  }

  int nx() const { return nx_; }
  int ny() const { return ny_; }
  bool inside(int i, int j) const { return values_[index(i, j)] <= 0.0; }
  double barrier(const Vec2& x) const { return team_barrier_at(target_, pursuers_, x, speed_); }
  Vec2 node(int i, int j) const {
    // The last node is the box's corner itself, not lo + (n - 1) step rounded.
    return {i == nx_ - 1 ? lo_.x() + step_.x() * (nx_ - 1) : lo_.x() + step_.x() * i,
            j == ny_ - 1 ? lo_.y() + step_.y() * (ny_ - 1) : lo_.y() + step_.y() * j};
  }
  long horizontal(int i, int j) const { return 2L * index(i, j); }
  long vertical(int i, int j) const { return 2L * index(i, j) + 1; }

  // The zero of B_all on edge `e` (its ends differ in sign), found once.
  const Vec2& zero(long e) {
    std::optional<Vec2>& z = zeros_[static_cast<std::size_t>(e)];
    if (!z) {
      const int k = static_cast<int>(e / 2), i = k % nx_, j = k / nx_;
      const bool across = e % 2 == 0;
      z = refine(node(i, j), across ? node(i + 1, j) : node(i, j + 1), values_[index(i, j)],
                 values_[across ? index(i + 1, j) : index(i, j + 1)]);
    }
    return *z;
  }

 private:
  std::size_t index(int i, int j) const { return static_cast<std::size_t>(i) + static_cast<std::size_t>(nx_) * j; }

  // Illinois regula falsi on s in [0, 1] along a -> b, fa and fb of opposite signs (fa <= 0 < fb or
  // the reverse); returns the point of least |B| met, which is within the tolerance unless the
  // bracket shrinks to the last bit first.
  Vec2 refine(const Vec2& a, const Vec2& b, double fa, double fb) const {
    double s0 = 0.0, f0 = fa, s1 = 1.0, f1 = fb;
    Vec2 best = std::abs(fa) <= std::abs(fb) ? a : b;
    double best_f = std::min(std::abs(fa), std::abs(fb));
    int kept = 0;  // which end the last step kept: -1 the start, +1 the end
    for (int iteration = 0; iteration < 200 && best_f > k_region_tolerance; ++iteration) {
      double s = (s0 * f1 - s1 * f0) / (f1 - f0);
      if (!(s > s0 && s < s1)) s = 0.5 * (s0 + s1);
      if (!(s > s0 && s < s1)) break;  // the bracket is down to adjacent doubles
      const Vec2 x = a + s * (b - a);
      const double f = barrier(x);
      if (std::abs(f) < best_f) best_f = std::abs(f), best = x;
      if ((f > 0.0) == (f1 > 0.0)) {
        s1 = s, f1 = f;
        if (kept == -1) f0 *= 0.5;
        kept = -1;
      } else {
        s0 = s, f0 = f;
        if (kept == 1) f1 *= 0.5;
        kept = 1;
      }
    }
    return best;
  }

  const Target& target_;
  std::span<const Player> pursuers_;
  double speed_;
  Vec2 lo_, step_;
  int nx_ = 0, ny_ = 0;
  std::vector<double> values_;
  std::vector<std::optional<Vec2>> zeros_;
};

struct Segment {
  long a, b;  // edge ids
};

// The segments of cell (i, j): its corners 0 (i, j), 1 (i+1, j), 2 (i+1, j+1), 3 (i, j+1), and
// its edges bottom, right, top, left. A corner is cut off by the segment between its two edges.
void cell_segments(RegionGrid& g, int i, int j, std::vector<Segment>& out) {
  const long bottom = g.horizontal(i, j), right = g.vertical(i + 1, j), top = g.horizontal(i, j + 1),
             left = g.vertical(i, j);
  const int kind = (g.inside(i, j) ? 1 : 0) | (g.inside(i + 1, j) ? 2 : 0) | (g.inside(i + 1, j + 1) ? 4 : 0) |
                   (g.inside(i, j + 1) ? 8 : 0);
  const std::array<Segment, 4> corner{{{left, bottom}, {bottom, right}, {right, top}, {top, left}}};
  switch (kind) {
    case 0: case 15: return;
    case 1: case 14: out.push_back(corner[0]); return;
    case 2: case 13: out.push_back(corner[1]); return;
    case 4: case 11: out.push_back(corner[2]); return;
    case 8: case 7: out.push_back(corner[3]); return;
    case 3: case 12: out.push_back({left, right}); return;
    case 6: case 9: out.push_back({bottom, top}); return;
    default: {
      // A saddle (5: corners 0 and 2 inside, 10: corners 1 and 3): the centre's sign says whether
      // the diagonal of the inside corners is connected (then the outside corners are cut off).
      const Vec2 centre = 0.5 * (g.node(i, j) + g.node(i + 1, j + 1));
      const bool centre_inside = g.barrier(centre) <= 0.0;
      const bool cut_odd = (kind == 5) == centre_inside;  // cut off corners 1 and 3
      out.push_back(corner[cut_odd ? 1 : 0]);
      out.push_back(corner[cut_odd ? 3 : 2]);
    }
  }
}

}  // namespace

double team_barrier_at(const Target& target, std::span<const Player> pursuers, const Vec2& x, double speed) {
  for (const Player& p : pursuers) {
    if (p.position == x) return target.project(x).distance;
  }
  return team_barrier(target, pursuers, Player{"", x, speed}).value;
}

WinningRegion team_winning_region(const Target& target, std::span<const Player> pursuers, double evader_speed,
                                  const Vec2& lo, const Vec2& hi, int nodes) {
  if (!(is_finite(lo) && is_finite(hi) && lo.x() < hi.x() && lo.y() < hi.y())) {
    throw Error("the winning region's box is empty or not finite; give xmin < xmax and ymin < ymax");
  }
  if (nodes < 3) throw Error("the winning region needs a grid of at least 3 nodes a side, not " + std::to_string(nodes));
  if (pursuers.empty()) throw Error("the winning region needs at least one pursuer");
  if (!(std::isfinite(evader_speed) && evader_speed > 0.0)) {
    throw Error("the winning region's evader speed " + format_shortest(evader_speed) + " must be finite and positive");
  }
  for (const Player& p : pursuers) {
    if (!(evader_speed < p.speed)) {
      throw Error("the winning region's evader speed " + format_shortest(evader_speed) + " is not below pursuer " +
                  p.name + "'s speed " + format_shortest(p.speed) + "; give a slower evader");
    }
  }
  RegionGrid g(target, pursuers, evader_speed, lo, hi, nodes);
  std::vector<Segment> segments;
  for (int j = 0; j + 1 < g.ny(); ++j) {
    for (int i = 0; i + 1 < g.nx(); ++i) cell_segments(g, i, j, segments);
  }
  // Each edge holds the ends of at most two segments (one per cell beside it): chain them.
  std::vector<std::array<int, 2>> at(2 * static_cast<std::size_t>(g.nx()) * g.ny(), {-1, -1});
  for (int s = 0; s < static_cast<int>(segments.size()); ++s) {
    for (const long e : {segments[s].a, segments[s].b}) {
      auto& slot = at[static_cast<std::size_t>(e)];
      (slot[0] < 0 ? slot[0] : slot[1]) = s;
    }
  }
  std::vector<bool> used(segments.size(), false);
  WinningRegion region;
  region.evader_speed = evader_speed;
  const auto walk = [&](long edge, int s) {
    RegionCurve c;
    c.points.push_back(g.zero(edge));
    const long start = edge;
    while (s >= 0 && !used[static_cast<std::size_t>(s)]) {
      used[static_cast<std::size_t>(s)] = true;
      edge = segments[s].a == edge ? segments[s].b : segments[s].a;
      if (edge == start) {
        c.closed = true;
        break;
      }
      c.points.push_back(g.zero(edge));
      const auto& slot = at[static_cast<std::size_t>(edge)];
      s = slot[0] == s ? slot[1] : slot[0];
    }
    region.curves.push_back(std::move(c));
  };
  // Open curves start at an edge of the box (an edge with one segment), then the loops.
  for (long e = 0; e < static_cast<long>(at.size()); ++e) {
    if (at[e][0] >= 0 && at[e][1] < 0 && !used[at[e][0]]) walk(e, at[e][0]);
  }
  for (int s = 0; s < static_cast<int>(segments.size()); ++s) {
    if (!used[static_cast<std::size_t>(s)]) walk(segments[s].a, s);
  }
  return region;
}

}  // namespace tptdg::team
