#include "view3d.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>
#include <stdexcept>

#include "tptdg/error.hpp"
#include "tptdg/render/gl_axes.hpp"
#include "tptdg/render/image.hpp"
#include "tptdg/render/legible_text.hpp"

namespace tptdg::figures {
namespace {

using render::Anchor;
using render::GlBox;
using render::GlView;
using render::Rect;
using render::Vec3;

// Default aspect (height / width) of a 3-D view when only one side or neither is given.
constexpr double k_default_aspect = 0.75;
// Layout passes: each measures the labels of the previous one and adjusts; a few suffice.
constexpr int k_max_passes = 12;

double clamp01(double v) { return std::clamp(v, 0.0, 1.0); }

// What a 2-D text of the view is, so its box can be matched to its role after layout.
enum class TextKind { tick, title, bar_tick, bar_end };
struct TextRef {
  TextKind kind = TextKind::tick;
  int axis = 0;        // tick, title
  double value = 0.0;  // tick, bar_tick
};

// Everything the layout passes adjust.
struct Plan {
  double left = 0.0, right = 0.0, top = 0.0, bottom = 0.0;  // px between the plot and the box
  double strip = 0.0;                // px reserved right of the box (colour bar, legend)
  double legend_w = 0.0, bar_w = 0.0;  // px each needs, measured
  std::optional<double> legend_bottom;  // px, measured
  bool bar_beside_legend = false;    // the colour bar left of the legend, not under it
  std::array<double, 3> step{};      // tick steps
  std::array<std::vector<double>, 3> hidden;  // tick values whose labels are left out
  std::array<double, 3> title_factor{1.0, 1.0, 1.0};
  std::array<bool, 3> unlabelled{false, false, false};  // too crowded even with two ticks
  double bar_step = 0.0;
  double bar_top_label_h = 0.0, bar_bottom_label_h = 0.0;  // px, measured
};

// One pass: the view, its axes box and the 2-D texts for a plan.
struct Pass {
  GlView view;
  render::GlAxes axes;
  render::Panel panel;
  std::vector<TextRef> refs;
  Rect plot;      // px, y down
  Rect region;    // px: where the box's labels may go (the plot minus the right strip)
  Rect bar;       // px: the colour bar, if any
  std::array<bool, 3> labelled{true, true, true};
};

bool overlaps(const Rect& a, const Rect& b, double gap) {
  return a.min.x() < b.max.x() + gap && b.min.x() < a.max.x() + gap &&
         a.min.y() < b.max.y() + gap && b.min.y() < a.max.y() + gap;
}

// The anchor that puts a label's side facing back toward its axis on the anchor point, for a
// label lying in pixel direction (dx, dy) (y down) from the axis.
Anchor anchor_facing(double dx, double dy) {
  const double a = std::atan2(-dy, dx) * 180.0 / M_PI;  // 0: right, 90: up
  if (a > -22.5 && a <= 22.5) return Anchor::west;
  if (a > 22.5 && a <= 67.5) return Anchor::south_west;
  if (a > 67.5 && a <= 112.5) return Anchor::south;
  if (a > 112.5 && a <= 157.5) return Anchor::south_east;
  if (a > 157.5 || a <= -157.5) return Anchor::east;
  if (a > -157.5 && a <= -112.5) return Anchor::north_east;
  if (a > -112.5 && a <= -67.5) return Anchor::north;
  return Anchor::north_west;
}

// The next 1-2-5 step above `step`.
double next_step(double step) { return render::nice_step(step * 1.5); }

bool contains_value(const std::vector<double>& values, double v) {
  return std::any_of(values.begin(), values.end(),
                     [&](double h) { return std::abs(h - v) <= 1e-9 * std::max(1.0, std::abs(v)); });
}

// Colour of a colour map at v: linear between stops, clamped outside, a step where two stops
// share a value (the one above wins at the value itself, as on the surface).
render::GlColor map_color(const std::vector<render::GlColorStop>& stops, double v) {
  if (v <= stops.front().value) return stops.front().color;
  if (v >= stops.back().value) return stops.back().color;
  for (std::size_t k = 1; k < stops.size(); ++k) {
    const auto& a = stops[k - 1];
    const auto& b = stops[k];
    if (v < b.value) {
      const double f = b.value > a.value ? (v - a.value) / (b.value - a.value) : 1.0;
      auto mix = [&](float x, float y) { return static_cast<float>(x + f * (y - x)); };
      return {mix(a.color.r, b.color.r), mix(a.color.g, b.color.g), mix(a.color.b, b.color.b),
              mix(a.color.a, b.color.a)};
    }
  }
  return stops.back().color;
}

std::uint32_t opaque_pixel(const render::GlColor& c) {
  auto byte = [](float v) { return static_cast<std::uint32_t>(std::lround(clamp01(v) * 255.0)); };
  return 0xFF000000u | (byte(c.r) << 16) | (byte(c.g) << 8) | byte(c.b);
}

// Line widths and marker sizes of the content are in points; the canvas wants pixels.
void scale_sizes(render::GlScene& scene, double px_per_pt) {
  for (auto& line : scene.lines) line.width_px *= px_per_pt;
  for (auto& m : scene.markers) {
    m.size_px *= px_per_pt;
    m.edge_width_px *= px_per_pt;
  }
}

// Geometry far outside the plot (clipped away when drawn) that gives the legend its rows.
void add_legend_samples(render::Scene& scene, const std::vector<LegendEntry3d>& entries,
                        const Vec2& far) {
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const LegendEntry3d& e = entries[k];
    const Vec2 p = far + Vec2(0.0, -10.0 * static_cast<double>(k));
    const render::ItemOptions opt{e.label, 0};
    switch (e.kind) {
      case render::SampleKind::line:
      case render::SampleKind::arrow:
        scene.add_path({p, p + Vec2(1.0, 0.0)}, false, e.look, opt);
        break;
      case render::SampleKind::patch:
        scene.add_path({p, p + Vec2(1.0, 0.0), p + Vec2(1.0, 1.0), p + Vec2(0.0, 1.0)}, true,
                       e.look, opt);
        break;
      case render::SampleKind::marker:
        scene.add_marker(p, e.look, opt);
        break;
    }
  }
}

class Composer {
 public:
  // `legible`: laid out narrower where few pixels would make text small (legible_width_pt).
  Composer(const View3dContent& content, const render::Style& style, const View3dOptions& options,
           int width, int height, bool legible)
      : c_(content), style_(style), o_(options), w_(width), h_(height) {
    validate(options);
    render::check_image_size(width, height, "3-D view");
    if (!(content.box.min.allFinite() && content.box.max.allFinite() &&
          (content.box.min.array() < content.box.max.array()).all())) {
      throw Error("3-D view: the axes box must be finite with min < max on every axis");
    }
    width_pt_ = style.size(options.size).width_pt;
    if (legible) width_pt_ = render::legible_width_pt(style, width_pt_, width);
    height_pt_ = width_pt_ * height / width;
    figure_.width_pt = width_pt_;
    figure_.height_pt = height_pt_;
    figure_.caption = options.caption.value_or(content.caption);
    output_.width_px = width;
    output_.height_px = height;
    content_bounds_ = render::scene_bounds(content.scene);
    content_bounds_.min = content_bounds_.min.cwiseMin(content.box.min);
    content_bounds_.max = content_bounds_.max.cwiseMax(content.box.max);
  }

  Figure3d run(render::GlCanvas* canvas) {
    // The plot area does not depend on the scene (no 2-D axes, fixed legend position).
    {
      render::Panel probe = base_panel();
      probe.bounds = Rect::from_corners({0.0, 0.0}, {1.0, 1.0});
      figure_.panels = {probe};
      auto [layout, size] = render::resolve_render(figure_, style_, output_);
      s_ = size.px_per_pt;
      const Rect& p = layout.panels.at(0).plot;
      plot_ = Rect::from_corners(p.min * s_, p.max * s_);
    }
    em_ = style_.page.font_size_pt * s_;
    Plan plan = initial_plan();
    if (o_.steady) {
      // Margins that hold the labels at every azimuth of this elevation (probed every 30
      // degrees, whatever this frame's azimuth), so the framing is the same for every frame of
      // a turning camera.
      Plan widest = plan;
      for (int k = 0; k < 12; ++k) {
        const Plan probe = passes(plan, 30.0 * k, true).first;
        widest.left = std::max(widest.left, probe.left);
        widest.right = std::max(widest.right, probe.right);
        widest.top = std::max(widest.top, probe.top);
        widest.bottom = std::max(widest.bottom, probe.bottom);
      }
      plan.left = widest.left;
      plan.right = widest.right;
      plan.top = widest.top;
      plan.bottom = widest.bottom;
    }
    auto [final_plan, pass] = passes(plan, o_.azimuth_deg, !o_.steady);
    return finish(std::move(pass), canvas);
  }

 private:
  render::Panel base_panel() const {
    render::Panel panel;
    panel.axes = false;
    panel.title = o_.title;
    panel.legend = c_.legend.empty() ? render::LegendPosition::none
                                     : render::LegendPosition::upper_right;
    if (!c_.legend.empty()) add_legend_samples(panel.scene, c_.legend, far_point());
    return panel;
  }

  Vec2 far_point() const { return Vec2(-100.0 * w_, -100.0 * h_); }

  // Pixel (y down) to world (y up) coordinates of the 2-D scene.
  Vec2 world(double x, double y) const { return Vec2(x, h_ - y); }

  // Layout passes from `plan` at `azimuth` until nothing changes; margins grow only if `grow`.
  std::pair<Plan, Pass> passes(Plan plan, double azimuth, bool grow) {
    Pass pass;
    for (int k = 0; k < k_max_passes; ++k) {
      pass = build(plan, azimuth);
      if (!adjust(plan, pass, grow)) break;
    }
    return {plan, std::move(pass)};
  }

  Plan initial_plan() const {
    Plan plan;
    const double m = 0.4 * em_;
    plan.left = plan.right = plan.top = plan.bottom = m;
    if (c_.colorbar) plan.strip = plan.bar_w = 5.0 * em_;
    const Vec3 span = c_.box.max - c_.box.min;
    for (int a = 0; a < 3; ++a) plan.step[a] = render::nice_step(span[a] / (a == 2 ? 4.5 : 5.5));
    if (c_.colorbar) plan.bar_step = render::nice_step((c_.colorbar->max - c_.colorbar->min) / 5.0);
    plan.bar_top_label_h = plan.bar_bottom_label_h = 1.3 * em_;
    return plan;
  }

  std::vector<double> ticks(int axis, const Plan& plan) const {
    return render::ticks_in(c_.box.min[axis], c_.box.max[axis], plan.step[axis]);
  }

  void add_text(Pass& pass, const Vec2& px, const std::string& markup, Anchor anchor,
                double size_pt, TextRef ref) const {
    render::TextShape t;
    t.at = world(px.x(), px.y());
    t.markup = markup;
    t.anchor = anchor;
    t.size_pt = size_pt;
    t.color = style_.page.text_color;
    pass.panel.scene.add_text(t, 10);
    pass.refs.push_back(ref);
  }

  Pass build(const Plan& plan, double azimuth) const {
    Pass pass;
    pass.plot = plot_;
    pass.region = Rect::from_corners(plot_.min, Vec2(plot_.max.x() - plan.strip, plot_.max.y()));
    const double fx0 = plot_.min.x() + plan.left;
    const double fy0 = plot_.min.y() + plan.top;
    const double fw = plot_.width() - plan.strip - plan.left - plan.right;
    const double fh = plot_.height() - plan.top - plan.bottom;
    if (fw < 4.0 * em_ || fh < 4.0 * em_) {
      throw Error("3-D view: " + std::to_string(w_) + "x" + std::to_string(h_) +
                  " px leaves no room for the box beside its labels; use a larger --width/--height "
                  "or a wider --size");
    }
    render::GlCamera camera;
    camera.azimuth_deg = azimuth;
    camera.elevation_deg = o_.elevation_deg;
    camera.projection = render::GlProjection::perspective;
    camera.fov_deg = 25.0;
    camera.box_aspect = c_.box_aspect;
    camera.bounds = c_.box;
    camera.fit = o_.steady ? render::GlFit::sphere : render::GlFit::tight;
    camera.fit_rect = render::GlRect{fx0, fy0, fw, fh};
    camera.margin_px = 0.0;
    pass.view = render::make_view(content_bounds_, c_.box, camera, w_, h_);

    render::GlAxisTicks t{ticks(0, plan), ticks(1, plan), ticks(2, plan)};
    render::GlAxesStyle ax;
    ax.axis_color = gl_color(style_.axes.color);
    ax.axis_width_px = std::max(0.5, style_.axes.width_pt * s_);
    ax.grid_color = gl_color(style_.axes.grid_color);
    ax.grid_width_px = std::max(0.5, style_.axes.grid_width_pt * s_);
    ax.pane_edge_width_px = ax.grid_width_px;
    pass.axes = render::make_axes_box(c_.box, t, pass.view, ax);

    pass.panel = base_panel();
    const double tick_pt = style_.page.tick_font_size_pt;
    const double label_pt = style_.page.font_size_pt;
    for (int a = 0; a < 3; ++a) {
      const render::GlAxisGuide& g = pass.axes.guides[static_cast<std::size_t>(a)];
      const auto p0 = pass.view.project(g.edge_start);
      const auto p1 = pass.view.project(g.edge_end);
      // An axis seen end-on (z from straight above) has all its labels on one spot.
      if (plan.unlabelled[static_cast<std::size_t>(a)] || std::hypot(p1.x - p0.x, p1.y - p0.y) < 1.5 * em_) {
        pass.labelled[static_cast<std::size_t>(a)] = false;
        continue;
      }
      for (const render::GlTickAnchor& tick : g.ticks) {
        if (contains_value(plan.hidden[static_cast<std::size_t>(a)], tick.value)) continue;
        const auto at = pass.view.project(tick.position);
        const auto lp = pass.view.project(tick.label_position);
        add_text(pass, {lp.x, lp.y}, render::format_tick(tick.value, plan.step[a]),
                 anchor_facing(lp.x - at.x, lp.y - at.y), tick_pt, {TextKind::tick, a, tick.value});
      }
      if (!c_.axis_titles[static_cast<std::size_t>(a)].empty()) {
        const Vec3 mid = 0.5 * (g.edge_start + g.edge_end);
        const Vec3 pos = mid + plan.title_factor[static_cast<std::size_t>(a)] * (g.title_position - mid);
        const auto pm = pass.view.project(mid);
        const auto pt = pass.view.project(pos);
        add_text(pass, {pt.x, pt.y}, c_.axis_titles[static_cast<std::size_t>(a)],
                 anchor_facing(pt.x - pm.x, pt.y - pm.y), label_pt, {TextKind::title, a, 0.0});
      }
    }
    if (c_.colorbar) add_colorbar(pass, plan);
    pass.panel.bounds = Rect::from_corners(world(plot_.min.x(), plot_.max.y()),
                                           world(plot_.max.x(), plot_.min.y()));
    return pass;
  }

  void add_colorbar(Pass& pass, const Plan& plan) const {
    const ColorBar3d& cb = *c_.colorbar;
    const double x0 = std::round(plot_.max.x() - plan.strip + 1.2 * em_);
    const double x1 = x0 + std::round(0.8 * em_);
    double top_limit = plot_.min.y() + 0.4 * em_;
    if (plan.legend_bottom && !plan.bar_beside_legend) top_limit = *plan.legend_bottom + 0.8 * em_;
    top_limit += plan.bar_top_label_h + 0.8 * em_;
    const double bottom_limit = plot_.max.y() - 0.4 * em_ - plan.bar_bottom_label_h - 0.8 * em_;
    const double avail = bottom_limit - top_limit;
    const double height = std::min(0.62 * plot_.height(), avail);
    if (height < 3.0 * em_) {
      throw Error("3-D view: " + std::to_string(w_) + "x" + std::to_string(h_) +
                  " px leaves no room for the colour bar; use a larger --height");
    }
    const double y0 = std::round(top_limit + 0.5 * (avail - height));
    const double y1 = std::round(y0 + height);
    pass.bar = Rect::from_corners({x0, y0}, {x1, y1});
    const render::Look frame = stroke_look(style_.axes.color, style_.axes.width_pt);
    pass.panel.scene.add_path({world(x0, y0), world(x1, y0), world(x1, y1), world(x0, y1)}, true,
                              frame, {"", 5});
    const double tick_len = style_.axes.tick_length_pt * s_;
    const double tick_pt = style_.page.tick_font_size_pt;
    for (double v : render::ticks_in(cb.min, cb.max, plan.bar_step)) {
      const double y = y1 - (v - cb.min) / (cb.max - cb.min) * (y1 - y0);
      pass.panel.scene.add_path({world(x1 - tick_len, y), world(x1, y)}, false, frame, {"", 5});
      add_text(pass, {x1 + tick_len * 0.5 + style_.axes.tick_label_gap_pt * s_, y},
               render::format_tick(v, plan.bar_step), Anchor::west, tick_pt,
               {TextKind::bar_tick, 0, v});
    }
    const double label_pt = style_.page.tick_font_size_pt;
    if (!cb.top_label.empty()) {
      add_text(pass, {x0, y0 - 0.75 * em_}, cb.top_label, Anchor::south_west, label_pt,
               {TextKind::bar_end, 0, 1.0});
    }
    if (!cb.bottom_label.empty()) {
      add_text(pass, {x0, y1 + 0.75 * em_}, cb.bottom_label, Anchor::north_west, label_pt,
               {TextKind::bar_end, 0, -1.0});
    }
  }

  // Lays the pass out, measures its texts and changes the plan; false when nothing needs to.
  bool adjust(Plan& plan, Pass& pass, bool grow_margins) {
    figure_.panels = {pass.panel};
    auto [layout, size] = render::resolve_render(figure_, style_, output_);
    const render::PanelLayout& pl = layout.panels.at(0);
    check_mapping(pl);
    std::vector<Rect> boxes;
    for (const auto& tb : pl.scene_texts) boxes.push_back(Rect::from_corners(tb.box.min * s_, tb.box.max * s_));
    if (boxes.size() != pass.refs.size()) throw std::logic_error("3-D view: text count mismatch");
    bool changed = false;

    // The right strip: as wide as the colour bar's labels and the legend need; the bar goes under
    // the legend, or beside it when under it would leave the bar too short (wide images).
    if (pl.legend) {
      const Rect lb = Rect::from_corners(pl.legend->box.min * s_, pl.legend->box.max * s_);
      const double w = plot_.max.x() - lb.min.x() + 0.6 * em_;
      if (std::abs(w - plan.legend_w) > 0.5 || !plan.legend_bottom ||
          std::abs(*plan.legend_bottom - lb.max.y()) > 0.5) {
        plan.legend_w = w;
        plan.legend_bottom = lb.max.y();
        changed = true;
      }
    }
    if (c_.colorbar) {
      double right = pass.bar.max.x();
      for (std::size_t i = 0; i < boxes.size(); ++i) {
        const TextRef& r = pass.refs[i];
        if (r.kind != TextKind::bar_tick && r.kind != TextKind::bar_end) continue;
        right = std::max(right, boxes[i].max.x());
        if (r.kind == TextKind::bar_end) {
          double& h = r.value > 0 ? plan.bar_top_label_h : plan.bar_bottom_label_h;
          if (std::abs(h - boxes[i].height()) > 0.5) {
            h = boxes[i].height();
            changed = true;
          }
        }
      }
      const double w = right - pass.bar.min.x() + 1.6 * em_;
      if (std::abs(w - plan.bar_w) > 0.5) {
        plan.bar_w = w;
        changed = true;
      }
      if (plan.legend_bottom && !plan.bar_beside_legend) {
        const double under = (plot_.max.y() - 0.4 * em_ - plan.bar_bottom_label_h - 0.8 * em_) -
                             (*plan.legend_bottom + 0.8 * em_ + plan.bar_top_label_h + 0.8 * em_);
        // Wide plots have room across, not down: there the bar goes beside the legend.
        if (plot_.width() > 1.8 * plot_.height() || under < 5.0 * em_) {
          plan.bar_beside_legend = true;
          changed = true;
        }
      }
    }
    const double strip = plan.bar_beside_legend ? plan.legend_w + plan.bar_w
                                                : std::max(plan.legend_w, plan.bar_w);
    if (std::abs(strip - plan.strip) > 0.5) {
      plan.strip = strip;
      changed = true;
    }

    // Colour bar ticks that collide: a coarser step.
    {
      const Rect* last = nullptr;
      for (std::size_t i = 0; i < boxes.size(); ++i) {
        if (pass.refs[i].kind != TextKind::bar_tick) continue;
        if (last && overlaps(*last, boxes[i], 0.1 * em_)) {
          plan.bar_step = next_step(plan.bar_step);
          changed = true;
          break;
        }
        last = &boxes[i];
      }
    }

    // Tick labels of one axis that collide: a coarser step (down to one tick; then none).
    for (int a = 0; a < 3; ++a) {
      std::vector<const Rect*> labels;
      for (std::size_t i = 0; i < boxes.size(); ++i) {
        if (pass.refs[i].kind == TextKind::tick && pass.refs[i].axis == a) labels.push_back(&boxes[i]);
      }
      bool crowded = false;
      for (std::size_t k = 1; k < labels.size(); ++k) crowded |= overlaps(*labels[k - 1], *labels[k], 0.3 * em_);
      if (crowded) {
        const double step = next_step(plan.step[a]);
        if (!render::ticks_in(c_.box.min[a], c_.box.max[a], step).empty()) {
          plan.step[a] = step;
          plan.hidden[a].clear();
        } else {
          plan.unlabelled[a] = true;
        }
        changed = true;
      }
    }
    if (changed) return true;

    // Tick labels of different axes that collide (near the corner where x and y meet): leave
    // out the later axis's label. Titles that touch any other text move out.
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      for (std::size_t j = i + 1; j < boxes.size(); ++j) {
        const TextRef& a = pass.refs[i];
        const TextRef& b = pass.refs[j];
        const bool title = a.kind == TextKind::title || b.kind == TextKind::title;
        // Titles keep more room, so they read as belonging to the axis, not to one tick.
        if (!overlaps(boxes[i], boxes[j], (title ? 0.6 : 0.15) * em_)) continue;
        if (title) {
          const TextRef& t = a.kind == TextKind::title ? a : b;
          double& f = plan.title_factor[static_cast<std::size_t>(t.axis)];
          if (f < 3.0) {
            f *= 1.2;
            changed = true;
          }
        } else if (a.kind == TextKind::tick && b.kind == TextKind::tick && a.axis != b.axis) {
          const TextRef& later = a.axis > b.axis ? a : b;
          plan.hidden[static_cast<std::size_t>(later.axis)].push_back(later.value);
          changed = true;
        }
      }
    }

    // Labels of the box outside their region: wider margins (the box shrinks).
    if (grow_margins) {
      const double pad = 0.25 * em_;
      double grow_l = 0, grow_r = 0, grow_t = 0, grow_b = 0;
      for (std::size_t i = 0; i < boxes.size(); ++i) {
        if (pass.refs[i].kind != TextKind::tick && pass.refs[i].kind != TextKind::title) continue;
        const Rect& b = boxes[i];
        grow_l = std::max(grow_l, pass.region.min.x() + pad - b.min.x());
        grow_r = std::max(grow_r, b.max.x() - (pass.region.max.x() - pad));
        grow_t = std::max(grow_t, pass.region.min.y() + pad - b.min.y());
        grow_b = std::max(grow_b, b.max.y() - (pass.region.max.y() - pad));
      }
      auto grow = [&](double& m, double by) {
        if (by > 0.5) {
          m += by + 0.1 * em_;
          changed = true;
        }
      };
      grow(plan.left, grow_l);
      grow(plan.right, grow_r);
      grow(plan.top, grow_t);
      grow(plan.bottom, grow_b);
    }
    return changed;
  }

  // The 2-D scene's world coordinates are output pixels (y up): check the layout kept them so.
  void check_mapping(const render::PanelLayout& pl) const {
    const Vec2 a = pl.to_page(world(0.0, 0.0)) * s_;
    const Vec2 b = pl.to_page(world(w_, h_)) * s_;
    if ((a - Vec2(0.0, 0.0)).norm() > 1e-6 * w_ || (b - Vec2(w_, h_)).norm() > 1e-6 * w_) {
      throw std::logic_error("3-D view: the panel does not map world units to pixels");
    }
  }

  Figure3d finish(Pass pass, render::GlCanvas* canvas) {
    render::GlScene scene = c_.scene;
    scale_sizes(scene, s_);
    render::add_axes(scene, pass.axes);
    scene.background = render::GlColor{1.0f, 1.0f, 1.0f, 0.0f};
    if (c_.prepare) c_.prepare(scene, pass.view);
    std::optional<render::GlCanvas> own;
    if (!canvas) canvas = &own.emplace();
    auto image = std::make_shared<render::Image>(canvas->render(scene, pass.view));
    if (c_.colorbar) paint_colorbar(*image, pass.bar);
    pass.panel.scene.add_image(image, Rect::from_corners(world(0.0, h_), world(w_, 0.0)), -100);
    Figure3d out;
    figure_.panels = {std::move(pass.panel)};
    out.figure = figure_;
    out.output = output_;
    out.view = pass.view;
    return out;
  }

  // Pixel rows of the bar take the colour at their centre, so the step at a double stop is sharp.
  void paint_colorbar(render::Image& image, const Rect& bar) const {
    const ColorBar3d& cb = *c_.colorbar;
    const int x0 = static_cast<int>(bar.min.x()), x1 = static_cast<int>(bar.max.x());
    const int y0 = static_cast<int>(bar.min.y()), y1 = static_cast<int>(bar.max.y());
    for (int y = std::max(0, y0); y < std::min(h_, y1); ++y) {
      const double v = cb.max - (y + 0.5 - y0) / (y1 - y0) * (cb.max - cb.min);
      const std::uint32_t px = opaque_pixel(map_color(cb.stops, v));
      for (int x = std::max(0, x0); x < std::min(w_, x1); ++x) image.at(x, y) = px;
    }
  }

  const View3dContent& c_;
  const render::Style& style_;
  const View3dOptions& o_;
  int w_, h_;
  double width_pt_ = 0.0, height_pt_ = 0.0;
  render::Figure figure_;
  render::RenderOptions output_;
  GlBox content_bounds_;
  double s_ = 1.0;   // px per pt
  double em_ = 1.0;  // px
  Rect plot_;        // px, y down
};

}  // namespace

void validate(const View3dOptions& o) {
  if (!std::isfinite(o.azimuth_deg)) throw Error("--azimuth must be a finite number of degrees");
  if (!std::isfinite(o.elevation_deg) || o.elevation_deg < -90.0 || o.elevation_deg > 90.0) {
    throw Error("--elevation must be a number of degrees from -90 to 90");
  }
}

render::GlMarkers gl_marker(const render::Vec3& at, const render::Look& look, render::GlDepth depth) {
  render::GlMarkers m;
  m.points = {at};
  m.shape = look.marker == render::Marker::square ? render::GlMarkerShape::square
                                                  : render::GlMarkerShape::disc;
  m.size_px = look.marker_size_pt * k_marker_scale_3d;
  m.color = gl_color(look.fill.value_or(look.stroke.value_or(render::Color{})));
  if (look.stroke) {
    m.edge_color = gl_color(*look.stroke);
    m.edge_width_px = look.width_pt * k_marker_scale_3d;
  }
  m.depth = depth;
  return m;
}

render::Look legend_marker(render::Look look) {
  if (look.marker != render::Marker::square) look.marker = render::Marker::circle;
  look.marker_size_pt *= k_marker_scale_3d;
  look.width_pt *= k_marker_scale_3d;
  return look;
}

render::Look stroke_look(const std::optional<render::Color>& color, double width_pt) {
  render::Look look;
  look.stroke = color;
  look.width_pt = width_pt;
  return look;
}

void sort_translucent_meshes(render::GlScene& scene, const render::GlView& view) {
  for (render::GlMesh& mesh : scene.meshes) {
    const bool translucent =
        mesh.colors.empty() ? mesh.color.a < 1.0f
                            : std::any_of(mesh.colors.begin(), mesh.colors.end(), [](const render::GlColor& c) { return c.a < 1.0f; });
    if (mesh.backdrop || !mesh.values.empty() || !translucent) continue;
    const std::size_t count = mesh.triangles.size() / 3;
    std::vector<double> depth(count);
    for (std::size_t t = 0; t < count; ++t) {
      const Vec3 c = (mesh.positions[mesh.triangles[3 * t]] + mesh.positions[mesh.triangles[3 * t + 1]] +
                      mesh.positions[mesh.triangles[3 * t + 2]]) / 3.0;
      depth[t] = view.project(c).depth;
    }
    std::vector<std::size_t> order(count);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return depth[a] > depth[b]; });
    std::vector<std::uint32_t> sorted;
    sorted.reserve(mesh.triangles.size());
    for (const std::size_t t : order) {
      sorted.insert(sorted.end(), mesh.triangles.begin() + static_cast<std::ptrdiff_t>(3 * t),
                    mesh.triangles.begin() + static_cast<std::ptrdiff_t>(3 * t + 3));
    }
    mesh.triangles = std::move(sorted);
  }
}

render::GlColor gl_color(const render::Color& c) {
  return {static_cast<float>(c.r), static_cast<float>(c.g), static_cast<float>(c.b),
          static_cast<float>(c.a)};
}

std::pair<int, int> view3d_pixel_size(const render::Style& style, const std::string& size,
                                      const render::RenderOptions& output) {
  int w = 0, h = 0;
  if (output.width_px && output.height_px) {
    w = *output.width_px;
    h = *output.height_px;
  } else if (output.width_px) {
    w = *output.width_px;
    h = static_cast<int>(std::lround(w * k_default_aspect));
  } else if (output.height_px) {
    h = *output.height_px;
    w = static_cast<int>(std::lround(h / k_default_aspect));
  } else {
    const double dpi = output.dpi.value_or(style.page.dpi);
    w = static_cast<int>(std::lround(style.size(size).width_pt * dpi / 72.0));
    h = static_cast<int>(std::lround(w * k_default_aspect));
  }
  render::check_image_size(w, h, "3-D view size (--width, --height, --dpi)");
  return {w, h};
}

Figure3d compose_view3d(const View3dContent& content, const render::Style& style,
                        const View3dOptions& options, int width, int height,
                        render::GlCanvas* canvas) {
  try {
    Composer composer(content, style, options, width, height, true);
    return composer.run(canvas);
  } catch (const Error&) {
    // Larger text left no room for the box (a thumbnail): the style's own size, smaller text.
    Composer composer(content, style, options, width, height, false);
    return composer.run(canvas);
  }
}

}  // namespace tptdg::figures
