#pragma once
/// \file
/// What the game needs from a target set Omega = { z : h(z) <= 0 } in R^D, whatever the
/// dimension: h with derivatives, the global nearest point, support points, a size, an interior
/// point, a description and what the load-time checks found. The 2-D Target adds its boundary
/// curves; 3-D targets (tptdg/target3.hpp) their surface.

#include <optional>
#include <string>
#include <vector>

#include "tptdg/jet.hpp"

namespace tptdg {

/// The nearest point of the target to a query point.
template <int D>
struct ProjectionOf {
  Vec<D> point;           ///< nearest point of Omega (the query itself when inside)
  double distance = 0.0;  ///< |point - query|; 0 inside
  bool inside = false;    ///< the query point lies in Omega (h <= 0)
};
using Projection = ProjectionOf<2>;

/// A support point of Omega in a unit direction n: a point p of Omega with
/// n . p = sigma(n) = max over Omega of n . z (the support function).
template <int D>
struct SupportOf {
  Vec<D> point;
  double value = 0.0;  ///< sigma(n)
};
using Support = SupportOf<2>;

/// How an expression target is loaded (in the plane, D = 2, or in space).
template <int D>
struct TargetOptionsOf {
  /// A point with h < 0, used instead of searching for one.
  std::optional<Vec<D>> interior_point;
  /// Turn the non-convexity and singular-boundary warnings into errors.
  bool strict = false;
  /// Known properties the user acknowledges (a scenario's `target: {accept: [...]}`): their
  /// warnings move to accepted_warnings(), are not printed, and do not fail under `strict`.
  bool accept_non_convex = false;  ///< "non-convex"
  bool accept_non_smooth = false;  ///< "non-smooth"
};

/// A compact target set in R^D. Built once (with its checks), then immutable and safe to share
/// between threads. Lengths are in scenario units.
template <int D>
class TargetSet {
 public:
  static constexpr int dimension = D;
  virtual ~TargetSet() = default;

  /// h(z): negative inside, zero on the boundary, positive outside.
  virtual double h(const Vec<D>& z) const = 0;
  /// h with its exact gradient and Hessian.
  virtual JetOf<D> jet(const Vec<D>& z) const = 0;
  /// h with its gradient; a target whose Hessian costs extra overrides this.
  virtual FirstOrderJetOf<D> first_order_jet(const Vec<D>& z) const {
    const JetOf<D> j = jet(z);
    return {j.value, j.gradient};
  }
  /// The global nearest point of Omega to `c`, exact to about 1e-12 relative to the target size.
  virtual ProjectionOf<D> project(const Vec<D>& c) const = 0;
  /// The support point in the unit direction n.
  virtual SupportOf<D> support(const Vec<D>& n) const = 0;
  /// One line saying what the target is ("circle centre (0, 0) radius 1", "h(x, y) = ...").
  virtual std::string description() const = 0;

  /// A point strictly inside (the main part of) Omega.
  const Vec<D>& interior_point() const { return interior_; }
  /// Diameter of the target.
  double size() const { return size_; }
  /// False when the checks found Omega non-convex or its boundary non-smooth (accepted or not).
  bool is_convex() const { return warnings_.empty() && accepted_warnings_.empty(); }
  /// What the load-time checks found (non-convexity, singular boundary points), one line each,
  /// less what the options accepted.
  const std::vector<std::string>& warnings() const { return warnings_; }
  /// The warnings that the target's options accepted.
  const std::vector<std::string>& accepted_warnings() const { return accepted_warnings_; }

 protected:
  Vec<D> interior_ = Vec<D>::Zero();
  double size_ = 0.0;
  std::vector<std::string> warnings_;
  std::vector<std::string> accepted_warnings_;
};

extern template class TargetSet<2>;
extern template class TargetSet<3>;

}  // namespace tptdg
