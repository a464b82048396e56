#include "tptdg/strategy.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "tptdg/error.hpp"
#include "tptdg/parse.hpp"
#include "tptdg/format.hpp"

namespace tptdg {
namespace {

template <int D>
const Vec<D>& own(Role role, const GameStateOf<D>& s) { return role == Role::pursuer ? s.pursuer : s.evader; }
template <int D>
const Vec<D>& other(Role role, const GameStateOf<D>& s) { return role == Role::pursuer ? s.evader : s.pursuer; }

// The pursuer's heading to meet the evader within the step, if it can: the evader holds its
// control over the step, so the meeting point solves |d0 + t w| = vP t (d0 = xE - xP, w the
// evader's velocity) for the positive t. Heading there the distance falls linearly to zero: no
// overshoot past the evader and back.
template <int D>
std::optional<Vec<D>> interception(const GameStateOf<D>& s, const DecisionContextOf<D>& c) {
  const Vec<D> d0 = s.evader - s.pursuer;
  const Vec<D> w = c.speeds.evader * c.evader_control;
  const double vp = c.speeds.pursuer;
  const double a = vp * vp - w.squaredNorm(), b = d0.dot(w), d2 = d0.squaredNorm();
  // At equal speeds (a = 0 to rounding) an evader moving away (b > 0) is never met.
  if (b > 0.0 && !(a > 0.0)) return std::nullopt;
  const double root = std::sqrt(std::max(0.0, b * b + a * d2));
  const double t = b > 0.0 ? (b + root) / a : d2 / (root - b);  // the positive root, no cancellation
  if (!(t <= c.dt)) return std::nullopt;
  return unit_or_zero<D>(d0 + t * w);
}

template <int D>
class Optimal final : public StrategyOf<D> {
 public:
  explicit Optimal(Role role) : role_(role) {}
  Vec<D> control(const GameStateOf<D>& state, const DecisionContextOf<D>& c) const override {
    if (role_ == Role::pursuer) {
      if (const auto meet = interception(state, c)) return *meet;
    }
    const GameSolutionOf<D>& s = c.solution();
    return role_ == Role::pursuer ? s.u_pursuer : s.u_evader;
  }
  std::string name() const override { return "optimal"; }
  bool needs_solution() const override { return true; }

 private:
  Role role_;
};

// Towards the other player (pure pursuit) or straight away from them (pure evasion).
template <int D>
class Chase final : public StrategyOf<D> {
 public:
  Chase(Role role, double sign, std::string name) : role_(role), sign_(sign), name_(std::move(name)) {}
  Vec<D> control(const GameStateOf<D>& s, const DecisionContextOf<D>& c) const override {
    if (role_ == Role::pursuer) {
      if (const auto meet = interception(s, c)) return *meet;
    }
    return sign_ * unit_or_zero<D>(other(role_, s) - own(role_, s));
  }
  std::string name() const override { return name_; }

 private:
  Role role_;
  double sign_;
  std::string name_;
};

// Towards a fixed point, arriving exactly: the last step uses only the speed it needs.
template <int D>
class Straight final : public StrategyOf<D> {
 public:
  Straight(Role role, Vec<D> goal, std::string name) : role_(role), goal_(goal), name_(std::move(name)) {}
  Vec<D> control(const GameStateOf<D>& s, const DecisionContextOf<D>& c) const override {
    const Vec<D> d = goal_ - own(role_, s);
    const double reach = (role_ == Role::pursuer ? c.speeds.pursuer : c.speeds.evader) * c.dt;
    const double n = d.norm();
    return n > 0.0 ? Vec<D>(d / std::max(n, reach)) : Vec<D>::Zero();
  }
  std::string name() const override { return name_; }

 private:
  Role role_;
  Vec<D> goal_;
  std::string name_;
};

// The point of `straight:...`: X,Y in the plane, X,Y,Z in space; the other count names the fix.
template <int D>
Vec<D> straight_goal(const std::string& name) {
  const std::string coordinates = name.substr(9), what = "strategy " + name;
  if constexpr (D == 2) {
    if (std::count(coordinates.begin(), coordinates.end(), ',') == 2) {
      parse_coordinates_argument(coordinates, what);  // throws for a non-number
      throw Error(what + ": three coordinates in a 2-D scenario; use straight:X,Y");
    }
    return parse_point_argument(coordinates, what);
  } else {
    const std::vector<double> v = parse_coordinates_argument(coordinates, what);
    if (v.size() != 3) throw Error(what + ": two coordinates in a 3-D scenario; use straight:X,Y,Z");
    return {v[0], v[1], v[2]};
  }
}

}  // namespace

template <int D>
std::unique_ptr<StrategyOf<D>> make_strategy(Role role, const std::string& name) {
  const bool pursuer = role == Role::pursuer;
  if (name == "optimal") return std::make_unique<Optimal<D>>(role);
  if (pursuer && name == "pure-pursuit") return std::make_unique<Chase<D>>(role, 1.0, name);
  if (!pursuer && name == "pure-evasion") return std::make_unique<Chase<D>>(role, -1.0, name);
  if (name.rfind("straight:", 0) == 0) return std::make_unique<Straight<D>>(role, straight_goal<D>(name), name);
  const std::string straight = D == 3 ? "straight:X,Y,Z" : "straight:X,Y";
  throw Error(std::string("unknown ") + (pursuer ? "pursuer" : "evader") + " strategy " + quote_input(name) + "; use " +
              (pursuer ? "optimal, pure-pursuit or " : "optimal, pure-evasion or ") + straight);
}

template std::unique_ptr<StrategyOf<2>> make_strategy<2>(Role, const std::string&);
template std::unique_ptr<StrategyOf<3>> make_strategy<3>(Role, const std::string&);

}  // namespace tptdg
