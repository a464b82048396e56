#include <doctest/doctest.h>

#include <cmath>

#include "render_samples.hpp"
#include "test_support.hpp"
#include "tptdg/error.hpp"
#include "tptdg/render/cairo_canvas.hpp"
#include "tptdg/render/figure.hpp"

using namespace tptdg;
using namespace tptdg::render;

namespace {

bool is_nice(double step) {
  const double p = std::pow(10.0, std::floor(std::log10(step) + 1e-9));
  const double m = step / p;
  return std::abs(m - 1) < 1e-9 || std::abs(m - 2) < 1e-9 || std::abs(m - 5) < 1e-9;
}

// The checks every layout must pass: equal aspect, texts apart, everything on the page, ticks
// nice and inside the shown world.
void check_layout(const FigureLayout& fl) {
  const Rect page{Vec2(0, 0), Vec2(fl.width_pt, fl.height_pt)};
  for (const PanelLayout& p : fl.panels) {
    // Equal aspect: the world rectangle maps onto the plot with one scale.
    CHECK(p.world.width() * p.scale == doctest::Approx(p.plot.width()).epsilon(1e-9));
    CHECK(p.world.height() * p.scale == doctest::Approx(p.plot.height()).epsilon(1e-9));
    CHECK(page.contains(p.cell, 1e-6));
    for (const auto* ticks : {&p.x_ticks, &p.y_ticks}) {
      CAPTURE(p.plot.width());
      CAPTURE(p.plot.height());
      CHECK(ticks->size() >= 2);
      CHECK(ticks->size() <= 11);
      for (std::size_t i = 0; i + 1 < ticks->size(); ++i) {
        CHECK(is_nice((*ticks)[i + 1].value - (*ticks)[i].value));
      }
      for (const Tick& t : *ticks) {
        CHECK(t.label.markup.find('-') == std::string::npos);  // true minus signs, no "-0"
        CHECK(t.label.markup != "\u22120");
      }
    }
    for (const Tick& t : p.x_ticks) {
      CHECK(t.value >= p.world.min.x() - 1e-9);
      CHECK(t.value <= p.world.max.x() + 1e-9);
    }
    for (const Tick& t : p.y_ticks) {
      CHECK(t.value >= p.world.min.y() - 1e-9);
      CHECK(t.value <= p.world.max.y() + 1e-9);
    }
    // Texts outside the plot stay outside it; the legend inside stays inside.
    if (p.legend) {
      const bool inside = p.legend->position != LegendPosition::outside_right &&
                          p.legend->position != LegendPosition::outside_below;
      CHECK(inside == p.plot.contains(p.legend->box));
      if (!inside) CHECK_FALSE(p.plot.intersects(p.legend->box));
    }
  }
  const std::vector<Rect> boxes = fl.text_boxes();
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    CHECK(page.contains(boxes[i], 1e-6));
    for (std::size_t j = i + 1; j < boxes.size(); ++j) {
      // Touching is fine; overlapping by more than a rounding error is not.
      const Rect a = boxes[i].expanded(-1e-6);
      if (a.intersects(boxes[j])) {
        FAIL_CHECK("text boxes " << i << " and " << j << " overlap");
      }
    }
  }
}

// Every item's page extent lies inside the plot (automatic bounds hold everything drawn).
void check_contains_items(const Panel& panel, const PanelLayout& p) {
  const Rect plot = p.plot.expanded(1e-6);
  std::size_t text = 0;
  for (const Item& item : panel.scene.items()) {
    if (const auto* path = std::get_if<PathShape>(&item.shape)) {
      for (const Vec2& v : path->points) CHECK(plot.contains(p.to_page(v)));
    } else if (const auto* c = std::get_if<CircleShape>(&item.shape)) {
      CHECK(plot.contains(p.to_page(c->center + Vec2(c->radius, c->radius))));
      CHECK(plot.contains(p.to_page(c->center - Vec2(c->radius, c->radius))));
    } else if (const auto* m = std::get_if<MarkerShape>(&item.shape)) {
      const Vec2 at = p.to_page(m->at);
      CHECK(plot.contains(Rect{at, at}.expanded(marker_half_extent(item.look))));
    } else if (std::holds_alternative<TextShape>(item.shape)) {
      CHECK(plot.contains(p.scene_texts.at(text++).box));
    }
  }
}

Look line_look(double width = 1.0) {
  Look l;
  l.width_pt = width;
  return l;
}

// An empty panel showing the square [-2, 2]^2; geometry added by the caller.
Panel square_panel() {
  Panel p;
  p.bounds = Rect{Vec2(-2, -2), Vec2(2, 2)};
  return p;
}

// A scene whose legend is `entries` lines long; geometry added by the caller.
Panel legend_panel(int entries) {
  Panel p;
  for (int i = 0; i < entries; ++i) {
    p.scene.add_marker(Vec2(0, 0), Look{}, {"Entry " + std::to_string(i + 1)});
  }
  p.x_label = "<i>x</i>";
  p.y_label = "<i>y</i>";
  return p;
}

// Pixels of `image` (rendered at 2 px per pt) in the page box `b` that are not white.
int non_background_pixels(const Image& image, const Rect& b) {
  int dirty = 0;
  for (int y = static_cast<int>(std::floor(b.min.y() * 2)); y < std::ceil(b.max.y() * 2); ++y) {
    for (int x = static_cast<int>(std::floor(b.min.x() * 2)); x < std::ceil(b.max.x() * 2); ++x) {
      if (image.at(x, y) != 0xFFFFFFFFu) ++dirty;
    }
  }
  return dirty;
}

// Draws the panel's geometry without its legend, and checks the legend box of `layout` covers
// only background pixels: an independent check of the placement, by pixels instead of geometry.
void check_legend_clear_by_pixels(const Figure& with_labels, const Figure& without_labels,
                                  Style style) {
  style.axes.grid = false;  // grid lines are not data: a legend may cover them
  const auto [layout, size] = resolve_render(with_labels, style);
  const auto [bare_layout, bare_size] = resolve_render(without_labels, style);
  for (std::size_t i = 0; i < layout.panels.size(); ++i) {
    const PanelLayout& p = layout.panels[i];
    if (!p.legend || !p.plot.contains(p.legend->box)) continue;
    // Same plot either way: an inside legend reserves no space.
    CHECK(bare_layout.panels[i].plot.min == p.plot.min);
    CHECK(bare_layout.panels[i].plot.max == p.plot.max);
  }
  RenderOptions options;
  options.dpi = 144.0;  // 2 px per pt
  const Image bare = render_image(without_labels, style, options);
  for (const PanelLayout& p : layout.panels) {
    if (!p.legend || !p.plot.contains(p.legend->box)) continue;
    CHECK(non_background_pixels(bare, p.legend->box) == 0);
  }
}

// The figure without legend labels (and without scene texts, unless `keep_texts`).
Figure strip_labels(Figure f, bool keep_texts = true) {
  for (Panel& p : f.panels) {
    Scene s;
    for (const Item& item : p.scene.items()) {
      std::visit(
          [&](const auto& shape) {
            using T = std::decay_t<decltype(shape)>;
            if constexpr (std::is_same_v<T, PathShape>) {
              s.add_path(shape.points, shape.closed, item.look, {"", item.options.z});
            } else if constexpr (std::is_same_v<T, CircleShape>) {
              s.add_circle(shape.center, shape.radius, item.look, {"", item.options.z});
            } else if constexpr (std::is_same_v<T, MarkerShape>) {
              s.add_marker(shape.at, item.look, {"", item.options.z});
            } else if constexpr (std::is_same_v<T, ArrowShape>) {
              s.add_arrow(shape.at, shape.direction, item.look, shape.head_pt, {"", item.options.z});
            } else if constexpr (std::is_same_v<T, TextShape>) {
              if (keep_texts) s.add_text(shape, item.options.z);
            }
          },
          item.shape);
    }
    p.scene = s;
    p.legend = LegendPosition::none;
  }
  return f;
}

}  // namespace

TEST_SUITE("figure") {
  TEST_CASE("nice_step: 1, 2 or 5 times a power of ten, at or above the raw step") {
    CHECK(nice_step(0.13) == doctest::Approx(0.2));
    CHECK(nice_step(0.3) == doctest::Approx(0.5));
    CHECK(nice_step(0.7) == doctest::Approx(1.0));
    CHECK(nice_step(1.0) == doctest::Approx(1.0));
    CHECK(nice_step(2.5) == doctest::Approx(5.0));
    CHECK(nice_step(7.0) == doctest::Approx(10.0));
    CHECK(nice_step(0.001) == doctest::Approx(0.001));
    CHECK(nice_step(3e6) == doctest::Approx(5e6));
    CHECK_THROWS_AS(nice_step(0.0), Error);
  }

  TEST_CASE("ticks_in: multiples of the step, zero exact") {
    const std::vector<double> t = ticks_in(-1.05, 1.05, 0.5);
    REQUIRE(t.size() == 5);
    CHECK(t[0] == doctest::Approx(-1.0));
    CHECK(t[2] == 0.0);
    CHECK_FALSE(std::signbit(t[2]));
    CHECK(t[4] == doctest::Approx(1.0));
    CHECK(ticks_in(0.1, 0.3, 0.1).size() == 3);  // ends kept despite rounding
    CHECK(ticks_in(0.01, 0.09, 0.1).empty());
  }

  TEST_CASE("format_tick: decimals for the step, no -0, true minus, powers of ten") {
    CHECK(format_tick(0.0, 1.0) == "0");
    CHECK(format_tick(-0.0, 1.0) == "0");
    CHECK(format_tick(-1e-17, 0.5) == "0.0");
    CHECK(format_tick(1.5, 0.5) == "1.5");
    CHECK(format_tick(-1.0, 0.5) == "\u22121.0");
    CHECK(format_tick(0.3, 0.1) == "0.3");
    CHECK(format_tick(0.05, 0.05) == "0.05");
    CHECK(format_tick(20.0, 20.0) == "20");
    CHECK(format_tick(-2e5, 1e5) == "\u22122×10<sup>5</sup>");
    CHECK(format_tick(3e-5, 1e-5) == "3×10<sup>\u22125</sup>");
  }

  TEST_CASE("layout_figure: equal aspect, nice ticks, no overlapping text, in every style") {
    for (const std::string name : {"paper", "slides", "web"}) {
      CAPTURE(name);
      const Style s = samples::style(name);
      for (const Figure& f : {samples::one_panel(s), samples::two_panels(s)}) {
        const FigureLayout fl = layout_figure(f, s);
        check_layout(fl);
        for (std::size_t i = 0; i < f.panels.size(); ++i) check_contains_items(f.panels[i], fl.panels[i]);
        if (s.size().height_pt > 0.0) CHECK(fl.height_pt == s.size().height_pt);
        CHECK(fl.width_pt == s.size().width_pt);
      }
    }
  }

  TEST_CASE("layout_figure: a subfigure, a grid, explicit sizes") {
    const Style s = samples::style("paper");
    Figure sub = samples::one_panel(s);
    sub.size = "subfigure";
    check_layout(layout_figure(sub, s));
    Figure grid;
    for (int i = 0; i < 4; ++i) grid.panels.push_back(samples::game_panel(s, i % 2));
    grid.columns = 2;
    grid.shared_legend = true;
    grid.size = "wide";
    const FigureLayout g = layout_figure(grid, s);
    check_layout(g);
    REQUIRE(g.panels.size() == 4);
    CHECK(g.panels[2].plot.min.y() > g.panels[0].plot.max.y());  // second row below the first
    CHECK(g.panels[1].plot.min.y() == g.panels[0].plot.min.y());  // rows aligned
    CHECK(g.legend);
    Figure fixed = samples::one_panel(s);
    fixed.width_pt = 300;
    fixed.height_pt = 150;
    const FigureLayout fx = layout_figure(fixed, s);
    check_layout(fx);
    CHECK(fx.height_pt == 150.0);
  }

  TEST_CASE("layout_figure: explicit bounds are padded to the plot aspect, never distorted") {
    const Style s = samples::style("web");
    Figure f;
    Panel p = samples::game_panel(s);
    p.bounds = Rect{Vec2(-1, -1), Vec2(1, 1)};
    f.panels.push_back(p);
    const FigureLayout fl = layout_figure(f, s);
    const PanelLayout& pl = fl.panels[0];
    CHECK(pl.world.contains(*p.bounds, 1e-9));
    CHECK(pl.world.width() * pl.scale == doctest::Approx(pl.plot.width()));
    CHECK(pl.world.height() * pl.scale == doctest::Approx(pl.plot.height()));
    // The plot is wider than high: the height is exactly the bounds', the width padded.
    CHECK(pl.world.height() == doctest::Approx(2.0));
    CHECK(pl.world.width() > 2.0);
  }

  TEST_CASE("layout_figure: the legend takes the one free corner when data fills three") {
    const Style s = samples::style("paper");
    struct Case {
      std::vector<Vec2> corners;  // filled corners
      LegendPosition expected;
    };
    const Case cases[] = {
        {{Vec2(1, 1), Vec2(-1, 1), Vec2(-1, -1)}, LegendPosition::lower_right},
        {{Vec2(1, 1), Vec2(-1, 1), Vec2(1, -1)}, LegendPosition::lower_left},
        {{Vec2(-1, 1), Vec2(-1, -1), Vec2(1, -1)}, LegendPosition::upper_right},
        {{Vec2(1, 1), Vec2(-1, -1), Vec2(1, -1)}, LegendPosition::upper_left},
    };
    for (const Case& c : cases) {
      Figure f;
      f.size = "column";
      Panel p = legend_panel(3);
      Look fill;
      fill.fill = Color{0.2, 0.4, 0.8, 0.5};
      for (const Vec2& k : c.corners) {
        // A blob filling the corner quarter of the [-2, 2] square.
        p.scene.add_path({k * 2.0, Vec2(k.x() * 2.0, 0), Vec2(0, 0), Vec2(0, k.y() * 2.0)}, true,
                         fill);
      }
      f.panels.push_back(p);
      const FigureLayout fl = layout_figure(f, s);
      REQUIRE(fl.panels[0].legend);
      CHECK(fl.panels[0].legend->position == c.expected);
      check_layout(fl);
      check_legend_clear_by_pixels(f, strip_labels(f), s);
    }
  }

  TEST_CASE("layout_figure: a long diagonal does not block the corners it misses") {
    // The diagonal's bounding box covers the whole plot; its pixels leave two corners free.
    const Style s = samples::style("web");
    Figure f;
    Panel p = legend_panel(2);
    p.scene.add_path({Vec2(-5, -5), Vec2(5, 5)}, false, line_look(3.0));
    f.panels.push_back(p);
    f.size = "square";
    const FigureLayout fl = layout_figure(f, s);
    REQUIRE(fl.panels[0].legend);
    const LegendPosition pos = fl.panels[0].legend->position;
    CHECK((pos == LegendPosition::upper_left || pos == LegendPosition::lower_right));
    check_legend_clear_by_pixels(f, strip_labels(f), s);
  }

  TEST_CASE("layout_figure: the legend avoids drawn geometry in the game scenes") {
    for (const std::string name : {"paper", "slides", "web"}) {
      CAPTURE(name);
      const Style s = samples::style(name);
      for (int variant = 0; variant < 2; ++variant) {
        Figure f;
        Panel p = samples::game_panel(s, variant);
        f.panels.push_back(p);
        check_layout(layout_figure(f, s));
        check_legend_clear_by_pixels(f, strip_labels(f), s);
      }
    }
  }

  TEST_CASE("layout_figure: a label that avoids data moves off a line, checked by pixels") {
    const Style s = samples::style("paper");
    // A marker at the origin and a thick vertical line just right of it, where a label anchored
    // west (to the right of the point) would sit.
    auto figure = [](bool avoid) {
      Figure f;
      f.size = "column";
      Panel p = square_panel();
      p.scene.add_marker(Vec2(0, 0), Look{});
      p.scene.add_path({Vec2(0.25, -1.5), Vec2(0.25, 1.5)}, false, line_look(2.0));
      TextShape label{Vec2(0, 0), "<i>x</i><sub>E</sub>(0)", Vec2(4, 0), Anchor::west};
      label.avoid_data = avoid;
      p.scene.add_text(label);
      f.panels.push_back(p);
      return f;
    };
    const auto label_box = [&](const Figure& f) { return layout_figure(f, s).panels[0].scene_texts.at(0).box; };
    const Figure fixed = figure(false), moving = figure(true);
    const FigureLayout fl = layout_figure(moving, s);
    check_layout(fl);
    const PanelLayout& p = fl.panels[0];
    const Vec2 point = p.to_page(Vec2(0, 0));
    const double line_x = p.to_page(Vec2(0.25, 0)).x();
    // Without avoid_data the label covers the line; with it, the nearest free place is above the
    // point (the two diagonals on the right still meet the line), centred over it.
    CHECK(label_box(fixed).min.x() < line_x);
    CHECK(label_box(fixed).max.x() > line_x);
    const Rect moved = p.scene_texts.at(0).box;
    CHECK(moved.center().x() == doctest::Approx(point.x()));
    CHECK(moved.max.y() == doctest::Approx(point.y() - 4.0));
    CHECK(moved.max.x() < line_x - 1.0);
    // By pixels: the geometry drawn without the label leaves its box blank.
    Style bare_style = s;
    bare_style.axes.grid = false;
    RenderOptions options;
    options.dpi = 144.0;  // 2 px per pt
    const Figure bare = strip_labels(moving, false);
    const Image image = render_image(bare, bare_style, options);
    REQUIRE(layout_figure(bare, bare_style).panels[0].plot.min == p.plot.min);
    CHECK(non_background_pixels(image, label_box(fixed)) > 0);
    CHECK(non_background_pixels(image, moved) == 0);
  }

  TEST_CASE("layout_figure: a label with no free place takes the one covering least") {
    const Style s = samples::style("paper");
    Figure f;
    f.size = "column";
    Panel p = square_panel();
    // A grid of thin lines through every place, and one thick line right of the point: every
    // place is covered, the right-hand ones most.
    for (double v = -1.9; v <= 1.9; v += 0.1) {
      p.scene.add_path({Vec2(v, -1.9), Vec2(v, 1.9)}, false, line_look(0.2));
    }
    p.scene.add_path({Vec2(0.2, -1.9), Vec2(0.2, 1.9)}, false, line_look(12.0));
    TextShape label{Vec2(0, 0), "label", Vec2(4, 0), Anchor::west};
    label.avoid_data = true;
    p.scene.add_text(label);
    f.panels.push_back(p);
    const PanelLayout pl = layout_figure(f, s).panels[0];
    CHECK(pl.scene_texts.at(0).box.max.x() < pl.to_page(Vec2(0, 0)).x());  // moved to the left
    // It crosses lines, so it gets an outline of the background to stay legible; a label in free
    // space does not.
    CHECK(pl.scene_texts.at(0).halo_pt > 0.0);
    Figure free = f;
    free.panels[0].scene = Scene{};
    free.panels[0].scene.add_text(label);
    CHECK(layout_figure(free, s).panels[0].scene_texts.at(0).halo_pt == 0.0);
  }

  TEST_CASE("layout_figure: markers on one point are drawn nested, each later one smaller") {
    const Style s = samples::style("paper");
    Figure f;
    f.size = "column";
    Panel p = square_panel();
    Look square;
    square.marker = Marker::square;
    square.marker_size_pt = 4.0;
    p.scene.add_marker(Vec2(0, 0), square, {"", 1});
    p.scene.add_marker(Vec2(0, 0), square, {"", 3});       // drawn last: smallest
    p.scene.add_marker(Vec2(0.001, 0), square, {"", 2});   // on the first, under the second
    p.scene.add_marker(Vec2(1.5, 1.5), square, {"", 4});   // apart: its own size
    f.panels.push_back(p);
    const PanelLayout pl = layout_figure(f, s).panels[0];
    REQUIRE(pl.marker_sizes_pt.size() == 4);
    CHECK(pl.marker_sizes_pt[0] == 4.0);
    CHECK(pl.marker_sizes_pt[2] == doctest::Approx(0.6 * 4.0));
    CHECK(pl.marker_sizes_pt[1] == doctest::Approx(0.6 * 0.6 * 4.0));
    CHECK(pl.marker_sizes_pt[3] == 4.0);
  }

  TEST_CASE("layout_figure: with no free spot inside, the legend goes outside") {
    const Style paper = samples::style("paper");
    Figure f;
    Panel p = legend_panel(4);
    Look fill;
    fill.fill = Color{0, 0, 0, 0.2};
    // Far larger than the explicit bounds: covers the plot whatever its aspect.
    p.scene.add_path({Vec2(-50, -50), Vec2(50, -50), Vec2(50, 50), Vec2(-50, 50)}, true, fill);
    p.bounds = Rect{Vec2(-1, -1), Vec2(1, 1)};
    f.panels.push_back(p);
    // Automatic height: the figure grows below the plot.
    FigureLayout fl = layout_figure(f, paper);
    REQUIRE(fl.panels[0].legend);
    CHECK(fl.panels[0].legend->position == LegendPosition::outside_below);
    check_layout(fl);
    // Fixed 16:9 height: beside the plot.
    const Style slides = samples::style("slides");
    fl = layout_figure(f, slides);
    REQUIRE(fl.panels[0].legend);
    CHECK(fl.panels[0].legend->position == LegendPosition::outside_right);
    check_layout(fl);
    // Forced positions are honoured, and none draws no legend.
    f.panels[0].legend = LegendPosition::upper_left;
    CHECK(layout_figure(f, paper).panels[0].legend->position == LegendPosition::upper_left);
    f.panels[0].legend = LegendPosition::none;
    CHECK_FALSE(layout_figure(f, paper).panels[0].legend);
  }

  TEST_CASE("layout_figure: ticks suit the panel size") {
    const Style s = samples::style("paper");
    Figure f;
    Panel p;
    p.scene.add_path({Vec2(0, 0), Vec2(100, 60)}, false, line_look());
    f.panels.push_back(p);
    f.size = "subfigure";
    const FigureLayout small = layout_figure(f, s);
    f.size = "wide";
    const FigureLayout wide = layout_figure(f, s);
    check_layout(small);
    check_layout(wide);
    CHECK(small.panels[0].x_ticks.size() <= 6);
    CHECK(wide.panels[0].x_ticks.size() > small.panels[0].x_ticks.size());
  }

  TEST_CASE("layout_figure: a caption wraps to the figure width") {
    const Style s = samples::style("paper");
    const FigureLayout fl = layout_figure(samples::two_panels(s), s);
    REQUIRE(fl.caption);
    CHECK(fl.caption->wrap_width_pt > 0.0);
    CHECK(fl.caption->box.width() <= fl.width_pt);
    CHECK(fl.caption->box.height() > 2.0 * s.page.caption_font_size_pt);  // two lines or more
  }

  TEST_CASE("layout_figure: a style with page.caption: none lays out no caption, the rest as before") {
    const Style s = samples::style("paper");
    const std::string text = read_file(std::string(TPTDG_SOURCE_DIR) + "/templates/styles/paper.yaml");
    const std::string key = "  caption_gap: 4\n";
    REQUIRE(text.find(key) != std::string::npos);
    std::string none_text = text;
    none_text.insert(none_text.find(key) + key.size(), "  caption: none\n");
    const Style none = load_style_text(none_text, "none.yaml", samples::k_roles);
    CHECK(none.page.caption == CaptionPosition::none);
    const Figure f = samples::two_panels(s);
    const FigureLayout with = layout_figure(f, s), without = layout_figure(f, none);
    REQUIRE(with.caption);
    CHECK_FALSE(without.caption);
    // Only the caption and its gap went: the panels keep their size.
    CHECK(without.height_pt == doctest::Approx(with.height_pt - with.caption->box.height() - s.page.caption_gap_pt));
    CHECK(without.panels[0].plot.width() == doctest::Approx(with.panels[0].plot.width()));
    std::string bad = text;
    bad.insert(bad.find(key) + key.size(), "  caption: above\n");
    CHECK_THROWS_WITH_AS(load_style_text(bad, "bad.yaml", samples::k_roles), doctest::Contains("use one of: below, none"), Error);
  }

  TEST_CASE("layout_figure: bad input throws tptdg::Error naming the problem") {
    const Style s = samples::style("paper");
    CHECK_THROWS_WITH_AS(layout_figure(Figure{}, s), doctest::Contains("no panels"), Error);
    Figure f = samples::one_panel(s);
    f.panels[0].x_label = "<i>x";
    CHECK_THROWS_WITH_AS(layout_figure(f, s), doctest::Contains("bad text markup '<i>x'"), Error);
    f = samples::one_panel(s);
    f.panels[0].bounds = Rect{Vec2(0, 0), Vec2(0, 1)};
    CHECK_THROWS_WITH_AS(layout_figure(f, s), doctest::Contains("bounds"), Error);
    f = samples::one_panel(s);
    f.size = "poster";
    CHECK_THROWS_WITH_AS(layout_figure(f, s), doctest::Contains("no figure size 'poster'"), Error);
    f = samples::one_panel(s);
    f.width_pt = 30;
    CHECK_THROWS_WITH_AS(layout_figure(f, s), doctest::Contains("too small"), Error);
    f = samples::one_panel(s);
    f.panels[0].scene.add_text({Vec2(0, 0), "a & b"});
    CHECK_THROWS_WITH_AS(layout_figure(f, s), doctest::Contains("&amp;"), Error);
  }

  TEST_CASE("layout_figure: a character in none of the style's fonts is an error naming it and the text") {
    const Style s = samples::style("paper");
    Figure f = samples::one_panel(s);
    f.caption = "Fig. 1. x \u2208 \u211B<sub>c</sub> (the fallback has these)";
    CHECK_NOTHROW(layout_figure(f, s));
    for (const auto& sample : std::vector<std::pair<std::string, std::string>>{
             {"Fig. 1. capture \u4E2D here", "U+4E2D '\u4E2D'"}, {"smile \U0001F600", "U+1F600 '\U0001F600'"}}) {
      const std::string& text = sample.first;  // not a structured binding: CAPTURE takes it by reference
      const std::string& code = sample.second;
      CAPTURE(text);
      f.caption = text;
      const std::string message =
          "caption: " + code + " is in none of the style's fonts (TeX Gyre Termes, STIXGeneral), in the text \"" + text + "\"";
      CHECK_THROWS_WITH_AS(layout_figure(f, s), doctest::Contains(message.c_str()), Error);
    }
    // Without the fallback, TeX Gyre Termes alone has no U+2208: no other installed font fills in.
    Style termes_only = s;
    termes_only.page.fonts.families = {"TeX Gyre Termes"};
    std::erase_if(termes_only.page.fonts.files, [](const std::string& file) { return file.find("STIX") != std::string::npos; });
    REQUIRE(termes_only.page.fonts.files.size() == 4);
    f = samples::one_panel(termes_only);
    f.panels[0].x_label = "<i>x</i> \u2208 <i>X</i>";
    CHECK_THROWS_WITH_AS(layout_figure(f, termes_only), doctest::Contains("x label: U+2208"), Error);
  }
}
