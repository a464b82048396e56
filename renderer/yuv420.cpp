#include "yuv420.hpp"

#include <algorithm>
#include <cmath>

namespace tptdg::render::detail {
namespace {

constexpr double k_kr = 0.2126, k_kb = 0.0722, k_kg = 1.0 - k_kr - k_kb;
constexpr double k_y_scale = 219.0 / 255.0, k_c_scale = 224.0 / 255.0;
constexpr int k_shift = 16;

constexpr int fixed(double c) { return static_cast<int>(c * (1 << k_shift) + (c < 0 ? -0.5 : 0.5)); }

constexpr int k_yr = fixed(k_y_scale * k_kr), k_yg = fixed(k_y_scale * k_kg), k_yb = fixed(k_y_scale * k_kb);
// Cb = (B - Y) / (2 (1 - Kb)), Cr = (R - Y) / (2 (1 - Kr)), each scaled by 224 / 255.
constexpr int k_cbr = fixed(-k_c_scale * k_kr / (2 * (1 - k_kb))), k_cbg = fixed(-k_c_scale * k_kg / (2 * (1 - k_kb))),
              k_cbb = fixed(k_c_scale * 0.5);
constexpr int k_crr = fixed(k_c_scale * 0.5), k_crg = fixed(-k_c_scale * k_kg / (2 * (1 - k_kr))),
              k_crb = fixed(-k_c_scale * k_kb / (2 * (1 - k_kr)));

inline int red(std::uint32_t p) { return static_cast<int>((p >> 16) & 0xFF); }
inline int green(std::uint32_t p) { return static_cast<int>((p >> 8) & 0xFF); }
inline int blue(std::uint32_t p) { return static_cast<int>(p & 0xFF); }

// One row of luma (a loop the compiler vectorises).
void luma_row(const std::uint32_t* src, int width, std::uint8_t* y) {
  constexpr int offset = (16 << k_shift) + (1 << (k_shift - 1));
  for (int x = 0; x < width; ++x) {
    const std::uint32_t p = src[x];
    y[x] = static_cast<std::uint8_t>((k_yr * red(p) + k_yg * green(p) + k_yb * blue(p) + offset) >> k_shift);
  }
}

// Cb and Cr of one 2x2 block from the sums of its four pixels' channels (two more bits of shift).
inline void chroma(int r, int g, int b, std::uint8_t& cb, std::uint8_t& cr) {
  constexpr int offset = (128 << (k_shift + 2)) + (1 << (k_shift + 1));
  cb = static_cast<std::uint8_t>((k_cbr * r + k_cbg * g + k_cbb * b + offset) >> (k_shift + 2));
  cr = static_cast<std::uint8_t>((k_crr * r + k_crg * g + k_crb * b + offset) >> (k_shift + 2));
}

}  // namespace

void bt709_yuv420(const std::uint32_t* argb, int width, int height, const Yuv420Planes& out) {
  for (int row = 0; row < (height + 1) / 2; ++row) {
    const int r0 = 2 * row, r1 = std::min(2 * row + 1, height - 1);
    const std::uint32_t* top = argb + static_cast<std::ptrdiff_t>(r0) * width;
    const std::uint32_t* bottom = argb + static_cast<std::ptrdiff_t>(r1) * width;
    luma_row(top, width, out.y + static_cast<std::ptrdiff_t>(r0) * out.y_stride);
    if (r1 != r0) luma_row(bottom, width, out.y + static_cast<std::ptrdiff_t>(r1) * out.y_stride);
    std::uint8_t* cb = out.cb + static_cast<std::ptrdiff_t>(row) * out.cb_stride;
    std::uint8_t* cr = out.cr + static_cast<std::ptrdiff_t>(row) * out.cr_stride;
    const int pairs = width / 2;
    for (int x = 0; x < pairs; ++x) {
      const std::uint32_t a = top[2 * x], b = top[2 * x + 1], c = bottom[2 * x], d = bottom[2 * x + 1];
      chroma(red(a) + red(b) + red(c) + red(d), green(a) + green(b) + green(c) + green(d),
             blue(a) + blue(b) + blue(c) + blue(d), cb[x], cr[x]);
    }
    if (width % 2 == 1) {  // the last column stands for its missing neighbour
      const std::uint32_t a = top[width - 1], c = bottom[width - 1];
      chroma(2 * (red(a) + red(c)), 2 * (green(a) + green(c)), 2 * (blue(a) + blue(c)), cb[pairs], cr[pairs]);
    }
  }
}

}  // namespace tptdg::render::detail
