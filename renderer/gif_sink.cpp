// GIF sink: GIF89a looping forever (NETSCAPE2.0), one adaptive local palette per frame
// (PaletteBuilder, better than giflib's GifQuantizeBuffer, which maps white to 248), and frame
// differencing: each frame after the first covers only the bounding box of the pixels that changed,
// with unchanged pixels inside it transparent, so static parts never flicker and files stay small.
// Identical consecutive frames (and the hold) become one frame with a longer delay.
#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include "frame_sinks_internal.hpp"
#include "giflib_library.hpp"
#include "tptdg/error.hpp"
#include "tptdg/render/atomic_output.hpp"
#include "tptdg/render/palette.hpp"

namespace tptdg::render::detail {
namespace {

constexpr std::size_t k_buffer_bytes = 1 << 16;
constexpr long long k_max_delay_cs = 65535;  // the GIF delay field is 16 bits of 1/100 s

struct Rect {
  int x = 0, y = 0, w = 0, h = 0;
};

int bits_for(int colours) {
  int bits = 1;
  while ((1 << bits) < colours) ++bits;
  return bits;
}

class GifSink final : public FrameSink {
 public:
  explicit GifSink(const AnimationSpec& spec) : FrameSink(spec), out_(spec.output) {
    // giflib's EGifOpenFileName creates files 0600; open it ourselves so the umask decides.
    fd_ = ::open(out_.temp_path().c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (fd_ < 0) {
      throw Error(write_error(spec.output,
                              std::string(std::strerror(errno)) + "; choose another output path"));
    }
    try {
      open();
    } catch (...) {
      release();  // the destructor does not run when the constructor throws
      throw;
    }
  }

  ~GifSink() override { release(); }

  std::string description() const override {
    return "GIF89a looping, adaptive local palettes of up to 256 colours, changed regions only, " +
           std::to_string(spec().width) + "x" + std::to_string(spec().height) + " px, " +
           fps_text() + " fps as delays in 1/100 s";
  }

  void write_frame(const Image& frame) override {
    check_frame_size(frame, spec());
    for (std::size_t i = 0; i < frame.pixels.size(); ++i) current_[i] = over_white(frame.pixels[i]);
    const bool first = frames_ == 0;
    const Rect box = first ? Rect{0, 0, spec().width, spec().height} : changed_box();
    if (box.w == 0) {  // identical to the previous frame: show that one longer
      ++pending_end_;
      ++frames_;
      return;
    }
    flush_pending();
    quantise(box, first);
    pending_ = true;
    pending_start_ = frames_;
    pending_end_ = frames_ + 1;
    ++frames_;
    previous_.swap(current_);
  }

  void repeat_last_frame() override {
    if (frames_ == 0) throw EncodeError(write_error(spec().output, "no frame to repeat"));
    ++pending_end_;
    ++frames_;
  }

  void close() override {
    flush_pending();
    int error = 0;
    const int closed = giflib().EGifCloseFile(gif_, &error);  // writes the trailer, frees gif_
    gif_ = nullptr;
    if (closed == GIF_ERROR && io_error_ == 0) {
      throw EncodeError(write_error(spec().output, giflib().GifErrorString(error)));
    }
    flush_buffer();
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0 && io_error_ == 0) io_error_ = errno;
    if (io_error_ != 0) throw EncodeError(write_error(spec().output, std::strerror(io_error_)));
  }

  void commit() override {
    try {
      out_.commit();
    } catch (const Error& e) {
      throw EncodeError(e.what());
    }
  }

 private:
  void open() {
    const AnimationSpec& spec = this->spec();
    buffer_.reserve(k_buffer_bytes + 4096);
    int error = 0;
    gif_ = giflib().EGifOpen(this, &GifSink::output, &error);
    if (gif_ == nullptr)
      throw EncodeError(write_error(spec.output, giflib().GifErrorString(error)));
    giflib().EGifSetGifVersion(gif_, true);  // GIF89a: needed for delays, transparency and looping
    check(giflib().EGifPutScreenDesc(gif_, spec.width, spec.height, 8, 0, nullptr),
          "screen descriptor");
    // NETSCAPE2.0 application extension, loop count 0: loop forever.
    check(giflib().EGifPutExtensionLeader(gif_, APPLICATION_EXT_FUNC_CODE), "loop extension");
    check(giflib().EGifPutExtensionBlock(gif_, 11, "NETSCAPE2.0"), "loop extension");
    const unsigned char loop[3] = {1, 0, 0};
    check(giflib().EGifPutExtensionBlock(gif_, 3, loop), "loop extension");
    check(giflib().EGifPutExtensionTrailer(gif_), "loop extension");
    const std::size_t n = static_cast<std::size_t>(spec.width) * spec.height;
    previous_.assign(n, 0);
    current_.assign(n, 0);
    indices_.reserve(n);
    pending_indices_.reserve(n);
  }

  void release() {
    if (gif_ != nullptr) giflib().EGifCloseFile(gif_, nullptr);
    gif_ = nullptr;
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }

  std::string fps_text() const {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", spec().fps);
    return buf;
  }

  static int output(GifFileType* gif, const GifByteType* data, int length) {
    auto* self = static_cast<GifSink*>(gif->UserData);
    if (self->io_error_ != 0) return 0;
    self->buffer_.insert(self->buffer_.end(), data, data + length);
    if (self->buffer_.size() >= k_buffer_bytes && !self->flush_buffer()) return 0;
    return length;
  }

  bool flush_buffer() {
    std::size_t done = 0;
    while (done < buffer_.size() && io_error_ == 0) {
      const ssize_t n = ::write(fd_, buffer_.data() + done, buffer_.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        io_error_ = n < 0 ? errno : EIO;
        break;
      }
      done += static_cast<std::size_t>(n);
    }
    buffer_.clear();
    return io_error_ == 0;
  }

  void check(int status, const char* what) {
    if (status != GIF_ERROR && io_error_ == 0) return;
    if (io_error_ != 0) throw EncodeError(write_error(spec().output, std::strerror(io_error_)));
    throw EncodeError(write_error(
        spec().output, std::string("GIF ") + what + ": " + giflib().GifErrorString(gif_->Error)));
  }

  // Display time of frame k in centiseconds, rounded, so that delays (differences of these)
  // add up to the exact duration however the frame time falls between centiseconds.
  long long centiseconds(long long k) const {
    return std::llround(100.0 * static_cast<double>(k) / spec().fps);
  }

  Rect changed_box() const {
    const int w = spec().width, h = spec().height;
    int x0 = w, x1 = -1, y0 = h, y1 = -1;
    for (int y = 0; y < h; ++y) {
      const std::uint32_t* a = current_.data() + static_cast<std::size_t>(y) * w;
      const std::uint32_t* b = previous_.data() + static_cast<std::size_t>(y) * w;
      if (std::memcmp(a, b, static_cast<std::size_t>(w) * 4) == 0) continue;
      int l = 0;
      while (a[l] == b[l]) ++l;
      int r = w - 1;
      while (a[r] == b[r]) --r;
      x0 = std::min(x0, l);
      x1 = std::max(x1, r);
      if (y0 == h) y0 = y;
      y1 = y;
    }
    if (x1 < 0) return Rect{};
    return Rect{x0, y0, x1 - x0 + 1, y1 - y0 + 1};
  }

  void quantise(const Rect& box, bool first) {
    const int w = spec().width;
    palette_builder_.clear();
    bool has_unchanged = false;
    for (int y = box.y; y < box.y + box.h; ++y) {
      const std::uint32_t* c = current_.data() + static_cast<std::size_t>(y) * w;
      const std::uint32_t* p = previous_.data() + static_cast<std::size_t>(y) * w;
      if (first) {
        palette_builder_.add(c + box.x, static_cast<std::size_t>(box.w));
        continue;
      }
      for (int x = box.x; x < box.x + box.w; ++x) {
        if (c[x] != p[x]) {
          palette_builder_.add(c[x]);
        } else {
          has_unchanged = true;
        }
      }
    }
    const std::vector<std::uint32_t>& palette = palette_builder_.build(has_unchanged ? 255 : 256);
    transparent_ = has_unchanged ? static_cast<int>(palette.size()) : NO_TRANSPARENT_COLOR;
    indices_.clear();
    for (int y = box.y; y < box.y + box.h; ++y) {
      const std::uint32_t* c = current_.data() + static_cast<std::size_t>(y) * w;
      const std::uint32_t* p = previous_.data() + static_cast<std::size_t>(y) * w;
      for (int x = box.x; x < box.x + box.w; ++x) {
        indices_.push_back(!first && c[x] == p[x] ? static_cast<std::uint8_t>(transparent_)
                                                  : palette_builder_.index_of(c[x]));
      }
    }
    const int colours = static_cast<int>(palette.size()) + (has_unchanged ? 1 : 0);
    const int bits = bits_for(colours);
    colour_count_ = 1 << bits;
    std::memset(colours_, 0, sizeof colours_);
    for (std::size_t i = 0; i < palette.size(); ++i) {
      colours_[i].Red = static_cast<GifByteType>(palette[i] >> 16);
      colours_[i].Green = static_cast<GifByteType>(palette[i] >> 8);
      colours_[i].Blue = static_cast<GifByteType>(palette[i]);
    }
    pending_box_ = box;
    pending_transparent_ = transparent_;
    pending_indices_.swap(indices_);
    std::memcpy(pending_colours_, colours_, sizeof colours_);
    pending_colour_count_ = colour_count_;
  }

  void put_control(long long delay, int transparent) {
    GraphicsControlBlock gcb{};
    gcb.DisposalMode = DISPOSE_DO_NOT;
    gcb.UserInputFlag = false;
    gcb.DelayTime = static_cast<int>(delay);
    gcb.TransparentColor = transparent;
    GifByteType extension[4];
    const std::size_t length = giflib().EGifGCBToExtension(&gcb, extension);
    check(giflib().EGifPutExtension(gif_, GRAPHICS_EXT_FUNC_CODE, static_cast<int>(length),
                                    extension),
          "graphics control");
  }

  void flush_pending() {
    if (!pending_) return;
    pending_ = false;
    long long delay = centiseconds(pending_end_) - centiseconds(pending_start_);
    const Rect& b = pending_box_;
    put_control(std::min(delay, k_max_delay_cs), pending_transparent_);
    ColorMapObject map{pending_colour_count_, bits_for(pending_colour_count_), false,
                       pending_colours_};
    check(giflib().EGifPutImageDesc(gif_, b.x, b.y, b.w, b.h, false, &map), "image descriptor");
    for (int y = 0; y < b.h; ++y) {
      check(giflib().EGifPutLine(gif_, pending_indices_.data() + static_cast<std::size_t>(y) * b.w,
                                 b.w),
            "image data");
    }
    // Holds longer than 655.35 s: carry on with invisible 1x1 frames.
    delay -= std::min(delay, k_max_delay_cs);
    while (delay > 0) {
      const long long part = std::min(delay, k_max_delay_cs);
      put_control(part, 0);
      GifColorType two[2] = {};
      ColorMapObject tiny{2, 1, false, two};
      check(giflib().EGifPutImageDesc(gif_, 0, 0, 1, 1, false, &tiny), "image descriptor");
      GifPixelType pixel = 0;
      check(giflib().EGifPutLine(gif_, &pixel, 1), "image data");
      delay -= part;
    }
  }

  AtomicOutput out_;
  int fd_ = -1;
  GifFileType* gif_ = nullptr;
  std::vector<std::uint8_t> buffer_;
  int io_error_ = 0;

  PaletteBuilder palette_builder_;
  std::vector<std::uint32_t> previous_, current_;  // source frames over white, 0xFFRRGGBB
  std::vector<std::uint8_t> indices_;
  GifColorType colours_[256] = {};
  int colour_count_ = 0;
  int transparent_ = NO_TRANSPARENT_COLOR;
  long long frames_ = 0;  // frames received, repeats included

  // The last distinct frame, written once we know how long it stays on screen.
  bool pending_ = false;
  long long pending_start_ = 0, pending_end_ = 0;
  Rect pending_box_;
  int pending_transparent_ = NO_TRANSPARENT_COLOR;
  std::vector<std::uint8_t> pending_indices_;
  GifColorType pending_colours_[256] = {};
  int pending_colour_count_ = 0;
};

}  // namespace

std::unique_ptr<FrameSink> make_gif_sink(const AnimationSpec& spec) {
  return std::make_unique<GifSink>(spec);
}

}  // namespace tptdg::render::detail
