// Validation of animation requests: every rule and message lives here.
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "tptdg/error.hpp"
#include "tptdg/limits.hpp"
#include "tptdg/render/atomic_output.hpp"
#include "tptdg/render/frame_sink.hpp"

namespace tptdg::render {
namespace {

namespace fs = std::filesystem;

constexpr double k_max_fps = limits::fps_max.value;
// GIF delays are whole centiseconds and browsers slow delays under 2 cs down to 10 cs.
constexpr double k_max_gif_fps = 50.0;
constexpr std::array<const char*, 9> k_presets = {
    "ultrafast", "superfast", "veryfast", "faster", "fast", "medium", "slow", "slower", "veryslow"};

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::string number(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

AnimationFormat format_of_path(const std::string& output) {
  std::error_code ec;
  if (output.back() == '/') return AnimationFormat::png_frames;
  const fs::path path(output);
  const std::string ext = lower(path.extension().string());
  if (ext == ".mp4") return AnimationFormat::mp4;
  if (ext == ".gif") return AnimationFormat::gif;
  if (fs::is_directory(path, ec) || ext.empty()) return AnimationFormat::png_frames;
  throw Error("output '" + output + "' has unknown extension '" + path.extension().string() +
              "'; use a .mp4 or .gif file, or a directory for PNG frames (end its name with '/')");
}

bool is_frame_file_name(const std::string& name) {
  if (name.size() < 11 || name.rfind("frame_", 0) != 0) return false;
  if (name.compare(name.size() - 4, 4, ".png") != 0) return false;
  return std::all_of(name.begin() + 6, name.end() - 4,
                     [](unsigned char c) { return std::isdigit(c) != 0; });
}

void check_output_path(const std::string& output, AnimationFormat format) {
  std::error_code ec;
  fs::path path(output);
  if (format == AnimationFormat::png_frames) {
    while (!path.empty() && path.filename().empty() && path != path.root_path()) {
      path = path.parent_path();  // drop trailing '/'
    }
    const std::string name = path.filename().string();
    if (name.empty() || name == "." || name == "..") {
      throw Error("output '" + output + "' names no frame directory; give a directory name");
    }
    if (fs::exists(path, ec) && !fs::is_directory(path, ec)) {
      throw Error("output '" + output +
                  "' exists and is not a directory; remove it or choose another output path");
    }
    if (fs::is_directory(path, ec)) {
      // The directory is replaced as a whole on commit: never throw away someone's files.
      for (const auto& entry : fs::directory_iterator(path, ec)) {
        if (!entry.is_regular_file(ec) || !is_frame_file_name(entry.path().filename().string())) {
          throw Error("output directory '" + output + "' holds '" +
                      entry.path().filename().string() +
                      "', not only frame_*.png files; choose a new or empty directory");
        }
      }
    }
  } else if (fs::is_directory(path, ec)) {
    throw Error("output '" + output + "' is a directory; give a file name ending in " +
                (format == AnimationFormat::mp4 ? ".mp4" : ".gif"));
  }
  check_parent_directory(path.string());
}

}  // namespace

int hold_frame_count(const AnimationSpec& spec) {
  if (!(spec.hold_seconds > 0.0)) return 0;
  return static_cast<int>(std::max(1.0, std::round(spec.hold_seconds * spec.fps)));
}

std::string format_name(AnimationFormat format) {
  switch (format) {
    case AnimationFormat::mp4:
      return "MP4";
    case AnimationFormat::gif:
      return "GIF";
    case AnimationFormat::png_frames:
      return "PNG frames";
  }
  return "?";
}

AnimationFormat check_animation_spec(const AnimationSpec& spec, const EncoderOptions& options) {
  if (spec.output.empty()) {
    throw Error("animation output path is empty; give a .mp4 or .gif file or a directory");
  }
  const AnimationFormat format = format_of_path(spec.output);

  check_image_size(spec.width, spec.height, "animation frame", limits::frame_pixels);
  if (format == AnimationFormat::mp4 && (spec.width % 2 != 0 || spec.height % 2 != 0)) {
    throw Error("MP4 (H.264, yuv420p) needs an even frame size, got " + std::to_string(spec.width) +
                "x" + std::to_string(spec.height) + " px; use even width and height, e.g. " +
                std::to_string(spec.width + spec.width % 2) + "x" +
                std::to_string(spec.height + spec.height % 2));
  }

  if (!std::isfinite(spec.fps) || spec.fps <= 0.0) {
    throw Error("animation fps is " + number(spec.fps) + "; use a finite frame rate > 0, e.g. 30");
  }
  limits::check(limits::fps_min, spec.fps, "animation fps", "use a higher frame rate, e.g. 30");
  if (spec.fps > k_max_fps) {
    throw Error("animation fps " + number(spec.fps) + " is too high; use at most " +
                number(k_max_fps));
  }
  if (format == AnimationFormat::gif && spec.fps > k_max_gif_fps) {
    throw Error("animation fps " + number(spec.fps) +
                " is too high for GIF (delays are whole 1/100 s, browsers slow down delays under "
                "2/100 s); use at most 50 fps, or .mp4");
  }

  if (spec.frame_count < 1) {
    throw Error("animation has " + std::to_string(spec.frame_count) +
                " frames; it needs at least 1 frame");
  }
  if (!std::isfinite(spec.hold_seconds) || spec.hold_seconds < 0.0) {
    throw Error("animation hold is " + number(spec.hold_seconds) +
                " s; use a finite number of seconds >= 0");
  }
  limits::check(limits::animation_seconds, spec.hold_seconds, "animation hold", "hold the last frame shorter");
  const double hold =
      spec.hold_seconds > 0.0 ? std::max(1.0, std::round(spec.hold_seconds * spec.fps)) : 0.0;
  const double total = static_cast<double>(spec.frame_count) + hold;
  // Keeps frame numbers, timestamps and PNG names inside int, and time and disk bounded.
  limits::check(limits::animation_frames, total, "animation frames with the hold",
                "fewer frames: lower fps, a shorter video or a shorter hold");

  if (format == AnimationFormat::mp4) {
    if (options.crf < 0 || options.crf > 51) {
      throw Error("MP4 crf " + std::to_string(options.crf) +
                  " is out of range; use 0 (lossless) to 51, e.g. 20");
    }
    if (std::find(k_presets.begin(), k_presets.end(), options.preset) == k_presets.end()) {
      throw Error("MP4 preset '" + options.preset +
                  "' is unknown; use one of ultrafast, superfast, veryfast, faster, fast, medium, "
                  "slow, slower, veryslow");
    }
    if (options.threads < 1 || options.threads > 16) {
      throw Error("MP4 encoder threads " + std::to_string(options.threads) +
                  " is out of range; use 1 to 16");
    }
  }

  check_output_path(spec.output, format);
  return format;
}

}  // namespace tptdg::render
