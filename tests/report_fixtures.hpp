#pragma once
// Test fixtures for the report generator, made at test time rather than checked in: SVGs from
// Cairo's SVG surface (two of them define the same glyph and clip ids), PNGs from Cairo, and a
// small H.264 MP4 from ffmpeg's test source.

#include <cairo-svg.h>
#include <cairo.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "temp_dir.hpp"
#include "tptdg/render/report.hpp"

namespace report_fixtures {

using Bytes = std::vector<std::uint8_t>;

inline cairo_status_t append_to_string(void* closure, const unsigned char* data, unsigned int n) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), n);
  return CAIRO_STATUS_SUCCESS;
}

inline cairo_status_t append_to_bytes(void* closure, const unsigned char* data, unsigned int n) {
  auto* bytes = static_cast<Bytes*>(closure);
  bytes->insert(bytes->end(), data, data + n);
  return CAIRO_STATUS_SUCCESS;
}

// A small picture: a filled ellipse (the target), a clipped trajectory, a label in text.
inline void draw_scene(cairo_t* cr, double w, double h, double hue, const char* label) {
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_save(cr);
  cairo_rectangle(cr, 10, 10, w - 20, h - 20);
  cairo_clip(cr);
  cairo_save(cr);
  cairo_translate(cr, w / 2, h / 2);
  cairo_scale(cr, w / 4, h / 5);
  cairo_arc(cr, 0, 0, 1, 0, 2 * M_PI);
  cairo_restore(cr);
  cairo_set_source_rgba(cr, hue, 0.45, 1.0 - hue, 0.35);
  cairo_fill_preserve(cr);
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  cairo_set_line_width(cr, 1.5);
  cairo_stroke(cr);
  cairo_move_to(cr, 0, h * 0.9);
  for (int k = 0; k <= 60; ++k) {
    const double x = w * k / 60.0;
    cairo_line_to(cr, x, h * (0.5 + 0.35 * std::sin(k / 60.0 * 2 * M_PI + hue * 3)));
  }
  cairo_set_source_rgb(cr, 0.8, 0.1, 0.1);
  cairo_set_line_width(cr, 2.0);
  cairo_stroke(cr);
  cairo_restore(cr);
  cairo_select_font_face(cr, "DejaVu Serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, 14);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_move_to(cr, 16, 28);
  cairo_show_text(cr, label);
}

// An SVG document from Cairo's SVG surface. With `raster`, it also paints a small image surface,
// which Cairo embeds as an <image> with a data: URI.
inline std::string cairo_svg(double hue, const char* label, bool raster = false) {
  std::string svg;
  cairo_surface_t* surface = cairo_svg_surface_create_for_stream(append_to_string, &svg, 400, 260);
  cairo_t* cr = cairo_create(surface);
  draw_scene(cr, 400, 260, hue, label);
  if (raster) {
    cairo_surface_t* image = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 24, 24);
    cairo_t* icr = cairo_create(image);
    cairo_set_source_rgb(icr, 0.2, 0.6, 0.2);
    cairo_paint(icr);
    cairo_destroy(icr);
    cairo_set_source_surface(cr, image, 360, 220);
    cairo_paint(cr);
    cairo_surface_destroy(image);
  }
  cairo_destroy(cr);
  cairo_surface_finish(surface);
  cairo_surface_destroy(surface);
  return svg;
}

inline Bytes cairo_png(int w, int h, double hue, const char* label) {
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
  cairo_t* cr = cairo_create(surface);
  draw_scene(cr, w, h, hue, label);
  cairo_destroy(cr);
  Bytes png;
  cairo_surface_write_to_png_stream(surface, append_to_bytes, &png);
  cairo_surface_destroy(surface);
  return png;
}

inline Bytes read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return Bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs a shell command; returns its exit status.
inline int shell(const std::string& command) {
  const int raw = std::system(command.c_str());
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : 128;
}

// A 2-second 320x240 H.264 clip of ffmpeg's test pattern, made once per process.
inline const Bytes& test_mp4() {
  static const Bytes mp4 = [] {
    const std::string path = std::filesystem::temp_directory_path() /
                             ("tptdg-test-" + std::to_string(::getpid()) + ".mp4");
    const int rc = shell(
        "ffmpeg -nostdin -loglevel error -y -f lavfi -i testsrc2=size=320x240:rate=10 "
        "-frames:v 20 -c:v libx264 -pix_fmt yuv420p -movflags +faststart '" +
        path + "'");
    if (rc != 0)
      throw std::runtime_error("ffmpeg could not make the test video (status " +
                               std::to_string(rc) + ")");
    Bytes bytes = read_bytes(path);
    std::filesystem::remove(path);
    return bytes;
  }();
  return mp4;
}

// Two sections, each with both tables, two Cairo SVGs (sharing ids), one PNG and a video.
inline tptdg::render::ReportModel two_section_model() {
  using namespace tptdg::render;
  ReportModel model;
  model.title = "Target defense: two scenarios & <checks>";
  model.generator = "tptdg 0.1.0 (test)";
  const char* names[] = {"Circle target", "Ellipse target <b>"};
  for (int s = 0; s < 2; ++s) {
    ReportSection section;
    section.heading = names[s];
    section.parameters.rows = {{"Pursuer speed", s == 0 ? "1.000" : "1.250", "m/s"},
                               {"Evader speed", "0.500", "m/s"},
                               {"Speed ratio", s == 0 ? "0.5000" : "0.4000", ""},
                               {"Capture radius", "0.100", "m"},
                               {"Target", s == 0 ? "circle r = 1" : "ellipse a = 2, b = 1", ""}};
    section.solution.rows = {{"Winner", s == 0 ? "pursuer" : "evader", ""},
                             {"Value of the game", s == 0 ? "0.73215" : "-0.11850", "m"},
                             {"Attack point", s == 0 ? "(0.7071, 0.7071)" : "(1.9000, 0.3122)", ""},
                             {"Capture time", s == 0 ? "3.41592" : "12.00000", "s"},
                             {"Note", "x < y && y > z", ""}};
    const double hue = s == 0 ? 0.2 : 0.8;
    section.figures.push_back(svg_figure(cairo_svg(hue, "Barrier"), "Barrier curve and target.",
                                         "Barrier curve around the target"));
    section.figures.push_back(svg_figure(cairo_svg(1.0 - hue, "Trajectories", true),
                                         "Optimal trajectories of both players.",
                                         "Trajectories of pursuer and evader"));
    section.figures.push_back(png_figure(cairo_png(480, 300, hue, "Value"),
                                         "Value function (raster).", "Value function as an image"));
    section.video = ReportVideo{test_mp4(), cairo_png(320, 240, hue, "Poster"),
                                "Simulated pursuit, 2 s.", "Animation of the pursuit"};
    model.sections.push_back(std::move(section));
  }
  return model;
}

// A scratch directory removed at scope exit.
struct ScratchDir : TempDir {
  ScratchDir() : TempDir("report-test") {}
};

}  // namespace report_fixtures
