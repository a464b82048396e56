#include <cairo.h>
#include <doctest/doctest.h>

#include <random>
#include <string>

#include "tptdg/error.hpp"
#include "tptdg/render/image.hpp"
#include "tptdg/render/image_compare.hpp"
#include "test_support.hpp"

using namespace tptdg;
using namespace tptdg::render;
namespace fs = std::filesystem;

TEST_SUITE("image") {
  TEST_CASE("compare_images: the same image, and noise within the tolerance, are the same") {
    Image a(50, 37, 0xFF808080u);
    for (int y = 0; y < a.height; ++y) for (int x = 0; x < a.width; ++x) a.at(x, y) = 0xFF000000u | static_cast<std::uint32_t>(x * 3 + y);
    CHECK(compare_images(a, a, 0).same());
    CHECK(compare_images(a, a, 0).describe().empty());
    Image b = a;
    for (int y = 0; y < b.height; ++y) for (int x = 0; x < b.width; ++x) b.at(x, y) += (x + y) % 2 == 0 ? 0x00101010u : 0u;
    const ImageDifference d = compare_images(b, a, 16);
    CHECK(d.same());
    CHECK(d.max_channel_change == 16);
    CHECK(d.tile_count == 4 * 3);  // 50x37 in 16 px tiles: partial tiles at the right and bottom
    CHECK_FALSE(compare_images(b, a, 15).same());
  }

  TEST_CASE("compare_images: one pixel beyond the tolerance anywhere is a differing tile, named") {
    const Image a(50, 37);
    for (const auto& pixel : {std::pair{0, 0}, std::pair{49, 36}, std::pair{17, 31}}) {
      const int x = pixel.first, y = pixel.second;  // not a structured binding: CAPTURE takes it by reference
      CAPTURE(x);
      CAPTURE(y);
      Image b = a;
      b.at(x, y) = 0xFFFFFF00u;  // blue 255 -> 0
      const ImageDifference d = compare_images(b, a, 16);
      REQUIRE(d.tiles.size() == 1);
      CHECK(d.tiles[0].x == x / 16 * 16);
      CHECK(d.tiles[0].y == y / 16 * 16);
      CHECK(d.max_channel_change == 255);
    }
    Image b = a;
    b.at(20, 3) = 0x00FFFFFFu;  // alpha alone counts
    b.at(40, 20) = 0xFF000000u;
    const ImageDifference d = compare_images(b, a, 16);
    CHECK(d.describe() == "2 of 12 16x16 px tiles differ, in x 16-47, y 0-31 px (the first at x 16, y 0), by up to 255/255 in a channel");
    b.at(49, 36) = 0xFF000000u;  // the partial corner tile: the box ends at the image's edge
    CHECK(compare_images(b, a, 16).describe().find("in x 16-49, y 0-36 px") != std::string::npos);
    const ImageDifference coarse = compare_images(b, a, 16, 64);
    CHECK(coarse.tiles.size() == 1);
    CHECK(coarse.tile_count == 1);
  }

  TEST_CASE("compare_images: bad input throws tptdg::Error") {
    CHECK_THROWS_WITH_AS(compare_images(Image(2, 3), Image(3, 2), 0), doctest::Contains("different sizes: 2x3 and 3x2 px"), Error);
    CHECK_THROWS_WITH_AS(compare_images(Image(2, 2), Image(2, 2), 256), doctest::Contains("not in 0-255"), Error);
    CHECK_THROWS_WITH_AS(compare_images(Image(2, 2), Image(2, 2), 0, 0), doctest::Contains("tile side"), Error);
  }

  TEST_CASE("encode_png: the pixels Cairo's own PNG writer gives, opaque (RGB) and translucent (RGBA)") {
    // A gradient, flat areas and noise, opaque; then the same with every alpha from 0 to 255
    // (premultiplied, as Cairo draws).
    std::mt19937 random(7);
    render::Image opaque(300, 200);
    for (int y = 0; y < opaque.height; ++y) {
      for (int x = 0; x < opaque.width; ++x) {
        const std::uint32_t noise = random() & 0xFFFFFFu;
        opaque.at(x, y) = 0xFF000000u | (y < 100 ? (static_cast<std::uint32_t>(x % 256) << 16 | 0x00FF80u) : noise);
      }
    }
    render::Image translucent = opaque;
    for (std::size_t i = 0; i < translucent.pixels.size(); ++i) {
      const std::uint32_t a = i % 256, p = translucent.pixels[i];
      const auto premultiplied = [&](int shift) { return ((p >> shift & 0xFFu) * a + 127) / 255 << shift; };
      translucent.pixels[i] = a << 24 | premultiplied(16) | premultiplied(8) | premultiplied(0);
    }
    const fs::path dir = scratch_dir("image", "png");
    for (const render::Image* image : {&opaque, &translucent}) {
      const std::string ours = render::encode_png(*image);
      CHECK(ours == render::encode_png(*image));  // deterministic
      // The colour type in IHDR: 2 (RGB) when opaque, 6 (RGBA) otherwise.
      REQUIRE(ours.size() > 26);
      CHECK(static_cast<int>(ours[25]) == (image == &opaque ? 2 : 6));
      render::Image copy = *image;
      cairo_surface_t* surface = cairo_image_surface_create_for_data(
          reinterpret_cast<unsigned char*>(copy.pixels.data()), CAIRO_FORMAT_ARGB32, copy.width, copy.height, copy.width * 4);
      const fs::path cairos = dir / "cairo.png", mine = dir / "ours.png";
      REQUIRE(cairo_surface_write_to_png(surface, cairos.c_str()) == CAIRO_STATUS_SUCCESS);
      cairo_surface_destroy(surface);
      render::write_png(*image, mine.string());
      CHECK(read_file(mine) == ours);
      CHECK(render::read_png(mine.string()).pixels == render::read_png(cairos.string()).pixels);
      if (image == &opaque) CHECK(render::read_png(mine.string()).pixels == image->pixels);
    }
  }
}
