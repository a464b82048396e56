#include "tptdg/capture_radius.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "golden_section.hpp"
#include "tptdg/error.hpp"
#include "tptdg/format.hpp"

namespace tptdg {
namespace {

// B at a point k of the capture circle, with the direction in which B grows fastest as k moves
// (docs/math.md, "Capture radius"): grad_k B is parallel to x*(k) - k, x*(k) = P + B u the point
// of k's Apollonius circle nearest the target (when C lies in the target, B = -R and it grows
// towards xE).
struct CirclePoint {
  double theta = 0.0;
  Vec2 k;
  DominanceContact contact;
  Vec2 capture_point;  // x*(k)
  double residual = 0.0;  // signed angle from k - xP to grad_k B: 0 at a maximum on the circle
};

class CaptureCircle {
 public:
  CaptureCircle(const Target& target, const Vec2& pursuer, const Vec2& evader, double gamma, double l)
      : target_(target), pursuer_(pursuer), evader_(evader), gamma_(gamma), l_(l) {}

  CirclePoint at(double theta) const {
    CirclePoint p;
    p.theta = theta;
    const Vec2 w(std::cos(theta), std::sin(theta));
    p.k = pursuer_ + l_ * w;
    p.contact = dominance_contact(target_, p.k, evader_, gamma_);
    p.capture_point = capture_point_of(p.k, p.contact);
    const Vec2 ascent = p.contact.centre_inside ? Vec2(evader_ - p.k) : Vec2(p.capture_point - p.k);
    p.residual = std::atan2(cross(w, ascent), w.dot(ascent));
    return p;
  }

  Vec2 capture_point_of(const Vec2& k, const DominanceContact& c) const {
    if (c.centre_inside) return c.point;
    return c.point + c.barrier * apollonius_direction(c.point, k, evader_, gamma_);
  }

 private:
  const Target& target_;
  Vec2 pursuer_, evader_;
  double gamma_, l_;
};

double angle_of(const Vec2& v) { return std::atan2(v.y(), v.x()); }

// A stationary point of B on the circle of the maximum's kind, by the secant method on the
// residual from theta0 (its first step the fixed-point step theta + residual), safeguarded by
// bisection once the residual has changed sign. Unset if it does not converge.
std::optional<CirclePoint> local_maximum(const CaptureCircle& circle, double theta0) {
  constexpr double k_residual = 1e-13, k_step = 1e-14;
  CirclePoint a = circle.at(theta0);
  if (std::abs(a.residual) <= k_residual) return a;
  CirclePoint b = circle.at(theta0 + a.residual);
  std::optional<std::pair<double, double>> bracket;  // {residual > 0 side, residual < 0 side}
  for (int i = 0; i < 40; ++i) {
    if (std::abs(b.residual) <= k_residual) return b;
    // Steps at rounding: converged if the residual is small (a bracket can also close on the
    // jump of the residual from pi to -pi, which is no maximum).
    if (std::abs(b.theta - a.theta) <= k_step) return std::abs(b.residual) <= 1e-8 ? std::optional(b) : std::nullopt;
    if ((a.residual > 0.0) != (b.residual > 0.0)) {
      bracket = a.residual > 0.0 ? std::pair{a.theta, b.theta} : std::pair{b.theta, a.theta};
    }
    double next = b.residual == a.residual ? b.theta + b.residual
                                            : b.theta - b.residual * (b.theta - a.theta) / (b.residual - a.residual);
    next = std::clamp(next, b.theta - 0.5 * std::numbers::pi, b.theta + 0.5 * std::numbers::pi);
    if (bracket) {
      const double lo = std::min(bracket->first, bracket->second), hi = std::max(bracket->first, bracket->second);
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    }
    a = b;
    b = circle.at(next);
    if (bracket) {
      // Keep the bracket around the sign change of the residual.
      if (b.residual > 0.0) bracket->first = b.theta; else bracket->second = b.theta;
    }
  }
  return std::nullopt;
}

// The best of 64 equally spaced points of the circle, refined by golden section between its
// neighbours: the fallback when the secant method fails or the sign is not yet proven.
CirclePoint scanned_maximum(const CaptureCircle& circle) {
  constexpr int k_samples = 64;
  const double step = 2.0 * std::numbers::pi / k_samples;
  int best = 0;
  double best_value = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < k_samples; ++i) {
    const double v = circle.at(i * step).contact.barrier;
    if (v > best_value) {
      best_value = v;
      best = i;
    }
  }
  const auto minus_b = [&](double theta) { return -circle.at(theta).contact.barrier; };
  const CirclePoint refined = circle.at(golden_section_minimum(minus_b, (best - 1) * step, (best + 1) * step));
  return refined.contact.barrier >= best_value ? refined : circle.at(best * step);
}

}  // namespace

double oval_radius(const Vec2& u, const Vec2& pursuer, const Vec2& evader, double gamma, double l) {
  const Vec2 d = evader - pursuer;
  const double a = (1.0 - gamma) * (1.0 + gamma);
  const double half_b = gamma * (l - gamma * u.dot(d));
  const double c = gamma * gamma * (d.squaredNorm() - l * l);
  const double root = std::sqrt(half_b * half_b + a * c);
  // The positive root of a s^2 + 2 half_b s - c = 0, in the form without cancellation.
  if (half_b > 0.0) return c / (half_b + root);
  if (a == 0.0) return std::numeric_limits<double>::infinity();
  return (root - half_b) / a;
}

std::vector<Vec2> dominance_oval(const Vec2& pursuer, const Vec2& evader, double gamma, double l, int points) {
  std::vector<Vec2> out;
  out.reserve(static_cast<std::size_t>(points));
  for (int i = 0; i < points; ++i) {
    const double theta = 2.0 * std::numbers::pi * i / points;
    const Vec2 u(std::cos(theta), std::sin(theta));
    out.push_back(evader + oval_radius(u, pursuer, evader, gamma, l) * u);
  }
  return out;
}

void validate_capture_radius(double l) {
  if (!(std::isfinite(l) && l >= 0.0)) {
    throw Error("capture radius must be a finite number >= 0, got " + format_number(l) + "; use 0 for point capture");
  }
}

void validate_capture_radius(double l, const Vec2& pursuer, const Vec2& evader) {
  validate_capture_radius(l);
  const double d = (evader - pursuer).norm();
  if (d <= l) {
    throw Error("capture radius " + format_number(l) + " covers the evader (|xE - xP| = " + format_number(d) +
                "): it is captured before the game starts; use a radius below " + format_number(d) +
                " or move the players apart");
  }
}

CaptureContact capture_contact(const Target& target, const Vec2& pursuer, const Vec2& evader, double gamma, double l) {
  if (l > 0.0 && (evader - pursuer).norm() <= l) {
    // Captured: the oval has shrunk to xE, and B_l to its limit dist(xE, Omega).
    const Projection p = target.project(evader);
    return {p.distance, evader, {p.point, p.distance, p.inside}, evader, true};
  }
  const CaptureCircle circle(target, pursuer, evader, gamma, l);
  const DominanceContact at_pursuer = dominance_contact(target, pursuer, evader, gamma);
  const Vec2 start = circle.capture_point_of(pursuer, at_pursuer);
  if (l == 0.0) return {at_pursuer.barrier, pursuer, at_pursuer, start, true};
  // The maximum for small l lies near the direction of the point-capture x*.
  const Vec2 ascent = at_pursuer.centre_inside ? Vec2(evader - pursuer) : Vec2(start - pursuer);
  std::optional<CirclePoint> best = local_maximum(circle, angle_of(ascent));
  // B_l > 0: some Apollonius disk holding the oval misses the target, so the oval does; <= 0:
  // proven once a point of the target is found inside the oval (the evader runs straight there).
  const auto proven = [&](const CirclePoint& p) {
    return p.contact.barrier > 0.0 || oval_margin(p.contact.point, pursuer, evader, gamma, l) <= 0.0;
  };
  bool certified = best && proven(*best);
  if (!certified) {
    const CirclePoint scanned = scanned_maximum(circle);
    if (!best || scanned.contact.barrier > best->contact.barrier) best = scanned;
    certified = proven(*best);
  }
  return {best->contact.barrier, best->k, best->contact, best->capture_point, certified};
}

std::optional<Vec2> capture_barrier_point(const Vec2& p, const Vec2& n, const Vec2& pursuer, double gamma, double l) {
  const Vec2 from_pursuer = p - pursuer;
  const double reach = from_pursuer.norm() - l;
  if (!(reach > 0.0)) return std::nullopt;
  const Vec2 ep = from_pursuer / from_pursuer.norm();
  const double c = gamma * ep.dot(n);
  const double lambda = c + std::sqrt(c * c + (1.0 - gamma) * (1.0 + gamma));
  if (!(lambda > 0.0)) return std::nullopt;  // gamma = 1 with the pursuer in front of the tangent
  return Vec2(p - gamma * reach * (gamma * ep - lambda * n));
}

}  // namespace tptdg
