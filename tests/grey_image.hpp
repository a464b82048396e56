#pragma once
// Greyscale rasters for the tests that compare renders: binary PGM files (pdftoppm -gray and
// Ghostscript's pgmraw write them) and the luminance of an in-memory image.

#include <doctest/doctest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "test_support.hpp"
#include "tptdg/render/image.hpp"

/// An 8-bit greyscale raster.
struct Grey {
  int width = 0, height = 0;
  std::vector<double> v;  // 0 black .. 1 white
  double at(int x, int y) const { return v[static_cast<std::size_t>(y) * width + x]; }
};

/// A binary PGM file (P5, maxval 255, comment lines allowed).
inline Grey read_pgm(const std::filesystem::path& path) {
  const std::string bytes = read_file(path);
  std::istringstream in(bytes);
  std::string magic;
  int maxval = 0;
  Grey g;
  // The header's fields, past comment lines (Ghostscript writes one).
  const auto field = [&](auto& value) {
    in >> std::ws;
    while (in.peek() == '#') {
      std::string comment;
      std::getline(in, comment);
      in >> std::ws;
    }
    in >> value;
  };
  field(magic);
  field(g.width);
  field(g.height);
  field(maxval);
  in.get();
  REQUIRE(magic == "P5");
  REQUIRE(maxval == 255);
  const std::size_t start = static_cast<std::size_t>(in.tellg());
  REQUIRE(bytes.size() >= start + static_cast<std::size_t>(g.width) * g.height);
  for (std::size_t i = 0; i < static_cast<std::size_t>(g.width) * g.height; ++i) {
    g.v.push_back(static_cast<unsigned char>(bytes[start + i]) / 255.0);
  }
  return g;
}

/// The luminance (Rec. 601 weights) of an opaque image, shifted right by `shift_x` px.
inline Grey grey_of(const tptdg::render::Image& image, int shift_x = 0) {
  Grey g{image.width, image.height, {}};
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const std::uint32_t p = image.at(std::clamp(x - shift_x, 0, image.width - 1), y);  // opaque: premultiplied = straight
      const double r = ((p >> 16) & 255) / 255.0, gr = ((p >> 8) & 255) / 255.0, b = (p & 255) / 255.0;
      g.v.push_back(0.299 * r + 0.587 * gr + 0.114 * b);
    }
  }
  return g;
}
