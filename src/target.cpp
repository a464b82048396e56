#include "tptdg/target.hpp"

#include "curve_projection.hpp"

namespace tptdg {

template class TargetSet<2>;
template class TargetSet<3>;

Target::~Target() = default;

Projection Target::project(const Vec2& c) const { return project_onto_boundary(*this, c); }

std::vector<Vec2> Target::nearest_points(const Vec2& c, double tolerance) const {
  if (is_convex()) return {project(c).point};
  return nearest_points_of_boundary(*this, c, tolerance);
}

Support Target::support(const Vec2& n) const { return support_of_boundary(*this, n); }

void Target::finish_construction() {
  Vec2 lo = boundary_.front()->reference().front().point, hi = lo;
  for (const auto& curve : boundary_) {
    for (const auto& r : curve->reference()) {
      lo = lo.cwiseMin(r.point);
      hi = hi.cwiseMax(r.point);
    }
  }
  box_ = {lo, hi};
  double diameter = 0.0;
  for (const auto& curve : boundary_) {
    for (const auto& a : curve->samples()) {
      for (const auto& other : boundary_) {
        for (const auto& b : other->samples()) diameter = std::max(diameter, (a.point - b.point).norm());
      }
    }
  }
  size_ = diameter;
}

}  // namespace tptdg
