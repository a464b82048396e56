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

struct PngWriter {
  std::FILE* file;
  int error;  // errno of the first failed write
  static cairo_status_t write(void* closure, const unsigned char* data, unsigned int length) {
    auto* self = static_cast<PngWriter*>(closure);
    if (std::fwrite(data, 1, length, self->file) != length) {
      if (self->error == 0) self->error = errno != 0 ? errno : EIO;
      return CAIRO_STATUS_WRITE_ERROR;
    }
    return CAIRO_STATUS_SUCCESS;
  }
};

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
  AtomicOutput out(path);
  // Cairo wants its own stride; copy row by row into a surface it owns.
  SurfacePtr surface(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, image.width, image.height));
  const int stride = cairo_image_surface_get_stride(surface.get());
  unsigned char* data = cairo_image_surface_get_data(surface.get());
  cairo_surface_flush(surface.get());
  for (int y = 0; y < image.height; ++y) {
    std::memcpy(data + static_cast<std::size_t>(y) * stride,
                image.pixels.data() + static_cast<std::size_t>(y) * image.width,
                static_cast<std::size_t>(image.width) * 4);
  }
  cairo_surface_mark_dirty(surface.get());
  // Through our own FILE so the message can say why a write failed (full disk, quota, EFBIG).
  PngWriter writer{std::fopen(out.temp_path().c_str(), "wb"), 0};
  if (writer.file == nullptr) {
    throw Error("cannot write PNG '" + path + "': " + std::strerror(errno));
  }
  const cairo_status_t status =
      cairo_surface_write_to_png_stream(surface.get(), &PngWriter::write, &writer);
  if (std::fclose(writer.file) != 0 && writer.error == 0) writer.error = errno;
  if (status != CAIRO_STATUS_SUCCESS || writer.error != 0) {
    const std::string reason =
        writer.error != 0 ? std::strerror(writer.error) : cairo_status_to_string(status);
    throw WriteError("cannot write PNG '" + path + "': " + reason);
  }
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
