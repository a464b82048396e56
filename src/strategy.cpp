#include "tptdg/strategy.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "tptdg/error.hpp"
#include "tptdg/parse.hpp"
#include "tptdg/format.hpp"

namespace tptdg {
namespace {

const Vec2& own(Role role, const GameState& s) { return role == Role::pursuer ? s.pursuer : s.evader; }
const Vec2& other(Role role, const GameState& s) { return role == Role::pursuer ? s.evader : s.pursuer; }

// The pursuer's heading to meet the evader within the step, if it can: the evader holds its
// control over the step, so the meeting point solves |d0 + t w| = vP t (d0 = xE - xP, w the
// evader's velocity) for the positive t. Heading there the distance falls linearly to zero: no
// overshoot past the evader and back.
std::optional<Vec2> interception(const GameState& s, const DecisionContext& c) {
  const Vec2 d0 = s.evader - s.pursuer;
  const Vec2 w = c.speeds.evader * c.evader_control;
  const double vp = c.speeds.pursuer;
  const double a = vp * vp - w.squaredNorm(), b = d0.dot(w), d2 = d0.squaredNorm();
  // At equal speeds (a = 0 to rounding) an evader moving away (b > 0) is never met.
  if (b > 0.0 && !(a > 0.0)) return std::nullopt;
  const double root = std::sqrt(std::max(0.0, b * b + a * d2));
  const double t = b > 0.0 ? (b + root) / a : d2 / (root - b);  // the positive root, no cancellation
  if (!(t <= c.dt)) return std::nullopt;
  return unit_or_zero(d0 + t * w);
}

class Optimal final : public Strategy {
 public:
  explicit Optimal(Role role) : role_(role) {}
  Vec2 control(const GameState& state, const DecisionContext& c) const override {
    if (role_ == Role::pursuer) {
      if (const auto meet = interception(state, c)) return *meet;
    }
    const GameSolution& s = c.solution();
    return role_ == Role::pursuer ? s.u_pursuer : s.u_evader;
  }
  std::string name() const override { return "optimal"; }
  bool needs_solution() const override { return true; }

 private:
  Role role_;
};

// Towards the other player (pure pursuit) or straight away from them (pure evasion).
class Chase final : public Strategy {
 public:
  Chase(Role role, double sign, std::string name) : role_(role), sign_(sign), name_(std::move(name)) {}
  Vec2 control(const GameState& s, const DecisionContext& c) const override {
    if (role_ == Role::pursuer) {
      if (const auto meet = interception(s, c)) return *meet;
    }
    return sign_ * unit_or_zero(other(role_, s) - own(role_, s));
  }
  std::string name() const override { return name_; }

 private:
  Role role_;
  double sign_;
  std::string name_;
};

// Towards a fixed point, arriving exactly: the last step uses only the speed it needs.
class Straight final : public Strategy {
 public:
  Straight(Role role, Vec2 goal, std::string name) : role_(role), goal_(goal), name_(std::move(name)) {}
  Vec2 control(const GameState& s, const DecisionContext& c) const override {
    const Vec2 d = goal_ - own(role_, s);
    const double reach = (role_ == Role::pursuer ? c.speeds.pursuer : c.speeds.evader) * c.dt;
    const double n = d.norm();
    return n > 0.0 ? Vec2(d / std::max(n, reach)) : Vec2::Zero();
  }
  std::string name() const override { return name_; }

 private:
  Role role_;
  Vec2 goal_;
  std::string name_;
};

}  // namespace

std::unique_ptr<Strategy> make_strategy(Role role, const std::string& name) {
  const bool pursuer = role == Role::pursuer;
  if (name == "optimal") return std::make_unique<Optimal>(role);
  if (pursuer && name == "pure-pursuit") return std::make_unique<Chase>(role, 1.0, name);
  if (!pursuer && name == "pure-evasion") return std::make_unique<Chase>(role, -1.0, name);
  if (name.rfind("straight:", 0) == 0) return std::make_unique<Straight>(role, parse_point_argument(name.substr(9), "strategy " + name), name);
  throw Error(std::string("unknown ") + (pursuer ? "pursuer" : "evader") + " strategy " + quote_input(name) + "; use " +
              (pursuer ? "optimal, pure-pursuit or straight:X,Y" : "optimal, pure-evasion or straight:X,Y"));
}

}  // namespace tptdg
