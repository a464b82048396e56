// A convex polygon given by its vertices: h is the largest signed distance to the edge lines, the
// projection is the nearest point of the nearest edge (exact), and every vertex is a corner whose
// normal cone spans the normals of its two edges.

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

#include "tptdg/error.hpp"
#include "tptdg/format.hpp"
#include "tptdg/limits.hpp"
#include "tptdg/target.hpp"

namespace tptdg {
namespace {

// Counter-clockwise vertices with each edge's outward normal and its line's offset: the edge from
// vertex i to i + 1 lies on n_i . z = c_i, and the polygon is max_i (n_i . z - c_i) <= 0.
struct Edges {
  std::vector<Vec2> vertices, normals;
  std::vector<double> offsets, lengths;
};

Edges edges_of(const std::vector<Vec2>& ccw) {
  Edges e;
  e.vertices = ccw;
  const std::size_t n = ccw.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 d = ccw[(i + 1) % n] - ccw[i];
    const Vec2 normal = Vec2(d.y(), -d.x()).normalized();
    e.normals.push_back(normal);
    e.offsets.push_back(normal.dot(ccw[i]));
    e.lengths.push_back(d.norm());
  }
  return e;
}

// The boundary by arc length: s = 0 at the first vertex, each edge a share of [0, 1) in
// proportion to its length, the edge's normal along it.
class PolygonCurve final : public BoundaryCurve {
 public:
  explicit PolygonCurve(Edges edges) : edges_(std::move(edges)) {
    double total = 0.0;
    for (const double l : edges_.lengths) total += l;
    starts_.push_back(0.0);
    for (std::size_t i = 0; i + 1 < edges_.lengths.size(); ++i) starts_.push_back(starts_.back() + edges_.lengths[i] / total);
    std::vector<Corner> corners;
    const std::size_t n = edges_.vertices.size();
    for (std::size_t i = 0; i < n; ++i) {
      corners.push_back({starts_[i], edges_.vertices[i], edges_.normals[(i + n - 1) % n], edges_.normals[i]});
    }
    build(std::move(corners));
  }

  BoundaryPoint at(double s) const override {
    s = wrap_parameter(s);
    const std::size_t n = starts_.size();
    const std::size_t i = static_cast<std::size_t>(std::upper_bound(starts_.begin(), starts_.end(), s) - starts_.begin()) - 1;
    const double end = i + 1 < n ? starts_[i + 1] : 1.0;
    const double f = std::clamp((s - starts_[i]) / (end - starts_[i]), 0.0, 1.0);
    const Vec2& a = edges_.vertices[i];
    const Vec2& b = edges_.vertices[(i + 1) % n];
    return {f == 0.0 ? a : Vec2(a + f * (b - a)), edges_.normals[i]};
  }

 private:
  Edges edges_;
  std::vector<double> starts_;  // parameter of each vertex, ascending from 0
};

class PolygonTarget final : public Target {
 public:
  explicit PolygonTarget(const std::vector<Vec2>& ccw) : edges_(edges_of(ccw)) {
    Vec2 mean = Vec2::Zero();
    for (const Vec2& v : ccw) mean += v;
    interior_ = mean / static_cast<double>(ccw.size());
    boundary_.push_back(std::make_unique<PolygonCurve>(edges_));
    finish_construction();
  }

  double h(const Vec2& z) const override { return max_distance(z).value; }
  Jet jet(const Vec2& z) const override {
    const FirstOrderJet f = first_order_jet(z);
    Jet j;
    j.value = f.value;
    j.gradient = f.gradient;
    j.hessian = Mat2::Zero();  // piecewise linear
    return j;
  }
  FirstOrderJet first_order_jet(const Vec2& z) const override {
    const Nearest m = max_distance(z);
    return {m.value, edges_.normals[m.edge]};
  }

  Projection project(const Vec2& c) const override {
    if (h(c) <= 0.0) return {c, 0.0, true};
    double best = std::numeric_limits<double>::infinity();
    Vec2 best_point = c;
    const std::size_t n = edges_.vertices.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2& a = edges_.vertices[i];
      const Vec2 d = edges_.vertices[(i + 1) % n] - a;
      const double t = std::clamp((c - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
      const Vec2 p = t == 1.0 ? edges_.vertices[(i + 1) % n] : Vec2(a + t * d);
      const double d2 = (p - c).squaredNorm();
      if (d2 < best) {
        best = d2;
        best_point = p;
      }
    }
    return {best_point, std::sqrt(best), false};
  }

  // The furthest vertex (the first of equals: along an edge normal the whole edge supports).
  Support support(const Vec2& n) const override {
    Support best{edges_.vertices.front(), n.dot(edges_.vertices.front())};
    for (const Vec2& v : edges_.vertices) {
      if (n.dot(v) > best.value) best = {v, n.dot(v)};
    }
    return best;
  }

  std::string description() const override {
    std::string text = "polygon";
    for (std::size_t i = 0; i < edges_.vertices.size(); ++i) text += (i ? ", " : " ") + format_point(edges_.vertices[i]);
    return text;
  }

 private:
  struct Nearest {
    double value;
    std::size_t edge;
  };
  // The largest signed distance to an edge line and its edge (the first of equals).
  Nearest max_distance(const Vec2& z) const {
    Nearest m{-std::numeric_limits<double>::infinity(), 0};
    for (std::size_t i = 0; i < edges_.normals.size(); ++i) {
      const double v = edges_.normals[i].dot(z) - edges_.offsets[i];
      if (v > m.value) m = {v, i};
    }
    return m;
  }

  Edges edges_;
};

// Whether segments ab and cd cross at a point inside both (not at a shared end).
bool segments_cross(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double abc = cross(b - a, c - a), abd = cross(b - a, d - a);
  const double cda = cross(d - c, a - c), cdb = cross(d - c, b - c);
  return ((abc > 0.0 && abd < 0.0) || (abc < 0.0 && abd > 0.0)) &&
         ((cda > 0.0 && cdb < 0.0) || (cda < 0.0 && cdb > 0.0));
}

// Checks the list and returns it counter-clockwise: at least three distinct vertices, no two
// edges crossing, and every turn the same way and strictly (no straight angle).
std::vector<Vec2> validated_ccw(std::vector<Vec2> v) {
  const std::string what = "target.polygon.vertices";
  const std::size_t n = v.size();
  if (n < 3) {
    throw Error(what + ": a polygon needs at least three vertices, got " + std::to_string(n) +
                "; list its corners in order");
  }
  for (std::size_t i = 0; i < n; ++i) {
    const std::string at = what + "[" + std::to_string(i) + "]";
    if (!is_finite(v[i])) throw Error(at + " must have finite coordinates, got " + format_point(v[i]));
    limits::check_point(v[i], at);
    for (std::size_t j = 0; j < i; ++j) {
      if (v[i] == v[j]) {
        throw Error(what + ": vertices " + std::to_string(j) + " and " + std::to_string(i) +
                    " are the same point " + format_point(v[i]) + "; list each corner once");
      }
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // neighbours through the closing edge
      if (segments_cross(v[i], v[i + 1], v[j], v[(j + 1) % n])) {
        throw Error(what + ": the polygon intersects itself (edges " + std::to_string(i) + " and " +
                    std::to_string(j) + " cross); give the corners of a convex polygon in order round it");
      }
    }
  }
  double area = 0.0;
  for (std::size_t i = 0; i < n; ++i) area += cross(v[i], v[(i + 1) % n]);
  const double orientation = area < 0.0 ? -1.0 : 1.0;
  double winding = 0.0;  // the exterior angles' sum over 2 pi
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 in = v[i] - v[(i + n - 1) % n], out = v[(i + 1) % n] - v[i];
    const double turn = orientation * cross(in.normalized(), out.normalized());
    // A turn within rounding of zero (a vertex on its neighbours' line) is as bad as a reflex one.
    if (!(turn > 1e-12)) {
      throw Error(what + ": the polygon is not convex at vertex " + std::to_string(i) + " " + format_point(v[i]) +
                  (turn >= -1e-12 ? " (it lies on the line of its neighbours)" : "") +
                  "; give the corners of a convex polygon in order (or write the set as an expression)");
    }
    winding += std::atan2(orientation * cross(in, out), in.dot(out)) / (2.0 * std::numbers::pi);
  }
  if (winding > 1.5) {  // a star whose edges only touch: every turn the same way, twice round
    throw Error(what + ": the polygon intersects itself (its edges wind round " +
                format_number(std::round(winding)) + " times); give the corners of a convex polygon in order");
  }
  if (area < 0.0) std::reverse(v.begin(), v.end());
  return v;
}

}  // namespace

std::shared_ptr<const Target> make_polygon_target(const std::vector<Vec2>& vertices) {
  return std::make_shared<PolygonTarget>(validated_ccw(vertices));
}

}  // namespace tptdg
