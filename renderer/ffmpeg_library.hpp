#pragma once
// FFmpeg (libavformat, libavcodec, libavutil), loaded on first use (tptdg/shared_library.hpp):
// only MP4 output needs it. The MP4 sink calls FFmpeg through this table alone.

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/avutil.h>
#include <libavutil/log.h>
#include <libavutil/opt.h>
}

// X(library, function): each FFmpeg function the MP4 sink calls, with the library that exports it.
#define TPTDG_FFMPEG_FUNCTIONS(X)                                                                 \
  X(avutil, av_strerror) X(avutil, av_log_get_level) X(avutil, av_log_set_level)                  \
  X(avutil, av_d2q) X(avutil, av_dict_set) X(avutil, av_dict_free) X(avutil, av_frame_alloc)      \
  X(avutil, av_frame_free) X(avutil, av_frame_get_buffer) X(avutil, av_frame_make_writable)       \
  X(avcodec, avcodec_find_encoder_by_name) X(avcodec, avcodec_alloc_context3)                     \
  X(avcodec, avcodec_free_context) X(avcodec, avcodec_open2)                                      \
  X(avcodec, avcodec_parameters_from_context) X(avcodec, avcodec_send_frame)                      \
  X(avcodec, avcodec_receive_packet) X(avcodec, av_packet_alloc) X(avcodec, av_packet_free)       \
  X(avcodec, av_packet_rescale_ts)                                                                \
  X(avformat, avformat_alloc_output_context2) X(avformat, avformat_free_context)                  \
  X(avformat, avformat_new_stream) X(avformat, avformat_write_header)                             \
  X(avformat, av_interleaved_write_frame) X(avformat, av_write_trailer) X(avformat, avio_open)    \
  X(avformat, avio_closep)

namespace tptdg::render::detail {

struct FfmpegApi {
#define TPTDG_FFMPEG_DECLARE(library, function) decltype(&::function) function = nullptr;
  TPTDG_FFMPEG_FUNCTIONS(TPTDG_FFMPEG_DECLARE)
#undef TPTDG_FFMPEG_DECLARE
};

/// FFmpeg's entry points, loaded once (thread-safe); throws tptdg::Error, naming the library and
/// its package, if a library or a function is missing.
const FfmpegApi& ffmpeg();

}  // namespace tptdg::render::detail
