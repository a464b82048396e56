#pragma once
// Independent dense references for boundary and barrier curves, built from closed forms only
// (nothing of the solver but Vec2): boundaries sampled densely both by position and by normal
// angle, so that a fast-turning tip or corner is as well covered as a long flat side, and the
// barrier curve as their image, each point found by bisection on its defining equation.

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "tptdg/vec2.hpp"

namespace brute_force {

using tptdg::Vec2;

inline std::string number(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

/// The same shapes as expressions h(x, y) for make_expression_target.
/// ((c x + s y) / a)^2 + ((c y - s x) / b)^2 - 1: the ellipse rotated by `degrees`.
inline std::string ellipse_expression(double a, double b, double degrees) {
  const double t = degrees * std::numbers::pi / 180.0;
  const std::string c = number(std::cos(t)), s = number(std::sin(t));
  return "((" + c + "*x + " + s + "*y)/" + number(a) + ")^2 + ((" + c + "*y - " + s + "*x)/" + number(b) + ")^2 - 1";
}

/// |u|^p + |v|^p - 1 in coordinates (u, v) rotated by `degrees`.
inline std::string superellipse_expression(double p, double degrees) {
  const double t = degrees * std::numbers::pi / 180.0;
  const std::string c = number(std::cos(t)), s = number(std::sin(t));
  return "abs(" + c + "*x + " + s + "*y)^" + number(p) + " + abs(" + c + "*y - " + s + "*x)^" + number(p) + " - 1";
}

/// The largest signed distance to the edge lines of a convex polygon (vertices counter-clockwise),
/// the maximum written with nested abs: max(a, b) = (a + b + abs(a - b)) / 2, taken pairwise (a
/// balanced tree: each level doubles the text, so a chain over eight edges would pass the
/// expression-length limit).
inline std::string polygon_expression(const std::vector<Vec2>& vertices) {
  std::vector<std::string> terms;
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const Vec2 e = vertices[(i + 1) % vertices.size()] - vertices[i];
    const Vec2 n = Vec2(e.y(), -e.x()).normalized();
    terms.push_back("(" + number(n.x()) + "*x + " + number(n.y()) + "*y - " + number(n.dot(vertices[i])) + ")");
  }
  while (terms.size() > 1) {
    std::vector<std::string> next;
    for (std::size_t i = 0; i + 1 < terms.size(); i += 2) {
      const std::string& a = terms[i];
      const std::string& b = terms[i + 1];
      next.push_back("((" + a + " + " + b + " + abs(" + a + " - " + b + "))/2)");
    }
    if (terms.size() % 2 == 1) next.push_back(terms.back());
    terms = std::move(next);
  }
  return terms.front();
}

/// A closed convex boundary, counter-clockwise, as points with outward unit normals.
struct DenseBoundary {
  std::vector<Vec2> points;
  std::vector<Vec2> normals;
};

inline Vec2 rotated(const Vec2& v, double degrees) {
  const double a = degrees * std::numbers::pi / 180.0;
  return {std::cos(a) * v.x() - std::sin(a) * v.y(), std::sin(a) * v.x() + std::cos(a) * v.y()};
}

// Merges samples of one convex curve round the origin into counter-clockwise order.
inline DenseBoundary sorted_by_angle(DenseBoundary b) {
  std::vector<std::size_t> order(b.points.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  const auto angle = [&](std::size_t i) { return std::atan2(b.points[i].y(), b.points[i].x()); };
  std::sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return angle(i) < angle(j); });
  DenseBoundary out;
  for (const std::size_t i : order) {
    out.points.push_back(b.points[i]);
    out.normals.push_back(b.normals[i]);
  }
  return out;
}

/// The superellipse |x|^p + |y|^p = 1 (p > 1), rotated: n points evenly in the polar angle
/// (r = (|cos|^p + |sin|^p)^(-1/p), for the flat sides of a large p) and n evenly in the normal's
/// angle (the point with normal (nx, ny) is k (nx^(1/(p-1)), ny^(1/(p-1))) by quadrant symmetry,
/// for the corners of a large p and the axis points of a small one).
inline DenseBoundary superellipse(double p, double degrees, int n) {
  DenseBoundary b;
  const auto signed_pow = [](double v, double e) { return std::copysign(std::pow(std::abs(v), e), v); };
  for (int i = 0; i < n; ++i) {
    const double t = 2.0 * std::numbers::pi * (i + 0.5) / n;
    const Vec2 m(std::cos(t), std::sin(t));
    const Vec2 z = std::pow(std::pow(std::abs(m.x()), p) + std::pow(std::abs(m.y()), p), -1.0 / p) * m;
    b.points.push_back(z);
    b.normals.push_back(Vec2(signed_pow(z.x(), p - 1.0), signed_pow(z.y(), p - 1.0)).normalized());
    const Vec2 w(signed_pow(m.x(), 1.0 / (p - 1.0)), signed_pow(m.y(), 1.0 / (p - 1.0)));
    const double k = std::pow(std::pow(std::abs(w.x()), p) + std::pow(std::abs(w.y()), p), -1.0 / p);
    b.points.push_back(k * w);
    b.normals.push_back(m);
  }
  for (std::size_t i = 0; i < b.points.size(); ++i) {
    b.points[i] = rotated(b.points[i], degrees);
    b.normals[i] = rotated(b.normals[i], degrees);
  }
  return sorted_by_angle(b);
}

/// The ellipse with semi-axes a, b rotated by `degrees`: a superellipse of p = 2, stretched.
inline DenseBoundary ellipse(double a, double b, double degrees, int n) {
  DenseBoundary out;
  for (int i = 0; i < n; ++i) {
    const double t = 2.0 * std::numbers::pi * (i + 0.5) / n;
    const Vec2 c(std::cos(t), std::sin(t));
    out.points.emplace_back(a * c.x(), b * c.y());  // by position
    out.normals.push_back(Vec2(b * c.x(), a * c.y()).normalized());
    const double scale = std::hypot(a * c.x(), b * c.y());  // by normal: (a^2 nx, b^2 ny) / scale
    out.points.emplace_back(a * a * c.x() / scale, b * b * c.y() / scale);
    out.normals.push_back(c);
  }
  for (std::size_t i = 0; i < out.points.size(); ++i) {
    out.points[i] = rotated(out.points[i], degrees);
    out.normals[i] = rotated(out.normals[i], degrees);
  }
  return sorted_by_angle(out);
}

/// A convex polygon (vertices counter-clockwise): n points along each edge with its normal, and
/// n normals through each vertex's cone.
inline DenseBoundary polygon(const std::vector<Vec2>& vertices, int n) {
  DenseBoundary b;
  const std::size_t m = vertices.size();
  const auto edge_normal = [&](std::size_t i) {
    const Vec2 e = vertices[(i + 1) % m] - vertices[i];
    return Vec2(e.y(), -e.x()).normalized();
  };
  for (std::size_t i = 0; i < m; ++i) {
    const Vec2 before = edge_normal((i + m - 1) % m), after = edge_normal(i);
    const double turn = std::atan2(before.x() * after.y() - before.y() * after.x(), before.dot(after));
    for (int k = 0; k < n; ++k) {
      b.points.push_back(vertices[i]);
      b.normals.push_back(rotated(before, turn * 180.0 / std::numbers::pi * k / n));
    }
    for (int k = 0; k < n; ++k) {
      b.points.push_back(vertices[i] + (vertices[(i + 1) % m] - vertices[i]) * (static_cast<double>(k) / n));
      b.normals.push_back(after);
    }
  }
  return b;
}

/// The evader position on the barrier generated by boundary point p with outward normal n: the
/// Apollonius centre C = p + d n has radius gamma |C - xP| and the circle touches the target at
/// p, so d = gamma |p + d n - xP|; d - gamma |p + d n - xP| rises from < 0 at d = 0, and is found by
/// bisection. Then xE = (1 - gamma^2) C + gamma^2 xP.
inline Vec2 barrier_point(const Vec2& p, const Vec2& n, const Vec2& pursuer, double gamma) {
  const auto g = [&](double d) { return d - gamma * (p + d * n - pursuer).norm(); };
  double lo = 0.0, hi = 1.0;
  while (g(hi) < 0.0) hi *= 2.0;
  for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (g(mid) < 0.0 ? lo : hi) = mid;
  }
  const Vec2 c = p + 0.5 * (lo + hi) * n;
  return (1.0 - gamma * gamma) * c + gamma * gamma * pursuer;
}

/// The barrier curve of a convex target: the image of every dense boundary sample, in order.
inline std::vector<Vec2> barrier_curve(const DenseBoundary& b, const Vec2& pursuer, double gamma) {
  std::vector<Vec2> out;
  for (std::size_t i = 0; i < b.points.size(); ++i) out.push_back(barrier_point(b.points[i], b.normals[i], pursuer, gamma));
  return out;
}

/// Signed area of a closed polyline (positive counter-clockwise).
inline double area(const std::vector<Vec2>& loop) {
  double twice = 0.0;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const Vec2& a = loop[i];
    const Vec2& b = loop[(i + 1) % loop.size()];
    twice += a.x() * b.y() - a.y() * b.x();
  }
  return 0.5 * twice;
}

/// Distance from p to the nearest segment of any of the closed polylines.
inline double distance_to_polyline(const Vec2& p, const std::vector<std::vector<Vec2>>& loops) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& loop : loops) {
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const Vec2 a = loop[i], b = loop[(i + 1) % loop.size()];
      const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
      best = std::min(best, (a + t * (b - a) - p).norm());
    }
  }
  return best;
}

/// The largest distance from a point of `dense` to the polylines: how much of the curve they miss.
inline double largest_gap(const std::vector<Vec2>& dense, const std::vector<std::vector<Vec2>>& loops) {
  double worst = 0.0;
  for (const Vec2& p : dense) worst = std::max(worst, distance_to_polyline(p, loops));
  return worst;
}

}  // namespace brute_force
