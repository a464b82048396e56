#include "ffmpeg_library.hpp"

#include "tptdg/shared_library.hpp"

namespace tptdg::render::detail {
namespace {

FfmpegApi load() {
  constexpr const char* feature = "MP4 output";
  const SharedLibrary avutil(feature, TPTDG_SONAME_LIBAVUTIL, "libavutil-dev");
  const SharedLibrary avcodec(feature, TPTDG_SONAME_LIBAVCODEC, "libavcodec-dev");
  const SharedLibrary avformat(feature, TPTDG_SONAME_LIBAVFORMAT, "libavformat-dev");
  FfmpegApi api;
#define TPTDG_FFMPEG_BIND(library, function) library.bind(api.function, #function);
  TPTDG_FFMPEG_FUNCTIONS(TPTDG_FFMPEG_BIND)
#undef TPTDG_FFMPEG_BIND
  return api;
}

}  // namespace

const FfmpegApi& ffmpeg() {
  static const FfmpegApi api = load();
  return api;
}

}  // namespace tptdg::render::detail
