#include "tptdg/barrier_curve.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <numbers>
#include <optional>
#include <unordered_map>

#include "curve_projection.hpp"
#include "tptdg/apollonius.hpp"
#include "tptdg/capture_radius.hpp"
#include "tptdg/error.hpp"

namespace tptdg {
namespace {

// What generates one candidate curve point: a smooth boundary point at parameter s of a curve,
// or a corner with its normal rotated a fraction t through the corner's normal cone.
struct Generator {
  int curve = 0;
  int corner = -1;     // -1: smooth point at s
  double param = 0.0;  // s, or t in [0, 1] through the cone
};

struct Candidate {
  Generator gen;
  Vec2 point;  // the evader position on the barrier
  bool kept = true;
};

// The generator a fraction f of the way from a to b (of one kind), across s = 0 the short way.
Generator between(const Generator& a, const Generator& b, double f) {
  double pb = b.param;
  if (a.corner < 0 && std::abs(pb - a.param) > 0.5) pb += (pb < a.param ? 1.0 : -1.0);
  Generator g = a;
  g.param = a.param + f * (pb - a.param);
  if (a.corner < 0) g.param = wrap_parameter(g.param);
  return g;
}

bool same_kind(const Generator& a, const Generator& b) { return a.curve == b.curve && a.corner == b.corner; }

Vec2 rotate_towards(const Vec2& from, const Vec2& to, double t) {
  double angle = std::atan2(cross(from, to), from.dot(to));
  if (angle < 0.0) angle += 2.0 * std::numbers::pi;  // the cone turns counter-clockwise
  const double a = t * angle;
  return {std::cos(a) * from.x() - std::sin(a) * from.y(), std::sin(a) * from.x() + std::cos(a) * from.y()};
}

}  // namespace

struct BarrierWarmStart::Store {
  // A candidate's generator and the part of the target its disk was tested against.
  struct Key {
    int curve, corner;
    double param;
    int part;
    bool operator==(const Key&) const = default;
  };
  struct Hash {
    std::size_t operator()(const Key& k) const {
      return std::hash<double>()(k.param) ^ (static_cast<std::size_t>(k.curve) * 0x9E3779B97F4A7C15ull) ^
             (static_cast<std::size_t>(k.corner + 1) << 20) ^ (static_cast<std::size_t>(k.part) << 40);
    }
  };

  std::mutex mutex;
  const Target* target = nullptr;
  // The nearest or rejecting points of the other parts: found by the last call (read) and by
  // this one (written), so memory holds one curve's worth.
  std::unordered_map<Key, Vec2, Hash> previous, current;
  std::vector<std::optional<Vec2>> latest;  // per part: the last one this call found
  long projections = 0, spared = 0;

  void start(const Target& t) {
    if (target != &t) current.clear();
    target = &t;
    previous.swap(current);
    current.clear();
    latest.assign(t.boundary().size(), std::nullopt);
  }

  // True when a witness lies in the disk about `centre` closer than `limit`: a point of the part.
  bool rejects(const Generator& g, int part, const Vec2& centre, double limit) {
    const Key key{g.curve, g.corner, g.param, part};
    const auto inside = [&](const Vec2& q) { return (q - centre).norm() < limit; };
    const auto it = previous.find(key);
    std::optional<Vec2> witness;
    if (it != previous.end() && inside(it->second)) witness = it->second;
    else if (latest[part] && inside(*latest[part])) witness = latest[part];
    if (!witness) return false;
    current[key] = *witness;
    latest[part] = witness;
    ++spared;
    return true;
  }

  void projected(const Generator& g, int part, const Vec2& nearest) {
    current[Key{g.curve, g.corner, g.param, part}] = nearest;
    latest[part] = nearest;
    ++projections;
  }
};

BarrierWarmStart::BarrierWarmStart() : store_(std::make_unique<Store>()) {}
BarrierWarmStart::~BarrierWarmStart() = default;
long BarrierWarmStart::projections() const { return store_->projections; }
long BarrierWarmStart::spared() const { return store_->spared; }

namespace {

class Builder {
 public:
  Builder(const Target& target, const Vec2& pursuer, double gamma, double capture_radius,
          BarrierWarmStart::Store* warm)
      : target_(target), pursuer_(pursuer), gamma_(gamma), capture_radius_(capture_radius),
        tolerance_(1e-9 * (target.size() + (pursuer - target.interior_point()).norm())), warm_(warm) {}

  BoundaryPoint boundary(const Generator& g) const {
    const BoundaryCurve& c = *target_.boundary()[g.curve];
    if (g.corner < 0) return c.at(g.param);
    const Corner& k = c.corners()[g.corner];
    return {k.point, rotate_towards(k.normal_before, k.normal_after, g.param)};
  }

  Candidate make(const Generator& g, bool check) const { return make(g, boundary(g), check); }

  // p is on the barrier if it is the global nearest point of C = p + d n. A convex curve's own
  // points are the nearest of their part, so only the other parts need looking at, and only those
  // that could come within d of C (sample-based lower bound first, a projection if that fails).
  // `check` forces the test for points of the own curve too (corner cones, sampled wide).
  Candidate make(const Generator& g, const BoundaryPoint& b, bool check) const {
    if (capture_radius_ > 0.0) return make_with_radius(g, b, check);
    Candidate c{g, barrier_point(b.point, b.normal, pursuer_, gamma_), true};
    if (gamma_ == 1.0) {
      c.kept = on_bisector_barrier(g, b, c.point, check);
      return c;
    }
    const ApolloniusCircle a = apollonius_circle(pursuer_, c.point, gamma_);
    const auto& curves = target_.boundary();
    // Inside another part, C is at distance 0 from the target: not on the barrier. (Tested first:
    // projecting onto a curve assumes a point outside it.)
    if (curves.size() > 1 && target_.h(a.center) <= 0.0) {
      c.kept = false;
      return c;
    }
    if (check || !curves[g.curve]->convex()) {
      // A point of the own curve nearer to C than p by a margin rejects p as the projection would:
      // the projection then lands more than the margin away from p.
      if (warm_ != nullptr && warm_->rejects(g, g.curve, a.center, (b.point - a.center).norm() - 2.0 * tolerance_)) {
        c.kept = false;
      } else {
        const CurveProjection nearest = project_onto_curve(target_, *curves[g.curve], a.center);
        c.kept = (nearest.point - b.point).norm() <= tolerance_;
        if (warm_ != nullptr) warm_->projected(g, g.curve, nearest.point);
      }
    }
    for (std::size_t k = 0; k < curves.size() && c.kept; ++k) {
      if (static_cast<int>(k) == g.curve) continue;
      const auto& [centre, radius] = curves[k]->bounding_disk();
      if ((a.center - centre).norm() - radius > a.radius) continue;
      if (curves[k]->distance_lower_bound(a.center) > a.radius) continue;
      // A witness well inside the disk rejects as the projection would: its distance is at most
      // the witness's, and the margin of a tolerance covers the projection's own error.
      const int part = static_cast<int>(k);
      if (warm_ != nullptr && warm_->rejects(g, part, a.center, a.radius - 2.0 * tolerance_)) {
        c.kept = false;
        continue;
      }
      const CurveProjection nearest = project_onto_curve(target_, *curves[k], a.center);
      c.kept = nearest.distance >= a.radius - tolerance_;
      if (warm_ != nullptr) warm_->projected(g, part, nearest.point);
    }
    return c;
  }

  // With a capture radius (docs/math.md, "Capture radius") the evader whose oval touches the
  // target at p with normal n. A convex target's smooth points are the oval's nearest points
  // (the tangent line at p separates the two); cones, which are sampled wide, and targets that
  // are not convex are checked: B_l = 0 there. No state where p is within l of the pursuer.
  Candidate make_with_radius(const Generator& g, const BoundaryPoint& b, bool check) const {
    const std::optional<Vec2> evader = capture_barrier_point(b.point, b.normal, pursuer_, gamma_, capture_radius_);
    Candidate c{g, evader.value_or(b.point), evader.has_value()};
    const bool convex = target_.boundary().size() == 1 && target_.boundary()[g.curve]->convex();
    if (c.kept && (check || !convex)) {
      c.kept = std::abs(capture_contact(target_, pursuer_, c.point, gamma_, capture_radius_).barrier) <= tolerance_;
    }
    return c;
  }

  // At gamma = 1 (docs/math.md, "Equal speeds") xE is the mirror image of xP in the tangent line
  // at p, and on the barrier iff p is a support point of the whole target in the direction n.
  // Where n . (p - xP) <= 0 the mirror image is xP itself: no state, no barrier point. A convex
  // part's smooth points support it, so only cones, bent curves and other parts need the check.
  bool on_bisector_barrier(const Generator& g, const BoundaryPoint& b, const Vec2& evader, bool check) const {
    if (evader == pursuer_) return false;
    if (!check && target_.boundary().size() == 1 && target_.boundary()[g.curve]->convex()) return true;
    return target_.support(b.normal).value <= b.normal.dot(b.point) + tolerance_;
  }

  // Candidates around one curve in parameter order, each corner's cone swept where it sits.
  // Corner cones are sampled a little wider than the true cone, so their points are checked.
  std::vector<Candidate> curve_candidates(int k) const {
    const BoundaryCurve& c = *target_.boundary()[k];
    const auto& ref = c.reference();
    std::vector<Candidate> out;
    std::size_t next_corner = 0;
    constexpr int k_cone_steps = 48;
    // A part much shorter than the main one needs fewer candidates (at least 128).
    const double ratio = target_.boundary().front()->length() / c.length();
    const std::size_t stride = std::clamp<std::size_t>(static_cast<std::size_t>(ratio), 1, 8);
    for (std::size_t j = 0; j < ref.size(); j += stride) {
      while (next_corner < c.corners().size() && c.corners()[next_corner].s < ref[j].s) {
        for (int i = 0; i <= k_cone_steps; ++i) {
          out.push_back(make({k, static_cast<int>(next_corner), static_cast<double>(i) / k_cone_steps}, true));
        }
        ++next_corner;
      }
      // A reference ray through a corner (a vertex on the ray at s = 0) has one of the cone's
      // normals, taken arbitrarily: the cone's sweep stands for it. (A sharp bend's next
      // reference point is as near, but has its own normal, the cone's last.)
      const bool on_corner = std::any_of(c.corners().begin(), c.corners().end(), [&](const Corner& q) {
        return q.s == ref[j].s || (!q.sharp_bend && (q.point - ref[j].point).norm() <= tolerance_);
      });
      if (!on_corner) out.push_back(make({k, -1, ref[j].s}, {ref[j].point, ref[j].normal}, false));
    }
    for (; next_corner < c.corners().size(); ++next_corner) {
      for (int i = 0; i <= k_cone_steps; ++i) {
        out.push_back(make({k, static_cast<int>(next_corner), static_cast<double>(i) / k_cone_steps}, true));
      }
    }
    return out;
  }

  // The candidates with more generators between neighbouring kept ones: placed by the
  // barrier's own length, not the boundary's parameter (a tip of the target where the normal
  // turns fast spreads into a long arc of the barrier). A step whose barrier points are more
  // than `spacing` (the output spacing) times k_stretched apart is halved, and its halves
  // until they are at most k_fine spacings apart: there the generator moves unevenly, and
  // points interpolated in it would bunch. At most k_max_depth halvings of a step, `budget`
  // new candidates in all.
  static constexpr double k_stretched = 4.0;
  static constexpr double k_fine = 1.0;

  std::vector<Candidate> refined(const std::vector<Candidate>& base, double spacing, int& budget) const {
    const std::size_t n = base.size();
    std::vector<Candidate> out;
    out.reserve(n);
    const auto rejected_cone = [&](std::size_t i) { return !base[i].kept && base[i].gen.corner >= 0; };
    for (std::size_t i = 0; i < n; ++i) {
      out.push_back(base[i]);
      std::size_t a = i, b = (i + 1) % n;
      // Across the rejected normals at the edge of a cone (sampled wider than the true cone),
      // from the smooth side to the cone's first or last kept normal.
      if (base[a].kept && base[a].gen.corner < 0 && rejected_cone(b)) {
        for (std::size_t k = 0; k < n && rejected_cone(b) && same_kind(base[b].gen, base[(i + 1) % n].gen); ++k) b = (b + 1) % n;
        if (!same_kind(base[b].gen, base[(i + 1) % n].gen)) b = (i + 1) % n;  // the whole cone is rejected
      } else if (rejected_cone(a) && base[b].kept && base[b].gen.corner < 0) {
        for (std::size_t k = 0; k < n && rejected_cone(a) && same_kind(base[a].gen, base[i].gen); ++k) a = (a + n - 1) % n;
        if (!same_kind(base[a].gen, base[i].gen)) a = i;
      }
      fill(base[a], base[b], k_stretched * spacing, k_fine * spacing, 0, budget, out);
    }
    return out;
  }

  void fill(const Candidate& a, const Candidate& b, double max_gap, double fine_gap, int depth, int& budget,
            std::vector<Candidate>& out) const {
    if (!a.kept || !b.kept || a.gen.curve != b.gen.curve || depth == BoundaryCurve::k_max_depth || budget == 0) return;
    if ((b.point - a.point).norm() <= max_gap) return;
    // Next to a corner's cone, the smooth side is halved towards the corner's parameter. (After
    // a sharp bend's cone comes the step the cone stands for: nothing to halve there.)
    const auto& corners = target_.boundary()[a.gen.curve]->corners();
    const auto smooth = [&](const Generator& g) { return g.corner < 0 ? g : Generator{g.curve, -1, corners[g.corner].s}; };
    if (!same_kind(a.gen, b.gen) && (a.gen.corner >= 0 ? b.gen.corner >= 0 || corners[a.gen.corner].sharp_bend : false)) return;
    const Generator g = same_kind(a.gen, b.gen) ? between(a.gen, b.gen, 0.5) : between(smooth(a.gen), smooth(b.gen), 0.5);
    const Candidate mid = make(g, g.corner >= 0);
    --budget;
    fill(a, mid, fine_gap, fine_gap, depth + 1, budget, out);
    out.push_back(mid);
    fill(mid, b, fine_gap, fine_gap, depth + 1, budget, out);
  }

  // Bisection between a kept and a rejected generator of the same kind for the last kept one.
  Candidate junction(const Candidate& kept, const Candidate& rejected) const {
    if (!same_kind(kept.gen, rejected.gen)) return kept;
    Generator a = kept.gen, b = rejected.gen;
    Candidate best = kept;
    for (int i = 0; i < 32; ++i) {  // the gap shrinks to 2^-32 of a reference step
      const Generator g = between(a, b, 0.5);
      const Candidate c = make(g, true);
      if (c.kept) {
        a = g;
        best = c;
      } else {
        b = g;
      }
    }
    return best;
  }

  const Target& target_;
  Vec2 pursuer_;
  double gamma_;
  double capture_radius_;
  double tolerance_;
  BarrierWarmStart::Store* warm_;  // nullptr: no warm start
};

struct Piece {
  std::vector<Candidate> run;
  bool closed = false;
};

// Cuts a cyclic candidate list into maximal kept runs, each extended by its junctions.
void cut_into_pieces(const Builder& b, const std::vector<Candidate>& all, std::vector<Piece>& pieces) {
  const int n = static_cast<int>(all.size());
  const int first_rejected = static_cast<int>(
      std::find_if(all.begin(), all.end(), [](const Candidate& c) { return !c.kept; }) - all.begin());
  if (first_rejected == n) {
    pieces.push_back({all, true});
    return;
  }
  Piece current;
  for (int step = 1; step <= n; ++step) {
    const int i = (first_rejected + step) % n;
    const Candidate& c = all[i];
    const Candidate& prev = all[(i + n - 1) % n];
    if (c.kept) {
      if (current.run.empty()) current.run.push_back(b.junction(c, prev));
      current.run.push_back(c);
    } else if (!current.run.empty()) {
      current.run.push_back(b.junction(prev, c));
      pieces.push_back(std::move(current));
      current = {};
    }
  }
  if (!current.run.empty()) pieces.push_back(std::move(current));
}

// Chains open pieces into loops, each time taking the piece whose start is nearest the end.
std::vector<std::vector<Candidate>> stitch(std::vector<Piece> pieces) {
  std::vector<std::vector<Candidate>> loops;
  std::vector<Piece> open;
  for (auto& p : pieces) {
    if (p.closed) loops.push_back(std::move(p.run));
    else open.push_back(std::move(p));
  }
  while (!open.empty()) {
    std::vector<Candidate> loop = std::move(open.back().run);
    open.pop_back();
    for (;;) {
      const Vec2 end = loop.back().point;
      double gap_to_close = (end - loop.front().point).norm();
      int best = -1;
      double best_gap = std::numeric_limits<double>::infinity();
      for (int i = 0; i < static_cast<int>(open.size()); ++i) {
        const double gap = (open[i].run.front().point - end).norm();
        if (gap < best_gap) {
          best_gap = gap;
          best = i;
        }
      }
      if (best < 0 || gap_to_close <= best_gap) break;
      loop.insert(loop.end(), open[best].run.begin(), open[best].run.end());
      open.erase(open.begin() + best);
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

double loop_length(const std::vector<Candidate>& loop) {
  double length = 0.0;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    length += (loop[(i + 1) % loop.size()].point - loop[i].point).norm();
  }
  return length;
}

// `count` points at nearly equal arc length: the generator parameter is interpolated between
// neighbouring candidates of the same kind and the point recomputed exactly, so every output
// point is a true image of the closed form.
std::vector<Vec2> resample(const Builder& b, const std::vector<Candidate>& loop, int count) {
  const std::size_t n = loop.size();
  std::vector<double> arc(n + 1, 0.0);
  for (std::size_t i = 0; i < n; ++i) arc[i + 1] = arc[i] + (loop[(i + 1) % n].point - loop[i].point).norm();
  std::vector<Vec2> out;
  out.reserve(count);
  for (int k = 0; k < count; ++k) {
    const double target_length = arc[n] * k / count;
    const std::size_t i = std::min<std::size_t>(
        static_cast<std::size_t>(std::upper_bound(arc.begin(), arc.end(), target_length) - arc.begin()) - 1, n - 1);
    const Candidate& a = loop[i];
    const Candidate& c = loop[(i + 1) % n];
    const double span = arc[i + 1] - arc[i];
    const double f = span > 0.0 ? (target_length - arc[i]) / span : 0.0;
    if (f == 0.0 || !same_kind(a.gen, c.gen)) {
      out.push_back(f < 0.5 ? a.point : c.point);
      continue;
    }
    out.push_back(b.make(between(a.gen, c.gen, f), false).point);
  }
  return out;
}

}  // namespace

std::vector<Vec2> BarrierCurve::points() const {
  std::vector<Vec2> all;
  for (const auto& l : loops) all.insert(all.end(), l.begin(), l.end());
  return all;
}

BarrierCurve barrier_curve(const Target& target, const Vec2& pursuer, double gamma, int points) {
  return barrier_curve(target, pursuer, gamma, points, 0.0);
}

namespace {

BarrierCurve build(const Target& target, const Vec2& pursuer, double gamma, int points, double capture_radius,
                   BarrierWarmStart::Store* warm) {
  if (points < 8) throw Error("barrier curve needs at least 8 points, got " + std::to_string(points));
  validate_capture_radius(capture_radius);
  if (warm != nullptr) warm->start(target);
  const Builder b(target, pursuer, gamma, capture_radius, warm);
  std::vector<std::vector<Candidate>> candidates;
  double length = 0.0;  // of the kept candidates' polylines: short of the curve's, never over
  for (int k = 0; k < static_cast<int>(target.boundary().size()); ++k) {
    candidates.push_back(b.curve_candidates(k));
    const auto& c = candidates.back();
    for (std::size_t i = 0; i < c.size(); ++i) {
      const Candidate& next = c[(i + 1) % c.size()];
      if (c[i].kept && next.kept) length += (next.point - c[i].point).norm();
    }
  }
  // docs/math.md, "The barrier curve's sampling and gap bound"; the common case, a
  // smooth target sampled evenly, needs few new candidates.
  int budget = 8 * points;
  std::vector<Piece> pieces;
  for (const auto& c : candidates) cut_into_pieces(b, b.refined(c, length / points, budget), pieces);
  const std::vector<std::vector<Candidate>> loops = stitch(std::move(pieces));
  double total = 0.0;
  for (const auto& l : loops) total += loop_length(l);
  BarrierCurve out;
  int remaining = points;
  for (std::size_t i = 0; i < loops.size(); ++i) {
    const int count = i + 1 == loops.size()
                          ? remaining
                          : std::max(3, static_cast<int>(std::lround(points * loop_length(loops[i]) / total)));
    remaining -= count;
    if (count >= 3) out.loops.push_back(resample(b, loops[i], count));
  }
  return out;
}

}  // namespace

BarrierCurve barrier_curve(const Target& target, const Vec2& pursuer, double gamma, int points, double capture_radius) {
  return build(target, pursuer, gamma, points, capture_radius, nullptr);
}

BarrierCurve barrier_curve(const Target& target, const Vec2& pursuer, double gamma, int points, double capture_radius,
                           BarrierWarmStart& warm) {
  std::lock_guard lock(warm.store_->mutex);
  return build(target, pursuer, gamma, points, capture_radius, warm.store_.get());
}

}  // namespace tptdg
