#pragma once
/// \file
/// Where animation frames go: an H.264 MP4 file, a looping GIF file, or a directory of numbered
/// PNG frames, chosen from the output path. Every sink writes to a temporary sibling and renames
/// it into place on commit(), so a failed or interrupted run leaves no output behind.

#include <memory>
#include <stdexcept>
#include <string>

#include "tptdg/render/image.hpp"

namespace tptdg::render {

/// The container an animation is written to.
enum class AnimationFormat {
  mp4,         ///< H.264 (libx264, yuv420p, BT.709 limited range) in MP4 with +faststart
  gif,         ///< GIF89a looping forever, one adaptive local palette per frame
  png_frames,  ///< a directory of frame_000001.png, frame_000002.png, ...
};

/// What to write: the output path and the shape of the animation. All fields are checked by
/// check_animation_spec().
struct AnimationSpec {
  /// A `.mp4` or `.gif` file (case-insensitive), or a directory for PNG frames (an existing
  /// directory, a path ending in '/', or a path without extension).
  std::string output;
  /// Frame width in pixels (MP4: even).
  int width = 0;
  /// Frame height in pixels (MP4: even).
  int height = 0;
  /// Frames per second, finite, in (0, 1000]; at most 50 for GIF (delays are whole 1/100 s).
  double fps = 30.0;
  /// Frames the caller draws, >= 1.
  int frame_count = 0;
  /// Seconds the last frame stays on screen after its own frame time, finite, >= 0.
  double hold_seconds = 0.0;
};

/// Encoder settings; only MP4 has any. Defaults suit 720p figures on two cores.
struct EncoderOptions {
  /// x264 constant rate factor, 0 (lossless) to 51; 20 keeps thin lines crisp.
  int crf = 20;
  /// x264 preset, ultrafast to veryslow.
  std::string preset = "veryfast";
  /// x264 threads, 1 to 16. Fixed (not "auto") so the bytes do not depend on the machine.
  int threads = 2;
};

/// Frames the hold adds: 0 without hold, else max(1, round(hold_seconds * fps)).
int hold_frame_count(const AnimationSpec& spec);

/// Validates `spec` and `options` (the one place animation input is checked) and returns the
/// format the output path selects. Throws tptdg::Error with a one-line message naming the field
/// and the fix: unknown extension, empty path, missing or unwritable directory, an output file
/// name that is a directory (or a frame directory that is a file or holds other files), size out
/// of range or odd for MP4, fps not finite or out of range, no frames, negative hold, bad crf,
/// preset or threads.
AnimationFormat check_animation_spec(const AnimationSpec& spec, const EncoderOptions& options = {});

/// "MP4", "GIF" or "PNG frames".
std::string format_name(AnimationFormat format);

/// A failure while encoding or writing (full disk, encoder error, failed drawing callback); the
/// message is one line. Bad input is tptdg::Error instead.
class EncodeError : public std::runtime_error {
 public:
  explicit EncodeError(const std::string& message) : std::runtime_error(message) {}
};

/// Receives the frames of one animation in order and writes them to its output. Not thread-safe:
/// call it from one thread at a time. Destroying a sink that was not committed removes whatever it
/// wrote.
class FrameSink {
 public:
  virtual ~FrameSink() = default;
  FrameSink(const FrameSink&) = delete;
  FrameSink& operator=(const FrameSink&) = delete;

  /// The validated spec the sink was made for.
  const AnimationSpec& spec() const { return spec_; }
  /// One line for verbose output: codec, settings, size, rate.
  virtual std::string description() const = 0;

  /// Appends a frame of exactly spec().width x spec().height; pixels with alpha < 255 are shown
  /// over white (PNG frames keep the alpha). Throws EncodeError on write or encoder failure.
  virtual void write_frame(const Image& frame) = 0;
  /// Appends another copy of the last frame, cheaply where the format allows (MP4: no colour
  /// conversion; GIF: a longer delay; PNG: a hard link). Requires a prior write_frame().
  virtual void repeat_last_frame() = 0;
  /// Flushes the encoder and closes the temporary output; nothing is visible yet. Throws
  /// EncodeError on failure.
  virtual void close() = 0;
  /// Renames the closed temporary output onto spec().output. Throws EncodeError on failure.
  virtual void commit() = 0;

 protected:
  explicit FrameSink(AnimationSpec spec) : spec_(std::move(spec)) {}

 private:
  AnimationSpec spec_;
};

/// Checks `spec` (check_animation_spec) and opens the sink its output path selects; the temporary
/// output exists from here on. Throws tptdg::Error for bad input or an output that cannot be
/// created.
std::unique_ptr<FrameSink> make_frame_sink(const AnimationSpec& spec,
                                           const EncoderOptions& options = {});

}  // namespace tptdg::render
