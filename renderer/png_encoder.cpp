// PNG files written with libpng directly instead of through Cairo: each row goes through one
// fixed filter and zlib at a level chosen by measurement (BENCHMARKS.md), converted into a single
// row buffer, so no whole-image copy. The pixels are those Cairo writes: RGB when every pixel is
// opaque, else RGBA un-premultiplied with Cairo's rounding; a white bKGD chunk, as Cairo's.
#include <png.h>
#include <zlib.h>

#include <csetjmp>
#include <cstring>
#include <string>
#include <vector>

#include "tptdg/error.hpp"
#include "tptdg/render/image.hpp"

namespace tptdg::render {
namespace {

// Measured on the paper's 300-dpi figures and an animation frame (BENCHMARKS.md, "PNG files"):
// figures of flat colour and long runs compress best unfiltered. At zlib's level 6 that is about
// half Cairo's time (libpng's adaptive filter choice, level 6) and 11% smaller; levels 1-3 are
// faster still but larger than Cairo's files.
constexpr int k_zlib_level = 6;
constexpr int k_zlib_strategy = Z_DEFAULT_STRATEGY;
constexpr int k_filter = PNG_FILTER_NONE;

struct PngOutput {
  std::string bytes;
  std::string error;  // libpng's message, if it failed
};

void append(png_structp png, png_bytep data, png_size_t length) {
  static_cast<PngOutput*>(png_get_io_ptr(png))->bytes.append(reinterpret_cast<const char*>(data), length);
}

void flush(png_structp) {}

[[noreturn]] void fail(png_structp png, png_const_charp message) {
  static_cast<PngOutput*>(png_get_error_ptr(png))->error = message;
  png_longjmp(png, 1);
}

void ignore_warning(png_structp, png_const_charp) {}

bool is_opaque(const Image& image) {
  for (const std::uint32_t p : image.pixels) {
    if ((p >> 24) != 0xFFu) return false;
  }
  return true;
}

// One row of Cairo's ARGB32 as PNG bytes: RGB, or RGBA un-premultiplied as Cairo rounds it.
void convert_row(const std::uint32_t* in, int width, bool opaque, png_byte* out) {
  for (int x = 0; x < width; ++x) {
    const std::uint32_t p = in[x];
    const std::uint32_t a = p >> 24, r = (p >> 16) & 0xFFu, g = (p >> 8) & 0xFFu, b = p & 0xFFu;
    if (opaque) {
      *out++ = static_cast<png_byte>(r);
      *out++ = static_cast<png_byte>(g);
      *out++ = static_cast<png_byte>(b);
    } else if (a == 0) {
      for (int k = 0; k < 4; ++k) *out++ = 0;
    } else {
      *out++ = static_cast<png_byte>((r * 255 + a / 2) / a);
      *out++ = static_cast<png_byte>((g * 255 + a / 2) / a);
      *out++ = static_cast<png_byte>((b * 255 + a / 2) / a);
      *out++ = static_cast<png_byte>(a);
    }
  }
}

// The libpng calls, in a frame that holds nothing with a destructor: libpng reports errors by
// longjmp back to here. Returns false on failure (output.error says why).
bool write_with_libpng(png_structp png, png_infop info, const Image& image, bool opaque, png_byte* row,
                       PngOutput& output) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_write_fn(png, &output, append, flush);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height), 8,
               opaque ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_RGB_ALPHA, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_color_16 white{};
  white.red = white.green = white.blue = white.gray = 0xFF;
  png_set_bKGD(png, info, &white);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, k_filter);
  png_set_compression_level(png, k_zlib_level);
  png_set_compression_strategy(png, k_zlib_strategy);
  png_write_info(png, info);
  for (int y = 0; y < image.height; ++y) {
    convert_row(image.pixels.data() + static_cast<std::size_t>(y) * image.width, image.width, opaque, row);
    png_write_row(png, row);
  }
  png_write_end(png, nullptr);
  return true;
}

}  // namespace

std::string encode_png(const Image& image) {
  check_image_size(image.width, image.height, "PNG");
  const bool opaque = is_opaque(image);
  std::vector<png_byte> row(static_cast<std::size_t>(image.width) * (opaque ? 3 : 4));
  PngOutput output;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &output, fail, ignore_warning);
  png_infop info = png != nullptr ? png_create_info_struct(png) : nullptr;
  const bool written = info != nullptr && write_with_libpng(png, info, image, opaque, row.data(), output);
  png_destroy_write_struct(&png, info != nullptr ? &info : nullptr);
  if (!written) throw Error("cannot encode PNG: " + (output.error.empty() ? std::string("out of memory") : output.error));
  return std::move(output.bytes);
}

}  // namespace tptdg::render
