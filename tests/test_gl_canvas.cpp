// Tests of the OSMesa 3-D canvas: scene validation, mesh builders, camera framing and projection,
// and rendered pixels (colours, depth, MSAA, determinism, threads).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <thread>
#include <vector>

#include "tptdg/error.hpp"
#include "tptdg/render/gl_axes.hpp"
#include "tptdg/render/gl_camera.hpp"
#include "tptdg/render/gl_canvas.hpp"
#include "tptdg/render/gl_mesh.hpp"
#include "tptdg/render/gl_scene.hpp"

using namespace tptdg::render;

namespace {

struct Rgba {
  int a, r, g, b;
};

Rgba unpack(std::uint32_t p) {
  return {static_cast<int>(p >> 24), static_cast<int>((p >> 16) & 0xFF),
          static_cast<int>((p >> 8) & 0xFF), static_cast<int>(p & 0xFF)};
}

Rgba pixel_at(const Image& image, double x, double y) {
  return unpack(image.at(static_cast<int>(std::floor(x)), static_cast<int>(std::floor(y))));
}

// An axis-aligned quad in the plane z = `z`, flat colour.
GlMesh quad(double x0, double y0, double x1, double y1, double z, GlColor color, bool lit = false) {
  GlMesh mesh;
  mesh.positions = {Vec3(x0, y0, z), Vec3(x1, y0, z), Vec3(x1, y1, z), Vec3(x0, y1, z)};
  mesh.triangles = {0, 1, 2, 0, 2, 3};
  mesh.color = color;
  mesh.lit = lit;
  return mesh;
}

GlCamera top_view() {
  GlCamera camera;
  camera.azimuth_deg = -90.0;
  camera.elevation_deg = 90.0;
  camera.projection = GlProjection::orthographic;
  return camera;
}

constexpr GlColor k_red{1.0f, 0.0f, 0.0f, 1.0f};
constexpr GlColor k_green{0.0f, 1.0f, 0.0f, 1.0f};
constexpr GlColor k_blue{0.0f, 0.0f, 1.0f, 1.0f};

double cone(double x, double y) { return std::sqrt(x * x + y * y) - 1.0; }

GlScene landscape(int n) {
  GlGrid grid{-2.0, 2.0, -2.0, 2.0, n, n, {}};
  grid.z.resize(static_cast<std::size_t>(n) * n);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const double x = -2.0 + 4.0 * i / (n - 1);
      const double y = -2.0 + 4.0 * j / (n - 1);
      grid.z[static_cast<std::size_t>(j) * n + i] = cone(x, y);
    }
  }
  GlScene scene;
  scene.meshes.push_back(make_height_field(
      grid, [](const Vec3& p) { return p.z() >= 0.0 ? k_blue : k_red; }));
  GlPolyline contour;
  contour.closed = true;
  contour.width_px = 2.0;
  for (int k = 0; k < 256; ++k) {
    const double a = 2.0 * M_PI * k / 256;
    contour.points.emplace_back(std::cos(a), std::sin(a), 0.0);
  }
  scene.lines.push_back(contour);
  return scene;
}

}  // namespace

TEST_SUITE("gl_canvas") {
  TEST_CASE("render: a flat coloured quad fills its centre and leaves the background") {
    GlScene scene;
    scene.background = GlColor::rgb(0x336699);
    scene.meshes.push_back(quad(-1, -1, 1, 1, 0, k_green));
    GlCamera camera = top_view();
    camera.margin_px = 20;
    GlCanvas canvas;
    const GlView view = make_view(scene, camera, 200, 120);
    const Image image = canvas.render(scene, view);
    REQUIRE(image.width == 200);
    REQUIRE(image.height == 120);
    CHECK(image.at(100, 60) == 0xFF00FF00u);
    CHECK(image.at(90, 50) == 0xFF00FF00u);
    // Square quad fitted to 80 px high (120 - 2 * 20) sits in x 60..140: outside is background.
    CHECK(image.at(5, 60) == 0xFF336699u);
    CHECK(image.at(195, 5) == 0xFF336699u);
    CHECK(image.at(100, 3) == 0xFF336699u);
  }

  TEST_CASE("render: a transparent background stays transparent (premultiplied zero)") {
    GlScene scene;
    scene.background = GlColor{1.0f, 1.0f, 1.0f, 0.0f};
    scene.meshes.push_back(quad(-1, -1, 1, 1, 0, GlColor{0.0f, 0.0f, 1.0f, 0.5f}));
    const Image image = render_gl(scene, top_view(), 100, 100);
    CHECK(image.at(1, 1) == 0x00000000u);
    const Rgba c = unpack(image.at(50, 50));
    CHECK(c.a == doctest::Approx(128).epsilon(0.02));
    CHECK(c.b == doctest::Approx(128).epsilon(0.02));  // premultiplied: b <= a
    CHECK(c.r == 0);
  }

  TEST_CASE("render: a height field coloured by sign is blue where positive, red where negative") {
    const GlScene scene = landscape(200);
    GlCanvas canvas;
    const GlView view = make_view(scene, top_view(), 400, 400);
    const Image image = canvas.render(scene, view);
    for (double x : {-1.8, -1.2, -0.5, 0.0, 0.4, 1.5}) {
      for (double y : {-1.7, -0.3, 0.0, 0.6, 1.4}) {
        const double v = cone(x, y);
        if (std::abs(v) < 0.15) continue;  // too near the contour line
        const GlProjected p = view.project(Vec3(x, y, v));
        const Rgba c = pixel_at(image, p.x, p.y);
        CAPTURE(x);
        CAPTURE(y);
        // Specular highlights add a little of every channel: compare, do not expect zeros.
        if (v > 0) {
          CHECK(c.b > c.r + 80);
        } else {
          CHECK(c.r > c.b + 80);
        }
      }
    }
    // The zero contour (black, drawn on the surface) shows at its projected position.
    const GlProjected on_contour = view.project(Vec3(1.0, 0.0, 0.0));
    const Rgba c = pixel_at(image, on_contour.x, on_contour.y);
    CHECK(c.r + c.g + c.b < 60);
  }

  TEST_CASE("render: a colour map on values puts a sharp step exactly at the zero crossing") {
    GlScene scene;
    GlMesh plane = quad(-1, -1, 1, 1, 0, k_green);
    // Value x: the step at 0 runs down the middle of the image, across the quad's diagonal.
    for (const Vec3& p : plane.positions) plane.values.push_back(p.x() * 1e-3 + 1e6);
    plane.colormap = {{1e6 - 1e-3, k_red}, {1e6, k_red}, {1e6, k_blue}, {1e6 + 1e-3, k_blue}};
    scene.meshes.push_back(plane);
    GlCamera camera = top_view();
    camera.margin_px = 0;
    GlCanvas canvas(GlCanvasOptions{0, 1});  // no MSAA: every pixel is one or the other
    const Image image = canvas.render(scene, make_view(scene, camera, 101, 101));
    for (int y = 5; y < 100; y += 10) {
      CHECK(image.at(49, y) == 0xFFFF0000u);
      CHECK(image.at(51, y) == 0xFF0000FFu);
      CHECK(image.at(2, y) == 0xFFFF0000u);
      CHECK(image.at(98, y) == 0xFF0000FFu);
    }
    SUBCASE("bad colour maps are errors") {
      scene.meshes[0].colormap.resize(1);
      CHECK_THROWS_WITH_AS(validate_scene(scene), doctest::Contains("colormap has 1 stops"),
                           tptdg::Error);
      scene.meshes[0].colormap = {{1.0, k_red}, {0.0, k_blue}};
      CHECK_THROWS_WITH_AS(validate_scene(scene), doctest::Contains("non-decreasing"),
                           tptdg::Error);
      scene.meshes[0].colormap = {{0.0, k_red}, {1.0, k_blue}};
      scene.meshes[0].values.pop_back();
      CHECK_THROWS_WITH_AS(validate_scene(scene), doctest::Contains("3 values for 4"),
                           tptdg::Error);
    }
  }

  TEST_CASE("render: backdrop geometry is covered by everything else, even when nearer") {
    GlScene scene;
    GlMesh pane = quad(-1, -1, 1, 1, 1.0, k_red);  // nearer to a camera above
    pane.backdrop = true;
    scene.meshes.push_back(pane);
    scene.meshes.push_back(quad(-0.5, -0.5, 0.5, 0.5, 0.0, k_blue));
    GlPolyline grid;
    grid.points = {Vec3(-1, 0.8, 1.0), Vec3(1, 0.8, 1.0)};
    grid.color = k_green;
    grid.width_px = 3;
    grid.depth = GlDepth::backdrop;
    scene.lines.push_back(grid);
    GlCamera camera = top_view();
    camera.projection = GlProjection::perspective;
    const GlView view = make_view(scene, camera, 100, 100);
    const Image image = GlCanvas().render(scene, view);
    CHECK(image.at(50, 50) == 0xFF0000FFu);  // the data quad, though farther
    const GlProjected corner = view.project(Vec3(-0.9, -0.9, 1.0));
    CHECK(image.at(static_cast<int>(corner.x), static_cast<int>(corner.y)) == 0xFFFF0000u);
    const GlProjected line = view.project(Vec3(0.0, 0.8, 1.0));
    CHECK(image.at(static_cast<int>(line.x), static_cast<int>(line.y)) == 0xFF00FF00u);
  }

  TEST_CASE("render: an on-top line and a marker appear at project()'s pixel") {
    GlScene scene;
    scene.meshes.push_back(quad(-1, -1, 1, 1, 0, GlColor::rgb(0xCCCCCC), true));
    GlPolyline line;
    line.points = {Vec3(-0.8, -0.5, 2.0), Vec3(0.7, 0.6, -1.0)};
    line.color = k_red;
    line.width_px = 3.0;
    line.depth = GlDepth::on_top;
    scene.lines.push_back(line);
    GlMarkers markers;
    markers.points = {Vec3(0.5, -0.6, 0.3)};
    markers.color = k_blue;
    markers.size_px = 9.0;
    scene.markers.push_back(markers);
    GlCamera camera;
    camera.azimuth_deg = -35.0;
    camera.elevation_deg = 25.0;
    camera.bounds = GlBox{Vec3(-1, -1, -1), Vec3(1, 1, 2)};
    GlCanvas canvas;
    const GlView view = make_view(scene, camera, 320, 240);
    const Image image = canvas.render(scene, view);
    for (double t : {0.2, 0.5, 0.8}) {
      const Vec3 p = line.points[0] + t * (line.points[1] - line.points[0]);
      const GlProjected q = view.project(p);
      CHECK(q.in_front);
      CHECK(image.at(static_cast<int>(q.x), static_cast<int>(q.y)) == 0xFFFF0000u);
    }
    const GlProjected m = view.project(markers.points[0]);
    CHECK(image.at(static_cast<int>(m.x), static_cast<int>(m.y)) == 0xFF0000FFu);
  }

  TEST_CASE("render: the depth test lets a near red quad hide a far blue one") {
    GlScene scene;
    scene.meshes.push_back(quad(-1, -1, 1, 1, 1.0, k_red));    // nearer from above
    scene.meshes.push_back(quad(-1, -1, 1, 1, 0.0, k_blue));   // drawn later, farther
    GlCanvas canvas;
    SUBCASE("from above, perspective") {
      GlCamera camera = top_view();
      camera.projection = GlProjection::perspective;
      const Image image = canvas.render(scene, make_view(scene, camera, 100, 100));
      CHECK(image.at(50, 50) == 0xFFFF0000u);
    }
    SUBCASE("from below, orthographic") {
      GlCamera camera = top_view();
      camera.elevation_deg = -90.0;
      const Image image = canvas.render(scene, make_view(scene, camera, 100, 100));
      CHECK(image.at(50, 50) == 0xFF0000FFu);
    }
  }

  TEST_CASE("render: a depth-tested line lying on a sloped surface is not hidden by it") {
    GlScene scene;
    GlMesh slope;
    slope.positions = {Vec3(-1, -1, -1), Vec3(1, -1, 1), Vec3(1, 1, 1), Vec3(-1, 1, -1)};
    slope.triangles = {0, 1, 2, 0, 2, 3};
    slope.color = GlColor::rgb(0xDDDDDD);
    scene.meshes.push_back(slope);
    GlPolyline line;  // along the slope's fall line, on the surface
    line.points = {Vec3(-0.8, 0.0, -0.8), Vec3(0.8, 0.0, 0.8)};
    line.width_px = 6.0;
    line.color = k_red;
    scene.lines.push_back(line);
    GlCamera camera;
    camera.azimuth_deg = -60.0;
    camera.elevation_deg = 20.0;
    GlCanvas canvas;
    const GlView view = make_view(scene, camera, 300, 300);
    const Image image = canvas.render(scene, view);
    for (double t : {0.25, 0.5, 0.75}) {
      const GlProjected q = view.project(line.points[0] + t * (line.points[1] - line.points[0]));
      // Across the line's width too: 2 px either side of its centre.
      for (int d : {-2, 0, 2}) {
        CHECK(image.at(static_cast<int>(q.x) + d, static_cast<int>(q.y)) == 0xFFFF0000u);
      }
    }
  }

  TEST_CASE("render: hidden_color draws the parts of a line behind a surface") {
    GlScene scene;
    scene.meshes.push_back(quad(-1, -1, 1, 1, 0.0, GlColor::rgb(0xFFFFFF)));
    GlPolyline line;
    line.points = {Vec3(-1.5, 0.0, -0.5), Vec3(1.5, 0.0, -0.5)};  // under the quad
    line.color = k_red;
    line.hidden_color = k_blue;
    line.width_px = 4.0;
    scene.lines.push_back(line);
    GlCanvas canvas;
    const GlView view = make_view(scene, top_view(), 200, 200);
    const Image image = canvas.render(scene, view);
    const GlProjected hidden = view.project(Vec3(0.0, 0.0, -0.5));
    const GlProjected shown = view.project(Vec3(1.3, 0.0, -0.5));
    CHECK(image.at(static_cast<int>(hidden.x), static_cast<int>(hidden.y)) == 0xFF0000FFu);
    CHECK(image.at(static_cast<int>(shown.x), static_cast<int>(shown.y)) == 0xFFFF0000u);
    SUBCASE("without hidden_color the hidden part is not drawn") {
      scene.lines[0].hidden_color.reset();
      const Image plain = canvas.render(scene, view);
      CHECK(plain.at(static_cast<int>(hidden.x), static_cast<int>(hidden.y)) == 0xFFFFFFFFu);
    }
  }

  TEST_CASE("render: two crossing translucent surfaces both show on either side of the crossing") {
    // Two half-transparent quads of one colour that cross along x = 0, seen from above: every
    // pixel they both cover has two layers (alpha 0.75 over the background) whichever is nearer,
    // also where the one drawn second lies behind the first. One layer alone would be 0.5.
    GlScene scene;
    scene.background = GlColor{1.0f, 1.0f, 1.0f, 0.0f};
    const GlColor half{0.0f, 0.0f, 1.0f, 0.5f};
    GlMesh a;
    a.positions = {Vec3(-1, -1, -0.5), Vec3(1, -1, 0.5), Vec3(1, 1, 0.5), Vec3(-1, 1, -0.5)};
    a.triangles = {0, 1, 2, 0, 2, 3};
    a.color = half;
    a.lit = false;
    GlMesh b = a;
    for (Vec3& p : b.positions) p.z() = -p.z();
    scene.meshes = {a, b};
    GlCanvas canvas;
    const GlView view = make_view(scene, top_view(), 100, 100);
    const Image image = canvas.render(scene, view);
    for (const double x : {-0.6, -0.3, 0.3, 0.6}) {
      const GlProjected q = view.project(Vec3(x, 0.0, 0.0));
      CAPTURE(x);
      CHECK(pixel_at(image, q.x, q.y).a == doctest::Approx(191).epsilon(0.02));
    }
    SUBCASE("a line behind both still takes its hidden colour") {
      GlPolyline line;
      line.points = {Vec3(-1.5, 0.0, -0.9), Vec3(1.5, 0.0, -0.9)};
      line.color = k_red;
      line.hidden_color = k_green;
      line.width_px = 4.0;
      scene.lines.push_back(line);
      const Image with_line = canvas.render(scene, view);
      const GlProjected q = view.project(Vec3(0.5, 0.0, -0.9));
      CHECK(with_line.at(static_cast<int>(q.x), static_cast<int>(q.y)) == 0xFF00FF00u);
    }
  }

  TEST_CASE("render: MSAA smooths a diagonal edge, interiors stay solid") {
    GlScene scene;
    GlMesh triangle;
    triangle.positions = {Vec3(-1, -1, 0), Vec3(1, -1, 0), Vec3(1, 0.7, 0)};
    triangle.triangles = {0, 1, 2};
    triangle.color = GlColor::rgb(0x000000);
    triangle.lit = false;
    scene.meshes.push_back(triangle);
    GlCamera camera = top_view();
    camera.bounds = GlBox{Vec3(-1, -1, 0), Vec3(1, 1, 0)};
    auto count_grey = [&](int samples) {
      GlCanvas canvas(GlCanvasOptions{samples, 1});
      const Image image = canvas.render(scene, make_view(scene, camera, 128, 128));
      int grey = 0;
      for (std::uint32_t p : image.pixels) {
        const int g = unpack(p).g;
        if (g > 10 && g < 245) ++grey;
      }
      return std::pair<int, Image>(grey, image);
    };
    const auto [aliased, hard] = count_grey(0);
    const auto [smoothed, soft] = count_grey(4);
    CHECK(aliased == 0);
    CHECK(smoothed > 60);  // about one grey pixel per row along the ~110 px diagonal
    // Deep inside and far outside the triangle, pixels are exactly black and white.
    const GlView view = make_view(scene, camera, 128, 128);
    const GlProjected inside = view.project(Vec3(0.6, -0.7, 0));
    const GlProjected outside = view.project(Vec3(-0.6, 0.6, 0));
    CHECK(soft.at(static_cast<int>(inside.x), static_cast<int>(inside.y)) == 0xFF000000u);
    CHECK(soft.at(static_cast<int>(outside.x), static_cast<int>(outside.y)) == 0xFFFFFFFFu);
  }

  TEST_CASE("render: the same input gives byte-identical pixels") {
    const GlScene scene = landscape(120);
    GlCamera camera;
    camera.box_aspect = Vec3(1, 1, 0.6);
    const GlView view = make_view(scene, camera, 320, 200);
    GlCanvas canvas;
    const Image first = canvas.render(scene, view);
    const Image second = canvas.render(scene, view);
    GlCanvas other;
    const Image third = other.render(scene, view);
    CHECK(first.pixels == second.pixels);
    CHECK(first.pixels == third.pixels);
  }

  TEST_CASE("render: concurrent renders from two threads give the single-thread result") {
    const GlScene scene = landscape(80);
    const GlView view = make_view(scene, GlCamera{}, 160, 120);
    GlCanvas reference_canvas;
    const Image reference = reference_canvas.render(scene, view);
    GlCanvas shared;
    std::vector<Image> results(4);
    auto work = [&](int k, GlCanvas* canvas) {
      GlCanvas own;
      for (int i = 0; i < 2; ++i) results[k * 2 + i] = (canvas ? *canvas : own).render(scene, view);
    };
    std::thread a(work, 0, &shared);  // one canvas shared by two threads
    std::thread b(work, 1, nullptr);  // a canvas of its own
    a.join();
    b.join();
    for (const Image& image : results) CHECK(image.pixels == reference.pixels);
  }

  TEST_CASE("render: supersampling keeps the image size and the picture") {
    const GlScene scene = landscape(60);
    const GlView view = make_view(scene, top_view(), 90, 70);
    const Image plain = GlCanvas().render(scene, view);
    const Image fine = GlCanvas(GlCanvasOptions{4, 2}).render(scene, view);
    REQUIRE(fine.width == 90);
    REQUIRE(fine.height == 70);
    int worst = 0;
    for (std::size_t i = 0; i < plain.pixels.size(); i += 7) {
      const Rgba a = unpack(plain.pixels[i]);
      const Rgba b = unpack(fine.pixels[i]);
      worst = std::max({worst, std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
    }
    const Rgba centre_plain = unpack(plain.at(45, 35));
    const Rgba centre_fine = unpack(fine.at(45, 35));
    CHECK(std::abs(centre_plain.r - centre_fine.r) <= 12);
    CHECK(std::abs(centre_plain.b - centre_fine.b) <= 12);
    CHECK(worst < 200);  // only edges and the contour line differ much
  }

  TEST_CASE("render: far-from-origin coordinates render like the same scene at the origin") {
    auto scene_at = [](const Vec3& offset) {
      GlScene scene;
      GlMesh mesh = quad(-1, -1, 1, 1, 0, k_green, true);
      for (Vec3& p : mesh.positions) p += offset;
      mesh.positions[2].z() += 0.5;  // not flat: exercises normals too
      scene.meshes.push_back(mesh);
      GlPolyline line{.points = {offset + Vec3(-1, 0, 0.2), offset + Vec3(1, 0, 0.2)}};
      line.depth = GlDepth::on_top;
      scene.lines.push_back(line);
      return scene;
    };
    const GlScene near = scene_at(Vec3::Zero());
    const GlScene far = scene_at(Vec3(1e7, -3e6, 5e5));
    GlCanvas canvas;
    const Image a = canvas.render(near, make_view(near, GlCamera{}, 120, 90));
    const Image b = canvas.render(far, make_view(far, GlCamera{}, 120, 90));
    CHECK(a.pixels == b.pixels);
  }

  TEST_CASE("render: a non-finite point breaks a polyline into pieces") {
    GlScene scene;
    scene.meshes.push_back(quad(-1, -1, 1, 1, 0, GlColor::rgb(0xFFFFFF)));
    GlPolyline line{.points = {Vec3(-0.9, 0, 0), Vec3(-0.2, 0, 0), Vec3(NAN, 0, 0),
                               Vec3(0.2, 0, 0), Vec3(0.9, 0, 0)}};
    line.color = k_red;
    line.width_px = 3;
    line.closed = true;  // ignored: a broken line cannot close
    scene.lines.push_back(line);
    const GlView view = make_view(scene, top_view(), 100, 100);
    const Image image = GlCanvas().render(scene, view);
    auto at = [&](double x) {
      const GlProjected p = view.project(Vec3(x, 0, 0));
      return image.at(static_cast<int>(p.x), static_cast<int>(p.y));
    };
    CHECK(at(-0.5) == 0xFFFF0000u);
    CHECK(at(0.5) == 0xFFFF0000u);
    CHECK(at(0.0) == 0xFFFFFFFFu);  // the gap
    const GlProjected below = view.project(Vec3(0.0, -0.5, 0));
    CHECK(image.at(static_cast<int>(below.x), static_cast<int>(below.y)) == 0xFFFFFFFFu);
  }

  TEST_CASE("render: bad inputs are one-line errors") {
    GlScene scene;
    scene.meshes.push_back(quad(-1, -1, 1, 1, 0, k_green));
    GlCanvas canvas;
    SUBCASE("zero or oversized image") {
      CHECK_THROWS_AS(make_view(scene, GlCamera{}, 0, 100), tptdg::Error);
      CHECK_THROWS_AS(make_view(scene, GlCamera{}, 100, k_max_image_side + 1), tptdg::Error);
      // Within the per-side limit but over the framebuffer memory budget.
      GlCanvas small(GlCanvasOptions{4, 1, 1.0e6});
      CHECK_THROWS_WITH_AS(small.render(scene, make_view(scene, GlCamera{}, 400, 400)),
                           doctest::Contains("max_framebuffer_bytes"), tptdg::Error);
    }
    SUBCASE("empty mesh") {
      scene.meshes.push_back(GlMesh{});
      CHECK_THROWS_WITH_AS(canvas.render(scene, make_view(scene, GlCamera{}, 50, 50)),
                           doctest::Contains("mesh 1: has no triangles"), tptdg::Error);
    }
    SUBCASE("empty scene") {
      CHECK_THROWS_AS(make_view(GlScene{}, GlCamera{}, 50, 50), tptdg::Error);
    }
    SUBCASE("index out of range, NaN position, wrong colour count") {
      GlScene bad = scene;
      bad.meshes[0].triangles[4] = 7;
      CHECK_THROWS_WITH_AS(validate_scene(bad), doctest::Contains("out of range"), tptdg::Error);
      bad = scene;
      bad.meshes[0].positions[2].x() = NAN;
      CHECK_THROWS_WITH_AS(validate_scene(bad), doctest::Contains("not finite"), tptdg::Error);
      bad = scene;
      bad.meshes[0].colors.resize(3);
      CHECK_THROWS_WITH_AS(validate_scene(bad), doctest::Contains("3 colours for 4"),
                           tptdg::Error);
    }
    SUBCASE("bad line width, camera and options") {
      GlScene bad = scene;
      bad.lines.push_back(GlPolyline{.points = {Vec3(0, 0, 0), Vec3(1, 0, 0)}});
      bad.lines[0].width_px = 0.0;
      CHECK_THROWS_WITH_AS(validate_scene(bad), doctest::Contains("line 0: width_px"),
                           tptdg::Error);
      GlCamera camera;
      camera.fov_deg = 0.0;
      CHECK_THROWS_WITH_AS(make_view(scene, camera, 10, 10), doctest::Contains("fov_deg"),
                           tptdg::Error);
      camera = GlCamera{};
      camera.margin_px = 30.0;
      CHECK_THROWS_WITH_AS(make_view(scene, camera, 50, 50), doctest::Contains("margin_px"),
                           tptdg::Error);
      CHECK_THROWS_AS(GlCanvas(GlCanvasOptions{-1, 1}), tptdg::Error);
      CHECK_THROWS_AS(GlCanvas(GlCanvasOptions{4, 5}), tptdg::Error);
    }
    SUBCASE("messages are one line") {
      try {
        scene.meshes[0].triangles.clear();
        validate_scene(scene);
        FAIL("no throw");
      } catch (const tptdg::Error& e) {
        CHECK(std::string(e.what()).find('\n') == std::string::npos);
      }
    }
  }

  TEST_CASE("info: reports an OpenGL 3.3+ core context with multisampling") {
    GlCanvas canvas;
    const GlInfo info = canvas.info();
    CHECK(info.version.find("Core Profile") != std::string::npos);
    CHECK(info.max_samples >= 4);
    CHECK(info.threads >= 1);
  }
}

TEST_SUITE("gl_mesh") {
  TEST_CASE("make_height_field: two triangles per cell, NaN values leave holes") {
    GlGrid grid{0.0, 2.0, 0.0, 2.0, 3, 3, std::vector<double>(9, 0.5)};
    CHECK(make_height_field(grid).triangles.size() == 4 * 2 * 3);
    grid.z[4] = NAN;  // the centre: each of the 4 cells loses one corner and keeps one triangle
    const GlMesh holed = make_height_field(grid);
    CHECK(holed.positions.size() == 8);
    CHECK(holed.triangles.size() == 4 * 3);
    grid.z = std::vector<double>(9, NAN);
    CHECK_THROWS_AS(make_height_field(grid), tptdg::Error);
  }

  TEST_CASE("make_height_field: positions on the grid, colours from the callback") {
    GlGrid grid{-1.0, 1.0, 10.0, 20.0, 3, 2, {1, 2, 3, 4, 5, 6}};
    const GlMesh mesh = make_height_field(grid, [](const Vec3& p) {
      return p.z() > 3 ? k_blue : k_red;
    });
    REQUIRE(mesh.positions.size() == 6);
    CHECK(mesh.positions[0] == Vec3(-1.0, 10.0, 1.0));
    CHECK(mesh.positions[5] == Vec3(1.0, 20.0, 6.0));
    CHECK(mesh.colors[2] == k_red);
    CHECK(mesh.colors[3] == k_blue);
  }

  TEST_CASE("make_height_field: bad grids are errors") {
    CHECK_THROWS_AS(make_height_field(GlGrid{0, 1, 0, 1, 1, 5, std::vector<double>(5)}),
                    tptdg::Error);
    CHECK_THROWS_WITH_AS(make_height_field(GlGrid{0, 1, 0, 1, 2, 2, std::vector<double>(3)}),
                         doctest::Contains("nx * ny"), tptdg::Error);
    CHECK_THROWS_AS(make_height_field(GlGrid{1, 0, 0, 1, 2, 2, std::vector<double>(4)}),
                    tptdg::Error);
  }

  TEST_CASE("make_tube: rings joined point to point, unequal rings rejected") {
    std::vector<std::vector<Vec3>> rings;
    for (int r = 0; r < 3; ++r) {
      std::vector<Vec3> ring;
      for (int k = 0; k < 5; ++k) {
        const double a = 2.0 * M_PI * k / 5;
        ring.emplace_back(std::cos(a), std::sin(a), r);
      }
      rings.push_back(ring);
    }
    const GlMesh tube = make_tube(rings);
    CHECK(tube.positions.size() == 15);
    CHECK(tube.triangles.size() == 2 * 5 * 2 * 3);
    // Outward normals (either sign: lighting is two-sided) are horizontal and radial.
    const std::vector<Vec3> normals = compute_normals(tube);
    CHECK(std::abs(normals[7].z()) < 1e-9);
    CHECK(std::abs(std::abs(normals[7].dot(Vec3(rings[1][2].x(), rings[1][2].y(), 0)))) ==
          doctest::Approx(1.0));
    rings[2].pop_back();
    CHECK_THROWS_WITH_AS(make_tube(rings), doctest::Contains("ring 2 has 4 points but ring 0 has 5"),
                         tptdg::Error);
    CHECK_THROWS_AS(make_tube({rings[0]}), tptdg::Error);
  }

  TEST_CASE("compute_normals: follow the scaled surface") {
    GlMesh slope;
    slope.positions = {Vec3(0, 0, 0), Vec3(1, 0, 1), Vec3(0, 1, 0)};
    slope.triangles = {0, 1, 2};
    const Vec3 n = compute_normals(slope)[0];
    CHECK(n.isApprox(Vec3(-1, 0, 1).normalized()));
    // Squashing z by 10 makes the slope nearly flat.
    const Vec3 squashed = compute_normals(slope, Vec3(1, 1, 0.1))[0];
    CHECK(squashed.isApprox(Vec3(-0.1, 0, 1).normalized()));
  }
}

TEST_SUITE("gl_camera") {
  TEST_CASE("make_view: a tight fit puts the box inside the margin at any angle, touching it") {
    GlScene scene;
    scene.meshes.push_back(quad(-3, -1, 3, 1, 0, k_green));
    GlCamera camera;
    camera.bounds = GlBox{Vec3(-3, -1, -0.5), Vec3(3, 1, 0.5)};
    camera.margin_px = 10;
    for (GlProjection projection : {GlProjection::perspective, GlProjection::orthographic}) {
      for (double az = -180; az < 180; az += 37) {
        for (double el : {-60.0, 0.0, 15.0, 45.0, 90.0}) {
          camera.projection = projection;
          camera.azimuth_deg = az;
          camera.elevation_deg = el;
          const GlView view = make_view(scene, camera, 300, 200);
          double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
          for (int k = 0; k < 8; ++k) {
            const Vec3 c((k & 1) ? 3 : -3, (k & 2) ? 1 : -1, (k & 4) ? 0.5 : -0.5);
            const GlProjected p = view.project(c);
            REQUIRE(p.in_front);
            CHECK(p.depth > 0.0);
            CHECK(p.depth < 1.0);
            x0 = std::min(x0, p.x);
            x1 = std::max(x1, p.x);
            y0 = std::min(y0, p.y);
            y1 = std::max(y1, p.y);
          }
          CAPTURE(az);
          CAPTURE(el);
          CHECK(x0 >= 10 - 1e-6);
          CHECK(x1 <= 290 + 1e-6);
          CHECK(y0 >= 10 - 1e-6);
          CHECK(y1 <= 190 + 1e-6);
          const bool touches_x = std::abs(x0 - 10) < 1e-6 && std::abs(x1 - 290) < 1e-6;
          const bool touches_y = std::abs(y0 - 10) < 1e-6 && std::abs(y1 - 190) < 1e-6;
          CHECK((touches_x || touches_y));
        }
      }
    }
  }

  TEST_CASE("make_view: the sphere fit keeps the scale at every azimuth") {
    GlScene scene;
    scene.meshes.push_back(quad(-3, -1, 3, 1, 0, k_green));
    GlCamera camera;
    camera.fit = GlFit::sphere;
    camera.projection = GlProjection::orthographic;
    camera.elevation_deg = 90;
    double first = 0.0;
    for (double az = 0; az < 360; az += 30) {
      camera.azimuth_deg = az;
      const GlView view = make_view(scene, camera, 200, 200);
      const GlProjected a = view.project(Vec3(-3, 0, 0));
      const GlProjected b = view.project(Vec3(3, 0, 0));
      const double length = std::hypot(a.x - b.x, a.y - b.y);
      if (az == 0) first = length;
      CHECK(length == doctest::Approx(first));
      CHECK(length == doctest::Approx(184.0 * 6.0 / std::sqrt(40.0)));  // diameter -> 200 - 2*8
    }
  }

  TEST_CASE("make_view: the top view maps x right and y up, and box_aspect shapes the box") {
    GlScene scene;
    scene.meshes.push_back(quad(0, 0, 10, 1, 0, k_green));
    GlCamera camera = top_view();
    GlView view = make_view(scene, camera, 400, 400);
    const GlProjected origin = view.project(Vec3(0, 0, 0));
    const GlProjected x = view.project(Vec3(10, 0, 0));
    const GlProjected y = view.project(Vec3(0, 1, 0));
    CHECK(x.x > origin.x);
    CHECK(x.y == doctest::Approx(origin.y));
    CHECK(y.y < origin.y);
    CHECK((x.x - origin.x) == doctest::Approx(10 * (origin.y - y.y)));  // data aspect
    camera.box_aspect = Vec3(1, 1, 1);
    view = make_view(scene, camera, 400, 400);
    const GlProjected x2 = view.project(Vec3(10, 0, 0));
    const GlProjected y2 = view.project(Vec3(0, 1, 0));
    const GlProjected o2 = view.project(Vec3(0, 0, 0));
    CHECK((x2.x - o2.x) == doctest::Approx(o2.y - y2.y));  // a square box
  }

  TEST_CASE("make_view: z_scale stretches z on screen") {
    GlScene scene;
    scene.lines.push_back(GlPolyline{.points = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 0, 1)}});
    GlCamera camera;
    camera.azimuth_deg = -90;
    camera.elevation_deg = 0;
    camera.projection = GlProjection::orthographic;
    for (double scale : {0.5, 3.0}) {
      camera.z_scale = scale;
      const GlView view = make_view(scene, camera, 300, 300);
      const GlProjected a = view.project(Vec3(0, 0, 0));
      const GlProjected b = view.project(Vec3(1, 0, 0));
      const GlProjected c = view.project(Vec3(1, 0, 1));
      CHECK((a.y - c.y) == doctest::Approx(scale * (b.x - a.x)));
    }
  }
}

TEST_SUITE("gl_axes") {
  TEST_CASE("make_axes_box: back panes, grid lines and label anchors follow the view") {
    const GlBox box{Vec3(-2, -2, -1), Vec3(2, 2, 2)};
    GlScene scene;
    scene.meshes.push_back(quad(-2, -2, 2, 2, 0, k_green));
    GlCamera camera;  // azimuth -60: camera on the +x, -y side, above
    camera.bounds = box;
    const GlView view = make_view(scene, camera, 640, 480);
    const GlAxes axes = make_axes_box(box, GlAxisTicks{{-2, 0, 2}, {-1, 1}, {0, 5}}, view);
    REQUIRE(axes.panes.size() == 3);
    CHECK(axes.panes[0].positions[0].x() == -2.0);  // x pane at the back (x min)
    CHECK(axes.panes[1].positions[0].y() == 2.0);   // y pane at y max
    CHECK(axes.panes[2].positions[0].z() == -1.0);  // the floor
    // x runs along the front (y min) floor edge; its ticks point to -y.
    const GlAxisGuide& x = axes.guides[0];
    REQUIRE(x.ticks.size() == 3);
    CHECK(x.ticks[1].position.isApprox(Vec3(0, -2, -1)));
    CHECK(x.ticks[1].label_position.y() < -2.0);
    CHECK(axes.guides[2].ticks.size() == 1);  // z tick 5 is outside the box
    // The z edge is the leftmost vertical edge in the image.
    const double z_edge_x = view.project(axes.guides[2].edge_start).x;
    for (double px : {-2.0, 2.0}) {
      for (double py : {-2.0, 2.0}) {
        CHECK(z_edge_x <= view.project(Vec3(px, py, -1)).x + 1e-9);
      }
    }
    add_axes(scene, axes);
    CHECK(scene.meshes.size() == 4);
    CHECK(scene.meshes.back().color == k_green);  // panes go first
    CHECK_NOTHROW(validate_scene(scene));
  }
}
