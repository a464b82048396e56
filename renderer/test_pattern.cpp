#include "tptdg/render/test_pattern.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <tuple>

#include "tptdg/error.hpp"

namespace tptdg::render {
namespace {

constexpr double k_pi = 3.14159265358979323846;
constexpr int k_marker_blocks = 2;  // one black block on each side of the bits

struct CounterGeometry {
  int block, pitch, x0, y0;
};

CounterGeometry counter_geometry(int width) {
  const int block = std::max(2, width / 100);
  return CounterGeometry{block, block + std::max(1, block / 2), block, block};
}

struct Point {
  double x, y;
};

Point evader(double t) {
  return {-1.25 + 1.1 * t + 0.18 * std::sin(3.0 * k_pi * t),
          0.55 * std::cos(1.3 * k_pi * t) * (1.0 - 0.35 * t)};
}

Point pursuer(double t) {
  return {1.3 - 1.55 * t + 0.08 * std::cos(5.0 * t), -0.65 + 0.95 * t + 0.15 * std::sin(4.0 * t)};
}

}  // namespace

void draw_test_pattern(Image& frame, int index, int count) {
  if (frame.width < 64 || frame.height < 48 ||
      frame.pixels.size() != static_cast<std::size_t>(frame.width) * frame.height) {
    throw Error("test pattern frame is " + std::to_string(frame.width) + "x" +
                std::to_string(frame.height) + " px; use at least 64x48");
  }
  const int w = frame.width, h = frame.height;
  // Image's stride (width * 4) is always Cairo's ARGB32 stride, so draw in place.
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(
      cairo_image_surface_create_for_data(reinterpret_cast<unsigned char*>(frame.pixels.data()),
                                          CAIRO_FORMAT_ARGB32, w, h, w * 4),
      &cairo_surface_destroy);
  std::unique_ptr<cairo_t, decltype(&cairo_destroy)> owner(cairo_create(surface.get()),
                                                           &cairo_destroy);
  cairo_t* cr = owner.get();
  const double s = std::min(w / 1280.0, h / 720.0);

  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);

  // Plot area and world -> pixel mapping, x in [-1.6, 1.6], y in [-0.9, 0.9].
  const double left = 0.08 * w, right = 0.97 * w, top = 0.14 * h, bottom = 0.92 * h;
  const auto px = [&](Point p) {
    return Point{left + (p.x + 1.6) / 3.2 * (right - left),
                 bottom - (p.y + 0.9) / 1.8 * (bottom - top)};
  };

  // Grid and frame.
  cairo_set_line_width(cr, std::max(1.0, 1.0 * s));
  cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
  for (int k = 1; k < 8; ++k) {
    const double x = left + k * (right - left) / 8.0;
    cairo_move_to(cr, x, top);
    cairo_line_to(cr, x, bottom);
  }
  for (int k = 1; k < 6; ++k) {
    const double y = top + k * (bottom - top) / 6.0;
    cairo_move_to(cr, left, y);
    cairo_line_to(cr, right, y);
  }
  cairo_stroke(cr);
  cairo_set_source_rgb(cr, 0.15, 0.15, 0.15);
  cairo_set_line_width(cr, std::max(1.0, 1.5 * s));
  cairo_rectangle(cr, left, top, right - left, bottom - top);
  cairo_stroke(cr);

  // Level curves around the target, a few thousand anti-aliased segments as in real figures.
  const Point centre = px({0.1, -0.1});
  const double radius = 0.28 / 3.2 * (right - left);
  cairo_set_source_rgb(cr, 0.62, 0.70, 0.85);
  cairo_set_line_width(cr, 1.0 * s + 0.3);
  for (int level = 1; level <= 6; ++level) {
    constexpr int k_segments = 300;
    for (int k = 0; k <= k_segments; ++k) {
      const double a = 2.0 * k_pi * k / k_segments;
      const double r =
          radius * (1.0 + 0.55 * level) * (1.0 + 0.06 * level * std::cos(3.0 * a + level));
      const double x = centre.x + 1.25 * r * std::cos(a), y = centre.y + r * std::sin(a);
      if (k == 0)
        cairo_move_to(cr, x, y);
      else
        cairo_line_to(cr, x, y);
    }
    cairo_close_path(cr);
  }
  cairo_stroke(cr);

  // Target disk.
  cairo_arc(cr, centre.x, centre.y, radius, 0, 2 * k_pi);
  cairo_set_source_rgb(cr, 0.80, 0.92, 0.80);
  cairo_fill_preserve(cr);
  cairo_set_source_rgb(cr, 0.10, 0.45, 0.10);
  cairo_set_line_width(cr, 2.0 * s + 0.5);
  cairo_stroke(cr);

  // Trajectories up to the current time, and the players as dots.
  const double t = count > 1 ? static_cast<double>(index) / (count - 1) : 1.0;
  const int samples = std::max(2, static_cast<int>(400 * t) + 2);
  const auto trail = [&](Point (*path)(double), double r, double g, double b) {
    for (int k = 0; k < samples; ++k) {
      const Point p = px(path(t * k / (samples - 1)));
      if (k == 0)
        cairo_move_to(cr, p.x, p.y);
      else
        cairo_line_to(cr, p.x, p.y);
    }
    cairo_set_source_rgb(cr, r, g, b);
    cairo_set_line_width(cr, 2.5 * s + 0.5);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_stroke(cr);
  };
  trail(evader, 0.12, 0.47, 0.71);
  trail(pursuer, 0.84, 0.15, 0.16);

  // A dashed circle that breathes, like an Apollonius circle.
  const Point e = px(evader(t)), p = px(pursuer(t));
  const double dash[2] = {8.0 * s + 1, 5.0 * s + 1};
  cairo_set_dash(cr, dash, 2, 0);
  cairo_set_source_rgb(cr, 0.85, 0.65, 0.10);
  cairo_set_line_width(cr, 1.5 * s + 0.5);
  cairo_arc(cr, e.x, e.y,
            (0.5 + 0.3 * std::sin(2 * k_pi * t)) * std::hypot(e.x - p.x, e.y - p.y) * 0.5 + 4, 0,
            2 * k_pi);
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0);
  for (const auto& [q, r, g, b] :
       {std::tuple{e, 0.12, 0.47, 0.71}, std::tuple{p, 0.84, 0.15, 0.16}}) {
    cairo_arc(cr, q.x, q.y, 7.0 * s + 1.5, 0, 2 * k_pi);
    cairo_set_source_rgb(cr, r, g, b);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 1.2 * s + 0.3);
    cairo_stroke(cr);
  }

  // A label, as real frames carry a time stamp.
  char label[64];
  std::snprintf(label, sizeof label, "t = %.2f s   frame %d", t * 10.0, index);
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, std::max(8.0, 22.0 * s));
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  cairo_move_to(cr, 0.62 * w, 0.09 * h);
  cairo_show_text(cr, label);

  // The frame counter: a black marker, 16 bits most significant first, a black marker.
  const CounterGeometry g = counter_geometry(w);
  const int blocks = k_test_pattern_bits + k_marker_blocks;
  for (int k = 0; k < blocks; ++k) {
    const bool marker = k == 0 || k == blocks - 1;
    const bool bit = !marker && ((index >> (k_test_pattern_bits - k)) & 1) != 0;
    if (marker || bit) {
      cairo_set_source_rgb(cr, 0, 0, 0);
    } else {
      cairo_set_source_rgb(cr, 1, 1, 1);
    }
    cairo_rectangle(cr, g.x0 + k * g.pitch, g.y0, g.block, g.block);
    cairo_fill(cr);
  }
  cairo_surface_flush(surface.get());
}

int read_test_pattern_index(const Image& frame) {
  if (frame.width < 64 || frame.height < 48) return -1;
  const CounterGeometry g = counter_geometry(frame.width);
  const int blocks = k_test_pattern_bits + k_marker_blocks;
  // Mean luma of the inner half of a block, so compression ringing at its edges does not count.
  const auto dark = [&](int k) {
    const int x0 = g.x0 + k * g.pitch + g.block / 4, y0 = g.y0 + g.block / 4;
    const int n = std::max(1, g.block / 2);
    double sum = 0.0;
    for (int y = y0; y < y0 + n; ++y) {
      for (int x = x0; x < x0 + n; ++x) {
        const std::uint32_t p = frame.at(x, y);
        sum += 0.299 * ((p >> 16) & 0xFF) + 0.587 * ((p >> 8) & 0xFF) + 0.114 * (p & 0xFF);
      }
    }
    return sum / (n * n) < 128.0;
  };
  if (!dark(0) || !dark(blocks - 1)) return -1;
  int index = 0;
  for (int k = 1; k <= k_test_pattern_bits; ++k) index = (index << 1) | (dark(k) ? 1 : 0);
  return index;
}

}  // namespace tptdg::render
