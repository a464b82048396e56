#include "osmesa_library.hpp"

#include "tptdg/shared_library.hpp"

namespace tptdg::render::detail {
namespace {

OsMesaApi load() {
  const SharedLibrary library("gl canvas", TPTDG_SONAME_LIBOSMESA, "libosmesa6");
  OsMesaApi api;
  library.bind(api.create_context_attribs, "OSMesaCreateContextAttribs");
  library.bind(api.destroy_context, "OSMesaDestroyContext");
  library.bind(api.make_current, "OSMesaMakeCurrent");
  library.bind(api.get_proc_address, "OSMesaGetProcAddress");
  return api;
}

}  // namespace

const OsMesaApi& osmesa() {
  static const OsMesaApi api = load();
  return api;
}

}  // namespace tptdg::render::detail
