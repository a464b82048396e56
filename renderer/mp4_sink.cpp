// MP4 sink: BGRA -> yuv420p (BT.709, limited range, yuv420.hpp), H.264 with libx264, MP4 with
// libavformat (+faststart so browsers can start playing before the whole file has arrived). FFmpeg
// is loaded when the first MP4 sink opens (ffmpeg_library.hpp).
#include <cstring>
#include <mutex>
#include <vector>

#include "ffmpeg_library.hpp"
#include "frame_sinks_internal.hpp"
#include "tptdg/error.hpp"
#include "tptdg/render/atomic_output.hpp"
#include "yuv420.hpp"

namespace tptdg::render::detail {
namespace {

std::string av_error(int code) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {};
  ffmpeg().av_strerror(code, buf, sizeof buf);
  return buf;
}

// libav* print warnings, x264 its banner and errors; the tool reports errors itself in one line
// (av_strerror), so keep the libraries silent unless the caller already asked for more.
void quiet_libav_logging() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (ffmpeg().av_log_get_level() == AV_LOG_INFO) ffmpeg().av_log_set_level(AV_LOG_QUIET);
  });
}

class Mp4Sink final : public FrameSink {
 public:
  Mp4Sink(const AnimationSpec& spec, const EncoderOptions& options)
      : FrameSink(spec), out_(spec.output), options_(options) {
    quiet_libav_logging();
    try {
      open();
    } catch (...) {
      release();  // the destructor does not run when the constructor throws
      throw;
    }
  }

  ~Mp4Sink() override { release(); }

  std::string description() const override {
    return "H.264 MP4 (libx264 preset " + options_.preset + ", crf " +
           std::to_string(options_.crf) + ", " + std::to_string(options_.threads) +
           " threads, yuv420p BT.709), " + std::to_string(spec().width) + "x" +
           std::to_string(spec().height) + " px, " + std::to_string(rate_.num) + "/" +
           std::to_string(rate_.den) + " fps";
  }

  void write_frame(const Image& frame) override {
    check_frame_size(frame, spec());
    const std::uint32_t* src = frame.pixels.data();
    if (!is_opaque(frame)) {
      composite_.resize(frame.pixels.size());
      for (std::size_t i = 0; i < frame.pixels.size(); ++i)
        composite_[i] = over_white(frame.pixels[i]);
      src = composite_.data();
    }
    // The encoder may still reference the previous picture; copy-on-write if so.
    check(ffmpeg().av_frame_make_writable(frame_), "cannot allocate a video frame");
    bt709_yuv420(src, frame.width, frame.height,
                 {frame_->data[0], frame_->linesize[0], frame_->data[1], frame_->linesize[1], frame_->data[2],
                  frame_->linesize[2]});
    have_frame_ = true;
    encode(frame_);
  }

  void repeat_last_frame() override {
    if (!have_frame_) throw EncodeError(write_error(spec().output, "no frame to repeat"));
    encode(frame_);  // same picture, next timestamp: x264 codes it as skips
  }

  void close() override {
    encode(nullptr);  // drain the encoder's delayed frames
    check(ffmpeg().av_write_trailer(format_), "cannot finish the MP4 file");
    check(ffmpeg().avio_closep(&format_->pb), "cannot close the file");
  }

  void commit() override {
    try {
      out_.commit();
    } catch (const Error& e) {
      throw EncodeError(e.what());
    }
  }

 private:
  void release() {
    if (format_ != nullptr && format_->pb != nullptr) ffmpeg().avio_closep(&format_->pb);
    ffmpeg().avformat_free_context(format_);
    format_ = nullptr;
    ffmpeg().avcodec_free_context(&codec_);
    ffmpeg().av_frame_free(&frame_);
    ffmpeg().av_packet_free(&packet_);
  }

  void check(int code, const char* what) const {
    if (code < 0)
      throw EncodeError(write_error(spec().output, std::string(what) + ": " + av_error(code)));
  }

  void open() {
    const AnimationSpec& s = spec();
    const std::string& path = out_.temp_path();
    // The temporary name does not end in .mp4, so name the muxer explicitly.
    if (ffmpeg().avformat_alloc_output_context2(&format_, nullptr, "mp4", path.c_str()) < 0 ||
        !format_) {
      throw Error(
          "cannot write MP4: FFmpeg has no mp4 muxer; install libavformat "
          "(scripts/install-deps.sh)");
    }
    const AVCodec* codec = ffmpeg().avcodec_find_encoder_by_name("libx264");
    if (codec == nullptr) {
      throw Error(
          "cannot write MP4: FFmpeg was built without libx264; install Debian's "
          "libavcodec (scripts/install-deps.sh)");
    }
    stream_ = ffmpeg().avformat_new_stream(format_, nullptr);
    codec_ = ffmpeg().avcodec_alloc_context3(codec);
    frame_ = ffmpeg().av_frame_alloc();
    packet_ = ffmpeg().av_packet_alloc();
    if (!stream_ || !codec_ || !frame_ || !packet_)
      throw EncodeError(write_error(s.output, "out of memory"));

    // A rational rate: 30 -> 30/1, 29.97 -> 2997/100. One tick of the time base is one frame.
    rate_ = ffmpeg().av_d2q(s.fps, 1001000);
    codec_->width = s.width;
    codec_->height = s.height;
    codec_->pix_fmt = AV_PIX_FMT_YUV420P;
    codec_->time_base = av_inv_q(rate_);
    codec_->framerate = rate_;
    codec_->sample_aspect_ratio = AVRational{1, 1};
    codec_->color_range = AVCOL_RANGE_MPEG;
    codec_->colorspace = AVCOL_SPC_BT709;
    codec_->color_primaries = AVCOL_PRI_BT709;
    codec_->color_trc = AVCOL_TRC_BT709;
    codec_->thread_count = options_.threads;  // a fixed count: x264's output depends on it
    if (format_->oformat->flags & AVFMT_GLOBALHEADER) codec_->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;

    AVDictionary* codec_options = nullptr;
    ffmpeg().av_dict_set(&codec_options, "preset", options_.preset.c_str(), 0);
    ffmpeg().av_dict_set(&codec_options, "crf", std::to_string(options_.crf).c_str(), 0);
    const int opened = ffmpeg().avcodec_open2(codec_, codec, &codec_options);
    ffmpeg().av_dict_free(&codec_options);
    if (opened < 0) {
      throw EncodeError("cannot open the H.264 encoder for '" + s.output +
                        "': " + av_error(opened));
    }
    check(ffmpeg().avcodec_parameters_from_context(stream_->codecpar, codec_),
          "cannot set stream parameters");
    stream_->time_base = codec_->time_base;
    stream_->avg_frame_rate = rate_;
    stream_->r_frame_rate = rate_;

    frame_->format = codec_->pix_fmt;
    frame_->width = s.width;
    frame_->height = s.height;
    frame_->color_range = codec_->color_range;
    frame_->colorspace = codec_->colorspace;
    frame_->color_primaries = codec_->color_primaries;
    frame_->color_trc = codec_->color_trc;
    check(ffmpeg().av_frame_get_buffer(frame_, 0), "cannot allocate a video frame");


    const int io = ffmpeg().avio_open(&format_->pb, path.c_str(), AVIO_FLAG_WRITE);
    if (io < 0) throw Error(write_error(s.output, av_error(io) + "; choose another output path"));
    AVDictionary* mux_options = nullptr;
    ffmpeg().av_dict_set(&mux_options, "movflags", "+faststart", 0);
    const int header = ffmpeg().avformat_write_header(format_, &mux_options);
    ffmpeg().av_dict_free(&mux_options);
    check(header, "cannot write the MP4 header");
  }

  void encode(AVFrame* frame) {
    if (frame != nullptr) frame->pts = next_pts_++;
    check(ffmpeg().avcodec_send_frame(codec_, frame), "H.264 encoder failed");
    for (;;) {
      const int got = ffmpeg().avcodec_receive_packet(codec_, packet_);
      if (got == AVERROR(EAGAIN) || got == AVERROR_EOF) break;
      check(got, "H.264 encoder failed");
      // Constant frame rate: every packet lasts one frame, including the last, so the stream's
      // duration is frames / fps exactly.
      packet_->duration = 1;
      ffmpeg().av_packet_rescale_ts(packet_, codec_->time_base, stream_->time_base);
      packet_->stream_index = stream_->index;
      check(ffmpeg().av_interleaved_write_frame(format_, packet_), "cannot write video data");
      if (format_->pb->error < 0) check(format_->pb->error, "cannot write video data");
    }
  }

  AtomicOutput out_;
  EncoderOptions options_;
  AVRational rate_{30, 1};
  AVFormatContext* format_ = nullptr;
  AVStream* stream_ = nullptr;
  AVCodecContext* codec_ = nullptr;
  AVFrame* frame_ = nullptr;
  AVPacket* packet_ = nullptr;
  std::int64_t next_pts_ = 0;
  bool have_frame_ = false;
  std::vector<std::uint32_t> composite_;
};

}  // namespace

std::unique_ptr<FrameSink> make_mp4_sink(const AnimationSpec& spec, const EncoderOptions& options) {
  return std::make_unique<Mp4Sink>(spec, options);
}

}  // namespace tptdg::render::detail
