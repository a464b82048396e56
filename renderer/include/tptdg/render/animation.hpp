#pragma once
/// \file
/// The frame pipeline: frames are drawn on the calling thread while a worker thread encodes the
/// previous ones, through a small bounded queue, so drawing and encoding overlap and memory stays
/// flat however many frames there are.

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <stdexcept>
#include <string>

#include "tptdg/render/frame_sink.hpp"
#include "tptdg/render/image.hpp"

namespace tptdg::render {

/// Draws frame `index` (0-based) into `frame`, which arrives sized spec.width x spec.height and
/// holds an older frame's pixels: overwrite every pixel. Called on the calling thread, in order.
using DrawFrame = std::function<void(int index, Image& frame)>;

/// When to show the progress bar.
enum class ProgressMode {
  automatic,  ///< when `log` is std::cerr, stderr is a terminal and `quiet` is off
  always,     ///< always (tests)
  never,      ///< never
};

/// How the pipeline runs and what it reports.
struct AnimationOptions {
  /// No progress bar and no verbose lines.
  bool quiet = false;
  /// Plain lines on `log`: output, codec, size, rate, frame counts, then timings and file size.
  bool verbose = false;
  /// Progress bar policy; the bar is one line redrawn in place at most 10 times a second.
  ProgressMode progress = ProgressMode::automatic;
  /// Where progress and verbose lines go; nullptr means std::cerr.
  std::ostream* log = nullptr;
  /// Frames waiting between drawing and encoding, 1 to 8; memory is about (queue_frames + 2)
  /// frames of width * height * 4 bytes.
  int queue_frames = 2;
  /// Encoder settings for make_frame_sink (MP4 only).
  EncoderOptions encoder;
};

/// What a finished run did.
struct AnimationSummary {
  /// The committed output path.
  std::string output;
  /// Frames drawn by the callback.
  int frames_drawn = 0;
  /// Frames in the output, hold repeats included.
  int frames_written = 0;
  /// Length of the animation in seconds, frames_written / fps.
  double duration_seconds = 0.0;
  /// Wall time of the whole run in seconds.
  double wall_seconds = 0.0;
  /// Time spent in the drawing callback, seconds.
  double draw_seconds = 0.0;
  /// Time the worker spent encoding and writing, seconds.
  double encode_seconds = 0.0;
  /// Size of the output in bytes (a directory: the sum of its files).
  std::uintmax_t bytes = 0;
};

/// Thrown when SIGINT or SIGTERM stopped the run between frames; the output was not written. The
/// message is one line ("interrupted: 'out.mp4' not written"); exit with 128 + signal().
class Interrupted : public std::runtime_error {
 public:
  Interrupted(const std::string& message, int signal_number)
      : std::runtime_error(message), signal_(signal_number) {}
  /// The signal number (SIGINT, SIGTERM).
  int signal() const { return signal_; }

 private:
  int signal_;
};

/// Draws sink.spec().frame_count frames with `draw` and encodes them into `sink` on a worker
/// thread, adds the hold, closes and commits the sink. Polls interrupt_requested() between frames
/// under a CooperativeInterrupts guard. Throws Interrupted on SIGINT/SIGTERM, EncodeError when
/// encoding or drawing fails, tptdg::Error for a frame of the wrong size or bad options (the
/// callback's tptdg::Error is rethrown with the frame number); in every case the sink is left
/// uncommitted, so destroying it removes the partial output.
AnimationSummary encode_animation(FrameSink& sink, const DrawFrame& draw,
                                  const AnimationOptions& options = {});

/// make_frame_sink(spec, options.encoder) then encode_animation(): the whole animate command.
/// Throws as both do.
AnimationSummary export_animation(const AnimationSpec& spec, const DrawFrame& draw,
                                  const AnimationOptions& options = {});

}  // namespace tptdg::render
