// PNG frames sink: frame_000001.png, frame_000002.png, ... in a temporary directory renamed into
// place by commit(). Hold repeats are hard links to the last frame.
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "frame_sinks_internal.hpp"
#include "tptdg/error.hpp"
#include "tptdg/render/atomic_output.hpp"

namespace tptdg::render::detail {
namespace {

namespace fs = std::filesystem;

std::string strip_trailing_slashes(std::string path) {
  while (path.size() > 1 && path.back() == '/') path.pop_back();
  return path;
}

class PngFramesSink final : public FrameSink {
 public:
  explicit PngFramesSink(const AnimationSpec& spec)
      : FrameSink(spec), out_(strip_trailing_slashes(spec.output)) {
    const long long total = static_cast<long long>(spec.frame_count) + hold_frame_count(spec);
    digits_ = std::max(6, static_cast<int>(std::to_string(total).size()));
    if (::mkdir(out_.temp_path().c_str(), 0777) != 0) {
      throw Error(write_error(spec.output,
                              std::string(std::strerror(errno)) + "; choose another output path"));
    }
  }

  std::string description() const override {
    return "PNG frames " + name(1) + ", " + name(2) + ", ... in '" + spec().output + "', " +
           std::to_string(spec().width) + "x" + std::to_string(spec().height) + " px";
  }

  void write_frame(const Image& frame) override {
    check_frame_size(frame, spec());
    ++count_;
    const std::string path = out_.temp_path() + "/" + name(count_);
    try {
      write_png(frame, path);
    } catch (const std::runtime_error& e) {
      throw EncodeError(
          write_error(spec().output, "frame " + std::to_string(count_) + ": " + e.what()));
    }
  }

  void repeat_last_frame() override {
    if (count_ == 0) throw EncodeError(write_error(spec().output, "no frame to repeat"));
    const std::string last = out_.temp_path() + "/" + name(count_);
    ++count_;
    const std::string next = out_.temp_path() + "/" + name(count_);
    if (::link(last.c_str(), next.c_str()) == 0) return;
    std::error_code ec;  // file systems without hard links: copy
    if (!fs::copy_file(last, next, ec)) {
      throw EncodeError(
          write_error(spec().output, "frame " + std::to_string(count_) + ": " + ec.message()));
    }
  }

  void close() override {}

  void commit() override {
    try {
      out_.commit();
    } catch (const Error& e) {
      throw EncodeError(e.what());
    }
  }

 private:
  std::string name(long long number) const {
    char digits[32];
    std::snprintf(digits, sizeof digits, "%0*lld", digits_, number);
    return std::string("frame_") + digits + ".png";
  }

  AtomicOutput out_;
  int digits_ = 6;
  long long count_ = 0;
};

}  // namespace

std::unique_ptr<FrameSink> make_png_frames_sink(const AnimationSpec& spec) {
  return std::make_unique<PngFramesSink>(spec);
}

}  // namespace tptdg::render::detail
