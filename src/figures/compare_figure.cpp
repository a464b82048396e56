#include "compare_figure.hpp"

namespace tptdg::figures {
namespace {

// A role's colours as a cross marker, so wrong nodes read as marks over the curves.
render::Look cross_of(const render::Look& role) {
  render::Look look = role;
  look.marker = render::Marker::cross;
  look.stroke = role.fill ? role.fill : role.stroke;
  look.fill.reset();
  look.width_pt = 0.8;
  look.marker_size_pt = 3.5;
  return look;
}

}  // namespace

render::Figure compare_figure(const CompareFigureData& d, const render::Style& style) {
  render::Panel panel;
  panel.x_label = "<i>x</i><sub>E</sub>";
  panel.y_label = "<i>y</i><sub>E</sub>";
  panel.bounds = d.box;
  render::Scene& s = panel.scene;
  bool first = true;
  for (const auto& curve : d.target.boundary()) {
    std::vector<Vec2> points;
    for (const auto& sample : curve->reference()) points.push_back(sample.point);
    s.add_path(std::move(points), true, style.role("target"), {first ? "Target" : "", 0});
    first = false;
  }
  first = true;
  for (const auto& loop : d.barrier.loops) {
    s.add_path(loop, true, style.role("barrier"), {first ? "Exact barrier" : "", 1});
    first = false;
  }
  const render::Look pursuer_cross = cross_of(style.role("capture_point"));
  const render::Look evader_cross = cross_of(style.role("attack_point"));
  // The legend shows each series once: its first marker carries the label.
  for (std::size_t i = 0; i < d.wrongly_pursuer.size(); ++i) {
    s.add_marker(d.wrongly_pursuer[i], pursuer_cross, {i == 0 ? "Wrong: pursuer named, evader wins" : "", 2});
  }
  for (std::size_t i = 0; i < d.wrongly_evader.size(); ++i) {
    s.add_marker(d.wrongly_evader[i], evader_cross, {i == 0 ? "Wrong: evader named, pursuer wins" : "", 3});
  }
  s.add_marker(d.pursuer, style.role("pursuer_start"), {"Pursuer (fixed)", 4});
  render::Figure fig;
  fig.panels.push_back(std::move(panel));
  fig.caption = d.caption;
  return fig;
}

}  // namespace tptdg::figures
