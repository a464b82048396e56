#include "detail/figure_walk.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "detail/geometry.hpp"

namespace tptdg::render::detail {
namespace {

// A closed rectangle through its four corners (see the Cairo canvas for why not a width).
void rectangle(Pen& pen, const Rect& r) {
  pen.move_to(r.min);
  pen.line_to(Vec2(r.max.x(), r.min.y()));
  pen.line_to(r.max);
  pen.line_to(Vec2(r.min.x(), r.max.y()));
  pen.close_path();
}

// The anchor of a point label's box: the side of the box its point is on, so that text set
// wider or narrower than measured grows away from the point.
Anchor anchor_towards(const Vec2& point, const Rect& box) {
  const Vec2 c = box.center();
  const int sx = c.x() > point.x() + box.width() / 4 ? 1 : (c.x() < point.x() - box.width() / 4 ? -1 : 0);
  const int sy = c.y() > point.y() + box.height() / 4 ? 1 : (c.y() < point.y() - box.height() / 4 ? -1 : 0);
  // The box below the point (page y grows down) hangs from its top: a north anchor.
  static constexpr Anchor k_table[3][3] = {
      {Anchor::south_east, Anchor::east, Anchor::north_east},
      {Anchor::south, Anchor::center, Anchor::north},
      {Anchor::south_west, Anchor::west, Anchor::north_west}};
  return k_table[sx + 1][sy + 1];
}

// Pango's ink extents are in its units of 1/1024 pt; antialiasing reaches no further.
constexpr double k_ink_margin_pt = 0.1;

// The page box of the marks a text block's glyphs make, as Pango measures their outlines.
Rect ink_box(const TextBlock& b, const Style& style) {
  const LayoutPtr layout = block_layout(b, style);
  PangoRectangle ink;
  pango_layout_get_extents(layout.get(), &ink, nullptr);
  const Vec2 origin = block_origin(b, extent_of(layout.get()));
  const Vec2 a = origin + Vec2(ink.x, ink.y) / PANGO_SCALE;
  const Vec2 c = a + Vec2(ink.width, ink.height) / PANGO_SCALE;
  if (!b.rotated) return Rect::from_corners(a, c);
  // The rotated frame: translated to the box's lower left corner, turned by -90 degrees.
  const auto page = [&](const Vec2& p) { return Vec2(b.box.min.x() + p.y(), b.box.max.y() - p.x()); };
  return Rect::from_corners(page(a), page(c));
}

class Walk {
 public:
  Walk(Pen& pen, const Style& style, const WalkParts& parts) : pen_(pen), style_(style), parts_(parts) {}

  void figure(const Figure& figure, const FigureLayout& layout) {
    if (style_.page.background && drawn(Rect{Vec2(0.0, 0.0), Vec2(layout.width_pt, layout.height_pt)})) {
      pen_.paint(*style_.page.background);
    }
    for (std::size_t i = 0; i < figure.panels.size(); ++i) panel(figure.panels[i], layout.panels[i]);
    if (layout.legend) legend(*layout.legend);
    if (layout.caption) text(*layout.caption, Anchor::north);
  }

 private:
  void panel(const Panel& panel, const PanelLayout& pl) {
    pen_.save();
    pen_.clip(pl.plot);
    if (panel.axes && style_.axes.grid && drawn(pl.plot)) grid(pl);
    const auto& items = panel.scene.items();
    // Text items are numbered in insertion order in the layout.
    std::vector<std::size_t> text_index(items.size(), 0);
    std::size_t next_text = 0;
    for (std::size_t i = 0; i < items.size(); ++i) {
      if (std::holds_alternative<TextShape>(items[i].shape)) text_index[i] = next_text++;
    }
    for (const std::size_t i : panel.scene.draw_order()) {
      if (drawn(items[i])) item(items[i], pl, text_index[i], i);
    }
    pen_.restore();
    const AxesStyle& ax = style_.axes;
    if (panel.axes && drawn(pl.plot.expanded(ax.tick_length_pt + ax.width_pt))) frame(pl);
    for (const Tick& t : pl.x_ticks) text(t.label, Anchor::north);
    for (const Tick& t : pl.y_ticks) text(t.label, Anchor::east);
    if (pl.x_label) text(*pl.x_label, Anchor::north);
    if (pl.y_label) text(*pl.y_label, pl.y_label->rotated ? Anchor::center : Anchor::east);
    if (pl.title) {
      text(*pl.title, style_.page.title_position == TitlePosition::below ? Anchor::north : Anchor::south);
    }
    if (pl.legend) legend(*pl.legend);
  }

  // Whether the parts select an item; the first moving one starts the frame's own drawing.
  bool drawn(const Item& item) {
    if (!item.options.still) seen_moving_ = true;
    switch (parts_.mode) {
      case WalkParts::Mode::all: return true;
      case WalkParts::Mode::still: return item.options.still;
      case WalkParts::Mode::before_moving: return !seen_moving_;
      case WalkParts::Mode::from_moving: return seen_moving_;
    }
    return true;
  }

  // Whether the parts select a static part of the figure whose marks lie within `box`.
  bool drawn(const Rect& box) const {
    switch (parts_.mode) {
      case WalkParts::Mode::all:
      case WalkParts::Mode::still: return true;
      case WalkParts::Mode::before_moving: return !seen_moving_;
      case WalkParts::Mode::from_moving:
        return seen_moving_ && (parts_.near.empty() ||
                                std::any_of(parts_.near.begin(), parts_.near.end(),
                                            [&](const Rect& r) { return r.intersects(box); }));
    }
    return true;
  }

  // A text outside the plots; its ink may stick out of its logical box (italics, accents), so
  // only its ink box tells whether it is near what a frame draws.
  void text(const TextBlock& block, Anchor anchor) {
    const bool culling = parts_.mode == WalkParts::Mode::from_moving && seen_moving_ && !parts_.near.empty();
    if (drawn(culling ? ink_box(block, style_).expanded(block.halo_pt + k_ink_margin_pt) : block.box)) {
      pen_.text(block, anchor);
    }
  }

  void grid(const PanelLayout& pl) {
    const AxesStyle& ax = style_.axes;
    pen_.save();
    for (const Tick& t : pl.x_ticks) {
      pen_.move_to(Vec2(t.position_pt, pl.plot.min.y()));
      pen_.line_to(Vec2(t.position_pt, pl.plot.max.y()));
    }
    for (const Tick& t : pl.y_ticks) {
      pen_.move_to(Vec2(pl.plot.min.x(), t.position_pt));
      pen_.line_to(Vec2(pl.plot.max.x(), t.position_pt));
    }
    Look look;
    look.stroke = ax.grid_color;
    look.width_pt = ax.grid_width_pt;
    look.dash_pt = ax.grid_dash_pt;
    pen_.draw(look, false);
    pen_.restore();
  }

  void frame(const PanelLayout& pl) {
    const AxesStyle& ax = style_.axes;
    Look look;
    look.stroke = ax.color;
    look.width_pt = ax.width_pt;
    pen_.save();
    rectangle(pen_, pl.plot);
    pen_.draw(look, false);
    const double len = ax.tick_length_pt;
    const double dir = ax.ticks_inward ? -1.0 : 1.0;  // page y grows downwards
    for (const Tick& t : pl.x_ticks) {
      pen_.move_to(Vec2(t.position_pt, pl.plot.max.y()));
      pen_.line_to(Vec2(t.position_pt, pl.plot.max.y() + dir * len));
    }
    for (const Tick& t : pl.y_ticks) {
      pen_.move_to(Vec2(pl.plot.min.x(), t.position_pt));
      pen_.line_to(Vec2(pl.plot.min.x() - dir * len, t.position_pt));
    }
    pen_.draw(look, false);
    pen_.restore();
  }

  void item(const Item& item, const PanelLayout& pl, std::size_t text_index, std::size_t index) {
    const Look& look = item.look;
    std::visit(
        [&](const auto& s) {
          using T = std::decay_t<decltype(s)>;
          if constexpr (std::is_same_v<T, PathShape>) {
            pen_.move_to(pl.to_page(s.points.front()));
            for (std::size_t k = 1; k < s.points.size(); ++k) pen_.line_to(pl.to_page(s.points[k]));
            if (s.closed) pen_.close_path();
            Look l = look;
            if (!s.closed) l.fill.reset();  // an open polyline is a curve, never a region
            pen_.draw(l, true);
          } else if constexpr (std::is_same_v<T, CircleShape>) {
            pen_.circle(pl.to_page(s.center), s.radius * pl.scale);
            pen_.draw(look, true);
          } else if constexpr (std::is_same_v<T, MarkerShape>) {
            Look nested = look;
            nested.marker_size_pt = pl.marker_sizes_pt.at(index);
            marker(pl.to_page(s.at), nested);
          } else if constexpr (std::is_same_v<T, ArrowShape>) {
            arrow(pl.to_page(s.at), Vec2(s.direction.x(), -s.direction.y()), arrow_head_length(s, look), look);
          } else if constexpr (std::is_same_v<T, TextShape>) {
            const TextBlock& block = pl.scene_texts.at(text_index);
            pen_.text(block, anchor_towards(pl.to_page(s.at), block.box));
          } else {
            pen_.raster(s, pl.to_page(Vec2(s.where.min.x(), s.where.max.y())),
                        pl.to_page(Vec2(s.where.max.x(), s.where.min.y())));
          }
        },
        item.shape);
  }

  void marker(const Vec2& c, const Look& look) {
    const double size = look.marker_size_pt;
    const double h = size / 2.0;
    switch (look.marker) {
      case Marker::square:
        pen_.box(Vec2(c.x() - h, c.y() - h), size, size);
        break;
      case Marker::circle:
        pen_.circle(c, h);
        break;
      case Marker::triangle: {
        const double r = size * k_triangle_radius;
        for (int k = 0; k < 3; ++k) {
          const double a = -M_PI / 2.0 + k * 2.0 * M_PI / 3.0;
          const Vec2 p(c.x() + r * std::cos(a), c.y() + r * std::sin(a));
          k == 0 ? pen_.move_to(p) : pen_.line_to(p);
        }
        pen_.close_path();
        break;
      }
      case Marker::diamond: {
        const double r = size * k_diamond_radius;
        pen_.move_to(Vec2(c.x(), c.y() - r));
        pen_.line_to(Vec2(c.x() + r, c.y()));
        pen_.line_to(Vec2(c.x(), c.y() + r));
        pen_.line_to(Vec2(c.x() - r, c.y()));
        pen_.close_path();
        break;
      }
      case Marker::cross:
      case Marker::plus: {
        // Line markers: drawn in the stroke colour (or the fill colour if there is no stroke).
        const double r = look.marker == Marker::cross ? h * M_SQRT1_2 * 1.2 : h;
        if (look.marker == Marker::cross) {
          pen_.move_to(Vec2(c.x() - r, c.y() - r));
          pen_.line_to(Vec2(c.x() + r, c.y() + r));
          pen_.move_to(Vec2(c.x() - r, c.y() + r));
          pen_.line_to(Vec2(c.x() + r, c.y() - r));
        } else {
          pen_.move_to(Vec2(c.x() - r, c.y()));
          pen_.line_to(Vec2(c.x() + r, c.y()));
          pen_.move_to(Vec2(c.x(), c.y() - r));
          pen_.line_to(Vec2(c.x(), c.y() + r));
        }
        Look l = look;
        if (!l.stroke) l.stroke = l.fill;
        l.fill.reset();
        l.dash_pt.clear();
        pen_.draw(l, false);
        return;
      }
    }
    Look l = look;
    l.dash_pt.clear();
    pen_.draw(l, look.marker == Marker::circle);
  }

  // A filled head centred on `c` along the page direction `d`.
  void arrow(const Vec2& c, const Vec2& d, double length, const Look& look) {
    const Vec2 u = unit_or_zero(d);
    const Vec2 n(-u.y(), u.x());
    const Vec2 tip = c + u * (length / 2.0);
    const Vec2 base = c - u * (length / 2.0);
    const double w = length * k_arrow_half_width;
    pen_.move_to(tip);
    pen_.line_to(base + n * w);
    // A slight notch makes the head read as an arrow, not a triangle marker.
    pen_.line_to(base + u * (length * 0.2));
    pen_.line_to(base - n * w);
    pen_.close_path();
    Look head;
    head.stroke.reset();
    head.fill = look.stroke ? look.stroke : look.fill;
    pen_.draw(head, false);
  }

  void legend(const LegendLayout& lg) {
    const LegendStyle& ls = style_.legend;
    // Samples and labels lie inside the box; a marker sample may overhang it a little.
    if (!drawn(lg.box.expanded(ls.border_width_pt + style_.page.legend_font_size_pt))) return;
    pen_.save();
    rectangle(pen_, lg.box);
    Look box;
    box.fill = ls.background;
    box.stroke = ls.border_width_pt > 0.0 ? ls.border : std::nullopt;
    box.width_pt = ls.border_width_pt;
    pen_.draw(box, false);
    for (const LegendLayout::Row& row : lg.rows) {
      const Rect& r = row.sample;
      const Vec2 c = r.center();
      auto draw = [&](SampleKind kind) {
        for (const auto& sample : row.entry.samples) {
          if (sample.kind != kind) continue;
          switch (kind) {
            case SampleKind::patch: {
              const double h = std::min(r.height(), style_.page.legend_font_size_pt * 0.8);
              rectangle(pen_, Rect{Vec2(r.min.x(), c.y() - h / 2.0), Vec2(r.max.x(), c.y() + h / 2.0)});
              pen_.draw(sample.look, false);
              break;
            }
            case SampleKind::line: {
              pen_.move_to(Vec2(r.min.x(), c.y()));
              pen_.line_to(Vec2(r.max.x(), c.y()));
              Look l = sample.look;
              l.fill.reset();
              pen_.draw(l, true);
              break;
            }
            case SampleKind::arrow:
              arrow(c, Vec2(1.0, 0.0), std::min(sample.look.arrow_size_pt, r.height()), sample.look);
              break;
            case SampleKind::marker:
              marker(c, sample.look);
              break;
          }
        }
      };
      draw(SampleKind::patch);
      draw(SampleKind::line);
      draw(SampleKind::arrow);
      draw(SampleKind::marker);
      pen_.text(row.label, Anchor::west);
    }
    pen_.restore();
  }

  Pen& pen_;
  const Style& style_;
  const WalkParts& parts_;
  bool seen_moving_ = false;  // the walk has passed its first moving item
};

}  // namespace

void walk_figure(const Figure& figure, const FigureLayout& layout, const Style& style, Pen& pen,
                 const WalkParts& parts) {
  Walk(pen, style, parts).figure(figure, layout);
}

void Pen::fill_page(const Color& color, double width_pt, double height_pt) {
  box(Vec2(0.0, 0.0), width_pt, height_pt);
  Look look;
  look.stroke.reset();
  look.fill = color;
  draw(look, false);
}

Vec2 anchor_point(const Rect& box, Anchor anchor) {
  const Vec2 c = box.center();
  switch (anchor) {
    case Anchor::center: return c;
    case Anchor::north: return {c.x(), box.min.y()};
    case Anchor::south: return {c.x(), box.max.y()};
    case Anchor::east: return {box.max.x(), c.y()};
    case Anchor::west: return {box.min.x(), c.y()};
    case Anchor::north_east: return {box.max.x(), box.min.y()};
    case Anchor::north_west: return box.min;
    case Anchor::south_east: return box.max;
    case Anchor::south_west: return {box.min.x(), box.max.y()};
  }
  return c;
}

LayoutPtr block_layout(const TextBlock& b, const Style& style) {
  return make_layout({b.markup, &style.page.fonts, b.size_pt, b.wrap_width_pt,
                      b.centered ? PANGO_ALIGN_CENTER : PANGO_ALIGN_LEFT});
}

Vec2 block_origin(const TextBlock& b, const TextExtent& e) {
  return b.rotated ? Vec2(-e.x, -e.y) : Vec2(b.box.min.x() - e.x, b.box.min.y() - e.y);
}

std::string fixed_number(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

}  // namespace tptdg::render::detail
