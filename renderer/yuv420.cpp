#include "yuv420.hpp"

#include <algorithm>
#include <cmath>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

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

constexpr int k_luma_offset = (16 << k_shift) + (1 << (k_shift - 1));
constexpr int k_chroma_offset = (128 << (k_shift + 2)) + (1 << (k_shift + 1));

// Luma of pixels [from, width) of one row.
void luma_row(const std::uint32_t* src, int from, int width, std::uint8_t* y) {
  for (int x = from; x < width; ++x) {
    const std::uint32_t p = src[x];
    y[x] = static_cast<std::uint8_t>((k_yr * red(p) + k_yg * green(p) + k_yb * blue(p) + k_luma_offset) >> k_shift);
  }
}

// Cb and Cr of one 2x2 block from the sums of its four pixels' channels (two more bits of shift).
inline void chroma(int r, int g, int b, std::uint8_t& cb, std::uint8_t& cr) {
  cb = static_cast<std::uint8_t>((k_cbr * r + k_cbg * g + k_cbb * b + k_chroma_offset) >> (k_shift + 2));
  cr = static_cast<std::uint8_t>((k_crr * r + k_crg * g + k_crb * b + k_chroma_offset) >> (k_shift + 2));
}

// Chroma of blocks [from, (width + 1) / 2) of one pair of rows.
void chroma_row(const std::uint32_t* top, const std::uint32_t* bottom, int from, int width, std::uint8_t* cb,
                std::uint8_t* cr) {
  const int pairs = width / 2;
  for (int x = from; x < pairs; ++x) {
    const std::uint32_t a = top[2 * x], b = top[2 * x + 1], c = bottom[2 * x], d = bottom[2 * x + 1];
    chroma(red(a) + red(b) + red(c) + red(d), green(a) + green(b) + green(c) + green(d),
           blue(a) + blue(b) + blue(c) + blue(d), cb[x], cr[x]);
  }
  if (width % 2 == 1) {  // the last column stands for its missing neighbour
    const std::uint32_t a = top[width - 1], c = bottom[width - 1];
    chroma(2 * (red(a) + red(c)), 2 * (green(a) + green(c)), 2 * (blue(a) + blue(c)), cb[pairs], cr[pairs]);
  }
}

#if defined(__SSE2__)
// The same integer arithmetic, 16 pixels at a time, in SSE2 (every x86-64 has it): pmaddwd forms
// two exact 16 x 16-bit products and their sum, so the bytes equal the loops above. The compiler
// vectorises those only into chains of shifts and adds for the 32-bit multiplies.

// Pairs (a0 + a1, a2 + a3, b0 + b1, b2 + b3) of the 32-bit lanes of a and b.
inline __m128i pair_sums(__m128i a, __m128i b) {
  const __m128 fa = _mm_castsi128_ps(a), fb = _mm_castsi128_ps(b);
  return _mm_add_epi32(_mm_castps_si128(_mm_shuffle_ps(fa, fb, _MM_SHUFFLE(2, 0, 2, 0))),
                       _mm_castps_si128(_mm_shuffle_ps(fa, fb, _MM_SHUFFLE(3, 1, 3, 1))));
}

// Luma of 4 pixels: each pixel's bytes B G R A become B G R G (green twice: its coefficient, over
// 32767, is split in two halves), widened to 16 bits and multiplied pairwise.
inline __m128i luma4(__m128i pixels) {
  static_assert(k_yg % 2 == 0 && k_yg / 2 < 32768 && k_yr < 32768 && k_yb < 32768);
  const __m128i coefficients = _mm_setr_epi16(k_yb, k_yg / 2, k_yr, k_yg / 2, k_yb, k_yg / 2, k_yr, k_yg / 2);
  const __m128i bgr = _mm_and_si128(pixels, _mm_set1_epi32(0x00FFFFFF));
  const __m128i bgrg = _mm_or_si128(bgr, _mm_slli_epi32(_mm_and_si128(pixels, _mm_set1_epi32(0xFF00)), 16));
  const __m128i zero = _mm_setzero_si128();
  const __m128i sums = pair_sums(_mm_madd_epi16(_mm_unpacklo_epi8(bgrg, zero), coefficients),
                                 _mm_madd_epi16(_mm_unpackhi_epi8(bgrg, zero), coefficients));
  return _mm_srli_epi32(_mm_add_epi32(sums, _mm_set1_epi32(k_luma_offset)), k_shift);
}

int luma_row_sse2(const std::uint32_t* src, int width, std::uint8_t* y) {
  int x = 0;
  for (; x + 16 <= width; x += 16) {
    __m128i l[4];
    for (int k = 0; k < 4; ++k) l[k] = luma4(_mm_loadu_si128(reinterpret_cast<const __m128i*>(src + x + 4 * k)));
    const __m128i bytes = _mm_packus_epi16(_mm_packs_epi32(l[0], l[1]), _mm_packs_epi32(l[2], l[3]));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(y + x), bytes);
  }
  return x;
}

// Cb and Cr of 2 blocks (4 pixels of each row): (Cb0, Cb1, Cr0, Cr1) in 32-bit lanes.
inline __m128i chroma2(const std::uint32_t* top, const std::uint32_t* bottom) {
  const __m128i cb_coefficients = _mm_setr_epi16(k_cbb, k_cbg, k_cbr, 0, k_cbb, k_cbg, k_cbr, 0);
  const __m128i cr_coefficients = _mm_setr_epi16(k_crb, k_crg, k_crr, 0, k_crb, k_crg, k_crr, 0);
  const __m128i zero = _mm_setzero_si128();
  const __m128i t = _mm_loadu_si128(reinterpret_cast<const __m128i*>(top));
  const __m128i b = _mm_loadu_si128(reinterpret_cast<const __m128i*>(bottom));
  // Each channel summed over the two rows (at most 510 in 16 bits), then over the two columns.
  const __m128i left_pixels = _mm_add_epi16(_mm_unpacklo_epi8(t, zero), _mm_unpacklo_epi8(b, zero));
  const __m128i right_pixels = _mm_add_epi16(_mm_unpackhi_epi8(t, zero), _mm_unpackhi_epi8(b, zero));
  const __m128i blocks = _mm_add_epi16(_mm_unpacklo_epi64(left_pixels, right_pixels),
                                       _mm_unpackhi_epi64(left_pixels, right_pixels));
  const __m128i sums = pair_sums(_mm_madd_epi16(blocks, cb_coefficients), _mm_madd_epi16(blocks, cr_coefficients));
  return _mm_srli_epi32(_mm_add_epi32(sums, _mm_set1_epi32(k_chroma_offset)), k_shift + 2);
}

int chroma_row_sse2(const std::uint32_t* top, const std::uint32_t* bottom, int width, std::uint8_t* cb,
                    std::uint8_t* cr) {
  int x = 0;  // in blocks
  for (; 2 * x + 16 <= width; x += 8) {
    __m128i c[4];
    for (int k = 0; k < 4; ++k) c[k] = chroma2(top + 2 * x + 4 * k, bottom + 2 * x + 4 * k);
    const auto lanes = [](__m128i a, __m128i b, int which) {  // (a0, a1, b0, b1) or (a2, a3, b2, b3)
      const __m128 fa = _mm_castsi128_ps(a), fb = _mm_castsi128_ps(b);
      return _mm_castps_si128(which == 0 ? _mm_movelh_ps(fa, fb) : _mm_movehl_ps(fb, fa));
    };
    const __m128i cb8 = _mm_packs_epi32(lanes(c[0], c[1], 0), lanes(c[2], c[3], 0));
    const __m128i cr8 = _mm_packs_epi32(lanes(c[0], c[1], 1), lanes(c[2], c[3], 1));
    const __m128i bytes = _mm_packus_epi16(cb8, cr8);
    _mm_storel_epi64(reinterpret_cast<__m128i*>(cb + x), bytes);
    _mm_storel_epi64(reinterpret_cast<__m128i*>(cr + x), _mm_unpackhi_epi64(bytes, bytes));
  }
  return x;
}
#endif

// Rows of one pair; `vector` uses SSE2 where there is, else the portable loops alone.
void row_pair(const std::uint32_t* top, const std::uint32_t* bottom, int width, bool two_rows, std::uint8_t* y0,
              std::uint8_t* y1, std::uint8_t* cb, std::uint8_t* cr, bool vector) {
  int luma_done = 0, chroma_done = 0;
#if defined(__SSE2__)
  if (vector) {
    luma_done = luma_row_sse2(top, width, y0);
    if (two_rows) luma_row_sse2(bottom, width, y1);
    chroma_done = chroma_row_sse2(top, bottom, width, cb, cr);
  }
#else
  (void)vector;
#endif
  luma_row(top, luma_done, width, y0);
  if (two_rows) luma_row(bottom, luma_done, width, y1);
  chroma_row(top, bottom, chroma_done, width, cb, cr);
}

void convert(const std::uint32_t* argb, int width, int height, const Yuv420Planes& out, bool vector) {
  for (int row = 0; row < (height + 1) / 2; ++row) {
    const int r0 = 2 * row, r1 = std::min(2 * row + 1, height - 1);
    row_pair(argb + static_cast<std::ptrdiff_t>(r0) * width, argb + static_cast<std::ptrdiff_t>(r1) * width, width,
             r1 != r0, out.y + static_cast<std::ptrdiff_t>(r0) * out.y_stride,
             out.y + static_cast<std::ptrdiff_t>(r1) * out.y_stride, out.cb + static_cast<std::ptrdiff_t>(row) * out.cb_stride,
             out.cr + static_cast<std::ptrdiff_t>(row) * out.cr_stride, vector);
  }
}

}  // namespace

void bt709_yuv420(const std::uint32_t* argb, int width, int height, const Yuv420Planes& out) {
  convert(argb, width, height, out, true);
}

void bt709_yuv420_portable(const std::uint32_t* argb, int width, int height, const Yuv420Planes& out) {
  convert(argb, width, height, out, false);
}

}  // namespace tptdg::render::detail
