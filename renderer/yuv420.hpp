#pragma once
// BGRA (ARGB32, opaque) to planar 4:2:0 Y'CbCr in BT.709 limited range, in integers: the same
// bytes on every machine, and cheaper than libswscale's bit-exact path (BENCHMARKS.md): SSE2 on
// x86-64, the same integer arithmetic in portable loops elsewhere.

#include <cstdint>

namespace tptdg::render::detail {

/// The three planes of a 4:2:0 picture: Y' full size, Cb and Cr (width + 1) / 2 x (height + 1) / 2.
struct Yuv420Planes {
  std::uint8_t* y;
  int y_stride;
  std::uint8_t* cb;
  int cb_stride;
  std::uint8_t* cr;
  int cr_stride;
};

/// Converts `width` x `height` opaque pixels (0xAARRGGBB, rows `width` apart; alpha ignored).
/// Y' = 16 + 219 (Kr R + Kg G + Kb B) / 255 with Kr = 0.2126, Kb = 0.0722 per pixel; Cb and Cr
/// (offset 128, scale 224 / 255) from the mean colour of each 2x2 block (centred chroma; the last
/// column or row repeated for odd sizes). Coefficients in 16-bit fixed point, rounded to nearest:
/// within 1 of the exact formula (tests/test_frame_sink.cpp).
void bt709_yuv420(const std::uint32_t* argb, int width, int height, const Yuv420Planes& out);

/// The same bytes by the portable loops alone: what other processors run, and the reference the
/// tests hold the SSE2 loop to.
void bt709_yuv420_portable(const std::uint32_t* argb, int width, int height, const Yuv420Planes& out);

}  // namespace tptdg::render::detail
