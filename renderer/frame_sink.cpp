#include "tptdg/render/frame_sink.hpp"

#include "frame_sinks_internal.hpp"
#include "tptdg/error.hpp"
#include "tptdg/render/atomic_output.hpp"

namespace tptdg::render {

namespace detail {

bool is_opaque(const Image& frame) {
  std::uint32_t all = 0xFFFFFFFFu;
  for (const std::uint32_t p : frame.pixels) all &= p;  // vectorises; no early exit needed
  return (all >> 24) == 0xFFu;
}

void check_frame_size(const Image& frame, const AnimationSpec& spec) {
  if (frame.width != spec.width || frame.height != spec.height ||
      frame.pixels.size() != static_cast<std::size_t>(spec.width) * spec.height) {
    throw Error("animation frame is " + std::to_string(frame.width) + "x" +
                std::to_string(frame.height) + " px, expected " + std::to_string(spec.width) + "x" +
                std::to_string(spec.height) + "; draw every frame at the animation's size");
  }
}

std::string write_error(const std::string& path, const std::string& reason) {
  return "cannot write '" + path + "': " + reason;
}

}  // namespace detail

std::unique_ptr<FrameSink> make_frame_sink(const AnimationSpec& spec,
                                           const EncoderOptions& options) {
  const AnimationFormat format = check_animation_spec(spec, options);
  set_interrupt_message("'" + spec.output + "'");
  switch (format) {
    case AnimationFormat::mp4:
      return detail::make_mp4_sink(spec, options);
    case AnimationFormat::gif:
      return detail::make_gif_sink(spec);
    case AnimationFormat::png_frames:
      return detail::make_png_frames_sink(spec);
  }
  return nullptr;
}

}  // namespace tptdg::render
