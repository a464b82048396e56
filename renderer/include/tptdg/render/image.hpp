#pragma once
/// \file
/// An in-memory raster image, the common currency of the Cairo canvas, the OSMesa canvas and the
/// animation encoders.

#include <cstdint>
#include <string>
#include <vector>

#include "tptdg/limits.hpp"

namespace tptdg::render {

/// Pixels in Cairo's CAIRO_FORMAT_ARGB32 layout: one native-endian uint32 per pixel
/// (0xAARRGGBB, premultiplied alpha), rows top-down, no padding (stride = width).
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint32_t> pixels;

  Image() = default;
  /// A width x height image filled with `argb` (default opaque white).
  Image(int w, int h, std::uint32_t argb = 0xFFFFFFFFu);

  std::uint32_t at(int x, int y) const { return pixels[static_cast<std::size_t>(y) * width + x]; }
  std::uint32_t& at(int x, int y) { return pixels[static_cast<std::size_t>(y) * width + x]; }
};

/// Largest width or height any canvas accepts, in pixels.
inline constexpr int k_max_image_side = static_cast<int>(limits::image_side.value);

/// Throws tptdg::Error unless 1 <= width, height <= k_max_image_side and width x height is
/// within `pixels` (limits::image_pixels for still images, limits::frame_pixels for animation
/// frames); `what` names the option.
void check_image_size(int width, int height, const std::string& what,
                      const limits::Limit& pixels = limits::image_pixels);

/// The PNG file of `image`: RGB if every pixel is opaque, else RGBA; deterministic bytes
/// (png_encoder.cpp). Throws tptdg::Error if the size is out of range.
std::string encode_png(const Image& image);

/// Writes `image` as a PNG file (atomically: temp file in the same directory, then rename).
/// Deterministic: the same pixels give the same bytes. Throws tptdg::Error on I/O failure.
void write_png(const Image& image, const std::string& path);

/// Reads a PNG file into an ARGB32 image; throws tptdg::Error if it cannot.
Image read_png(const std::string& path);

}  // namespace tptdg::render
