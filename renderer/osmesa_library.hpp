#pragma once
// OSMesa, loaded on first use (tptdg/shared_library.hpp): libOSMesa and the LLVM it pulls in cost
// ~50 MB of memory in every process that links them, and only the 3-D views need them.

#include <GL/osmesa.h>

namespace tptdg::render::detail {

struct OsMesaApi {
  decltype(&OSMesaCreateContextAttribs) create_context_attribs = nullptr;
  decltype(&OSMesaDestroyContext) destroy_context = nullptr;
  decltype(&OSMesaMakeCurrent) make_current = nullptr;
  decltype(&OSMesaGetProcAddress) get_proc_address = nullptr;
};

/// The OSMesa entry points, loaded once (thread-safe); throws tptdg::Error if the library or a
/// symbol is missing, saying which package provides it.
const OsMesaApi& osmesa();

}  // namespace tptdg::render::detail
