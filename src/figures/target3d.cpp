#include "target3d.hpp"

#include "view3d.hpp"

namespace tptdg::figures {

std::vector<render::GlPolyline> target_outlines(const Target& target, double z,
                                                const render::Style& style) {
  const render::Look& look = style.role("target");
  std::vector<render::GlPolyline> out;
  for (const auto& curve : target.boundary()) {
    render::GlPolyline line;
    for (const auto& s : curve->reference()) line.points.emplace_back(s.point.x(), s.point.y(), z);
    line.closed = true;
    line.color = gl_color(look.stroke.value_or(render::Color{}));
    line.width_px = look.width_pt;
    render::GlColor faded = line.color;
    faded.a *= 0.5f;
    line.hidden_color = faded;
    out.push_back(std::move(line));
  }
  return out;
}

render::GlMesh target_patch(const Target& target, double z, const render::GlColor& color) {
  render::GlMesh mesh;
  for (const auto& curve : target.boundary()) {
    const auto& ref = curve->reference();
    Vec2 centroid = Vec2::Zero();
    for (const auto& s : ref) centroid += s.point;
    centroid /= static_cast<double>(ref.size());
    const auto first = static_cast<std::uint32_t>(mesh.positions.size());
    mesh.positions.emplace_back(centroid.x(), centroid.y(), z);
    for (const auto& s : ref) mesh.positions.emplace_back(s.point.x(), s.point.y(), z);
    const auto n = static_cast<std::uint32_t>(ref.size());
    for (std::uint32_t k = 0; k < n; ++k) {
      mesh.triangles.insert(mesh.triangles.end(), {first, first + 1 + k, first + 1 + (k + 1) % n});
    }
  }
  mesh.color = color;
  mesh.lit = false;
  return mesh;
}

}  // namespace tptdg::figures
