#include "tptdg/render/image.hpp"

#include <cairo.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

#include "tptdg/error.hpp"
#include "tptdg/render/atomic_output.hpp"

namespace tptdg::render {
namespace {

struct SurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
using SurfacePtr = std::unique_ptr<cairo_surface_t, SurfaceDeleter>;

}  // namespace

Image::Image(int w, int h, std::uint32_t argb)
    : width(w), height(h), pixels(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), argb) {}

void check_image_size(int width, int height, const std::string& what, const limits::Limit& pixels) {
  if (width < 1 || height < 1 || width > k_max_image_side || height > k_max_image_side) {
    throw Error(what + ": size " + std::to_string(width) + "x" + std::to_string(height) +
                " px is out of range; use 1 to " + std::to_string(k_max_image_side) +
                " px per side");
  }
  const double area = static_cast<double>(width) * static_cast<double>(height);  // exact: < 2^53
  limits::check(pixels, area, what + ": size " + std::to_string(width) + "x" + std::to_string(height), "make it smaller");
}

void write_png(const Image& image, const std::string& path) {
  check_image_size(image.width, image.height, "PNG '" + path + "'");
  const std::string bytes = encode_png(image);
  AtomicOutput out(path);
  // Through our own FILE so the message can say why a write failed (full disk, quota, EFBIG).
  std::FILE* file = std::fopen(out.temp_path().c_str(), "wb");
  if (file == nullptr) throw Error("cannot write PNG '" + path + "': " + std::strerror(errno));
  int error = std::fwrite(bytes.data(), 1, bytes.size(), file) == bytes.size() ? 0 : (errno != 0 ? errno : EIO);
  if (std::fclose(file) != 0 && error == 0) error = errno;
  if (error != 0) throw WriteError("cannot write PNG '" + path + "': " + std::strerror(error));
  out.commit();
}

Image read_png(const std::string& path) {
  SurfacePtr surface(cairo_image_surface_create_from_png(path.c_str()));
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS) {
    throw Error("cannot read PNG '" + path + "': " +
                cairo_status_to_string(cairo_surface_status(surface.get())));
  }
  // PNGs without alpha load as RGB24; the byte layout is the same with alpha undefined.
  const bool opaque = cairo_image_surface_get_format(surface.get()) == CAIRO_FORMAT_RGB24;
  Image image(cairo_image_surface_get_width(surface.get()),
              cairo_image_surface_get_height(surface.get()));
  const int stride = cairo_image_surface_get_stride(surface.get());
  const unsigned char* data = cairo_image_surface_get_data(surface.get());
  for (int y = 0; y < image.height; ++y) {
    std::memcpy(image.pixels.data() + static_cast<std::size_t>(y) * image.width,
                data + static_cast<std::size_t>(y) * stride, static_cast<std::size_t>(image.width) * 4);
  }
  if (opaque) {
    for (auto& p : image.pixels) p |= 0xFF000000u;
  }
  return image;
}

}  // namespace tptdg::render
