#pragma once
// giflib, loaded on first use (tptdg/shared_library.hpp): only GIF output needs it. The GIF sink calls
// giflib through this table alone.

#include <gif_lib.h>

#define TPTDG_GIFLIB_FUNCTIONS(X)                                                                 \
  X(EGifOpen) X(EGifCloseFile) X(EGifSetGifVersion) X(EGifPutScreenDesc) X(EGifPutImageDesc)      \
  X(EGifPutLine) X(EGifPutExtension) X(EGifPutExtensionLeader) X(EGifPutExtensionBlock)           \
  X(EGifPutExtensionTrailer) X(EGifGCBToExtension) X(GifErrorString)

namespace tptdg::render::detail {

struct GiflibApi {
#define TPTDG_GIFLIB_DECLARE(function) decltype(&::function) function = nullptr;
  TPTDG_GIFLIB_FUNCTIONS(TPTDG_GIFLIB_DECLARE)
#undef TPTDG_GIFLIB_DECLARE
};

/// giflib's entry points, loaded once (thread-safe); throws tptdg::Error, naming the package, if
/// the library or a function is missing.
const GiflibApi& giflib();

}  // namespace tptdg::render::detail
