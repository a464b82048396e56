#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "render_samples.hpp"
#include "tptdg/render/cairo_canvas.hpp"
#include "tptdg/render/frame_renderer.hpp"

using namespace tptdg;
using namespace tptdg::render;

namespace {

// Frame `k` of a synthetic animation whose moving items cross everything the static part holds:
// a still target under them and a still label over them, a legend inside the plot, grid lines,
// a still start marker that a moving marker passes (nested marker sizes), a moving status text.
Figure frame(const Style& s, int k, Vec2 still_at = Vec2(-1.0, -1.0)) {
  Panel p;
  p.bounds = Rect{Vec2(-2.0, -1.5), Vec2(2.0, 1.5)};
  p.legend = LegendPosition::upper_right;
  p.x_label = "<i>x</i>";
  p.y_label = "<i>y</i>";
  p.title = "(a) Frames";
  Scene& sc = p.scene;
  const double t = 0.1 * k;
  const Vec2 mover(-2.0 + 0.3 * k, 1.4 - 0.2 * k);
  sc.add_path(samples::ellipse(Vec2(0, 0), 1.2, 0.8), true, s.role("target"), {"Target", 0, true});
  sc.add_circle(Vec2(0.5 * std::cos(t), 0.5 * std::sin(t)), 0.9 + 0.05 * k, s.role("dominance"), {"Dominance", -5});
  sc.add_path({Vec2(-1.8, 0.0), mover, Vec2(1.9, 1.4)}, false, s.role("pursuer_path"), {"Pursuer", 3});
  sc.add_marker(still_at, s.role("pursuer_start"), {"Pursuer", 5, true});
  sc.add_marker(k == 4 ? still_at : mover, s.role("pursuer_final"), {"Pursuer", 4});
  sc.add_path({Vec2(-2.0, 1.2), Vec2(2.0, 1.2)}, false, s.role("barrier"), {"Above", 9, true});
  sc.add_text({mover, "<i>t</i> = " + std::to_string(k), {4.0, 4.0}, Anchor::south_west}, 6);
  Figure f;
  f.panels.push_back(std::move(p));
  f.caption = "A caption that stays the same on every frame.";
  return f;
}

// A second panel without moving items beside the first.
Figure two_panels(const Style& s, int k) {
  Figure f = frame(s, k);
  Panel still;
  still.bounds = Rect{Vec2(-1.0, -1.0), Vec2(1.0, 1.0)};
  still.scene.add_path(samples::ellipse(Vec2(0, 0), 0.8, 0.5), true, s.role("target"), {"Target", 0, true});
  f.panels.push_back(std::move(still));
  return f;
}

int differing_pixels(const Image& a, const Image& b) {
  REQUIRE(a.width == b.width);
  REQUIRE(a.height == b.height);
  int n = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) n += a.pixels[i] != b.pixels[i];
  return n;
}

}  // namespace

TEST_SUITE("frame_renderer") {
  TEST_CASE("FrameRenderer: every frame equals render_image's, byte for byte, the static part drawn when it changes") {
    for (const char* name : {"paper", "slides"}) {
      CAPTURE(name);
      Style s = samples::style(name);
      s.axes.grid = true;
      const RenderOptions options{480, 320, std::nullopt};
      const FrameRenderer frames(s, options);
      Image out;
      for (int k = 0; k < 12; ++k) {
        CAPTURE(k);
        const Figure f = frame(s, k);
        frames.draw(f, out);
        CHECK(differing_pixels(out, render_image(f, s, options)) == 0);
      }
      // Drawn at frame 0, and again at 4 and 5: on frame 4 the moving marker lies on the still
      // one, which is then drawn smaller (nested), a change of the static part.
      CHECK(frames.static_draws() == 3);
    }
  }

  TEST_CASE("FrameRenderer: a still item that moves is drawn right, two panels, the buffer reused") {
    const Style s = samples::style("paper");
    const RenderOptions options{400, 300, std::nullopt};
    const FrameRenderer frames(s, options);
    Image out;
    frames.draw(frame(s, 0), out);
    const std::uint32_t* buffer = out.pixels.data();
    for (int k = 1; k < 4; ++k) {
      // The still marker moves: marked still wrongly, drawn right all the same.
      const Figure f = frame(s, k, Vec2(-1.0 + 0.2 * k, -1.0));
      frames.draw(f, out);
      CHECK(differing_pixels(out, render_image(f, s, options)) == 0);
    }
    CHECK(frames.static_draws() == 4);
    CHECK(out.pixels.data() == buffer);
    const FrameRenderer wide(s, {640, 300, std::nullopt});
    for (int k = 0; k < 6; ++k) {
      const Figure f = two_panels(s, k);
      wide.draw(f, out);
      CHECK(differing_pixels(out, render_image(f, s, {640, 300, std::nullopt})) == 0);
    }
    CHECK(wide.static_draws() == 3);  // frames 0, 4 and 5, as above
  }

  TEST_CASE("FrameRenderer: a figure with nothing moving is its static part, texts laid out past the cache bound") {
    const Style s = samples::style("paper");
    const RenderOptions options{300, 200, std::nullopt};
    Figure f;
    Panel p;
    p.scene.add_path(samples::ellipse(Vec2(0, 0), 1.0, 0.5), true, s.role("target"), {"Target", 0, true});
    f.panels.push_back(std::move(p));
    const Image first = render_image(f, s, options);
    // More distinct texts than the per-thread layout cache keeps: it starts afresh, same pixels.
    for (int i = 0; i < 1500; ++i) {
      Figure other = f;
      other.caption = "Caption " + std::to_string(i);
      layout_figure(other, s);
    }
    const FrameRenderer frames(s, options);
    Image out;
    frames.draw(f, out);
    CHECK(differing_pixels(out, first) == 0);
    CHECK(frames.static_draws() == 1);
  }
}
