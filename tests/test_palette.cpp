// PaletteBuilder: exact for few colours, close for many, deterministic, buffers reused.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <set>
#include <vector>

#include "tptdg/error.hpp"
#include "tptdg/render/palette.hpp"

using tptdg::render::PaletteBuilder;

namespace {

int channel(std::uint32_t c, int shift) {
  return static_cast<int>((c >> shift) & 0xFFu);
}

// Mean absolute error per channel after mapping `pixels` through the palette.
double mapped_error(PaletteBuilder& builder, const std::vector<std::uint32_t>& pixels) {
  double sum = 0.0;
  for (const std::uint32_t p : pixels) {
    const std::uint32_t q = builder.palette()[builder.index_of(p)];
    for (int shift : {16, 8, 0}) sum += std::abs(channel(p, shift) - channel(q, shift));
  }
  return sum / (3.0 * static_cast<double>(pixels.size()));
}

}  // namespace

TEST_SUITE("palette") {
  TEST_CASE("build: exact when there are no more colours than entries") {
    PaletteBuilder builder;
    std::vector<std::uint32_t> pixels;
    for (int i = 0; i < 200; ++i) {
      for (int k = 0; k <= i % 7; ++k)
        pixels.push_back(0xFF000000u | static_cast<std::uint32_t>(i * 83 + 5) * 2654435761u >> 8);
    }
    pixels.push_back(0xFFFFFFFFu);
    builder.add(pixels.data(), pixels.size());
    CHECK(builder.distinct_colours() == 201);
    CHECK(builder.build(256).size() == 201);
    CHECK(mapped_error(builder, pixels) == 0.0);
    // White stays white (giflib's GifQuantizeBuffer makes it 248,248,248).
    CHECK(builder.palette()[builder.index_of(0xFFFFFFFFu)] == 0xFFFFFFu);
  }

  TEST_CASE("build: anti-aliased curves on white keep white exact and edges close") {
    // White, two line colours and their blends with white and each other: a typical frame's
    // colours.
    PaletteBuilder builder;
    std::vector<std::uint32_t> pixels(100000, 0xFFFFFFFFu);
    const std::uint32_t lines[2] = {0x1F77B4u, 0xD62728u};
    for (int a = 0; a <= 255; ++a) {
      for (int l = 0; l < 2; ++l) {
        std::uint32_t c = 0xFF000000u;
        for (int shift : {16, 8, 0}) {
          const int v = (channel(lines[l], shift) * a + 255 * (255 - a) + 127) / 255;
          c |= static_cast<std::uint32_t>(v) << shift;
        }
        for (int k = 0; k < 20; ++k) pixels.push_back(c);
      }
      std::uint32_t mix = 0xFF000000u;  // where the two curves cross
      for (int shift : {16, 8, 0}) {
        const int v =
            (channel(lines[0], shift) * a + channel(lines[1], shift) * (255 - a) + 127) / 255;
        mix |= static_cast<std::uint32_t>(v) << shift;
      }
      pixels.push_back(mix);
    }
    builder.add(pixels.data(), pixels.size());
    CHECK(builder.distinct_colours() > 256);
    builder.build(256);
    CHECK(builder.palette()[builder.index_of(0xFFFFFFFFu)] == 0xFFFFFFu);
    const std::uint32_t line = builder.palette()[builder.index_of(0xFF1F77B4u)];
    for (int shift : {16, 8, 0})
      CHECK(std::abs(channel(line, shift) - channel(0x1F77B4u, shift)) <= 2);
    const double error = mapped_error(builder, pixels);
    MESSAGE("mean abs error " << error << "/255");
    CHECK(error < 0.2);
  }

  TEST_CASE("build: many colours fall back to bins and stay close") {
    PaletteBuilder builder;
    std::mt19937 random(7);
    std::vector<std::uint32_t> pixels(300000);
    for (auto& p : pixels) p = 0xFF000000u | (random() & 0xFFFFFFu);
    builder.add(pixels.data(), pixels.size());
    CHECK(builder.distinct_colours() <= 32768);  // 5-bit bins
    CHECK(builder.build(256).size() == 256);
    const double error = mapped_error(builder, pixels);
    MESSAGE("uniform noise: mean abs error " << error << "/255");
    CHECK(error < 16.0);  // 256 colours for the whole cube: about 1/6 of a 256/6.35 cell
  }

  TEST_CASE("build: deterministic, and clear() forgets everything") {
    std::mt19937 random(3);
    std::vector<std::uint32_t> pixels(50000);
    for (auto& p : pixels) p = 0xFF000000u | (random() & 0x3F3F3Fu) * 3u;
    PaletteBuilder a, b;
    a.add(pixels.data(), pixels.size());
    b.add(pixels.data(), pixels.size());
    CHECK(a.build(64) == b.build(64));
    a.clear();
    CHECK(a.distinct_colours() == 0);
    a.add(0xFF123456u);
    CHECK(a.build(256) == std::vector<std::uint32_t>{0x123456u});
    CHECK(a.index_of(0xFF123456u) == 0);
  }

  TEST_CASE("build: rejects a palette size outside 1 to 256") {
    PaletteBuilder builder;
    builder.add(0xFF000000u);
    CHECK_THROWS_AS(builder.build(0), tptdg::Error);
    CHECK_THROWS_AS(builder.build(257), tptdg::Error);
  }

}  // TEST_SUITE
