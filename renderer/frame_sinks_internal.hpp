#pragma once
// Private to tptdg::render: the concrete sinks behind make_frame_sink(), and helpers they share.

#include <cstdint>
#include <memory>
#include <string>

#include "tptdg/render/frame_sink.hpp"

namespace tptdg::render::detail {

// Each takes a spec already checked by check_animation_spec().
std::unique_ptr<FrameSink> make_mp4_sink(const AnimationSpec& spec, const EncoderOptions& options);
std::unique_ptr<FrameSink> make_gif_sink(const AnimationSpec& spec);
std::unique_ptr<FrameSink> make_png_frames_sink(const AnimationSpec& spec);

// True if every pixel of `frame` has alpha 255.
bool is_opaque(const Image& frame);

// Premultiplied ARGB over opaque white, as 0xFFRRGGBB: c + (255 - a) per channel.
inline std::uint32_t over_white(std::uint32_t argb) {
  const std::uint32_t a = argb >> 24;
  const std::uint32_t add = 255u - a;
  const std::uint32_t r = ((argb >> 16) & 0xFFu) + add;
  const std::uint32_t g = ((argb >> 8) & 0xFFu) + add;
  const std::uint32_t b = (argb & 0xFFu) + add;
  // Premultiplied channels never exceed alpha; clamp anyway so bad input cannot wrap around.
  const auto clamp = [](std::uint32_t c) { return c > 255u ? 255u : c; };
  return 0xFF000000u | (clamp(r) << 16) | (clamp(g) << 8) | clamp(b);
}

// Throws tptdg::Error unless `frame` is spec.width x spec.height.
void check_frame_size(const Image& frame, const AnimationSpec& spec);

// One line: "cannot write 'PATH': REASON".
std::string write_error(const std::string& path, const std::string& reason);

}  // namespace tptdg::render::detail
