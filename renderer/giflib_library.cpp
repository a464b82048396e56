#include "giflib_library.hpp"

#include "tptdg/shared_library.hpp"

namespace tptdg::render::detail {
namespace {

GiflibApi load() {
  const SharedLibrary gif("GIF output", TPTDG_SONAME_LIBGIF, "libgif-dev");
  GiflibApi api;
#define TPTDG_GIFLIB_BIND(function) gif.bind(api.function, #function);
  TPTDG_GIFLIB_FUNCTIONS(TPTDG_GIFLIB_BIND)
#undef TPTDG_GIFLIB_BIND
  return api;
}

}  // namespace

const GiflibApi& giflib() {
  static const GiflibApi api = load();
  return api;
}

}  // namespace tptdg::render::detail
