#include "osmesa_library.hpp"

#include <dlfcn.h>

#include <string>

#include "tptdg/error.hpp"

namespace tptdg::render::detail {
namespace {

OsMesaApi load() {
  // The soname Debian 12's libosmesa6 installs; RTLD_LOCAL keeps LLVM's symbols to itself.
  void* library = dlopen("libOSMesa.so.8", RTLD_NOW | RTLD_LOCAL);
  if (library == nullptr) {
    throw Error(std::string("gl canvas: cannot load OSMesa (") + dlerror() +
                "); install Debian's libosmesa6 (scripts/install-deps.sh)");
  }
  const auto symbol = [&](const char* name) {
    void* p = dlsym(library, name);
    if (p == nullptr) throw Error(std::string("gl canvas: OSMesa has no ") + name + "; install Mesa 22 (libosmesa6)");
    return p;
  };
  OsMesaApi api;
  api.create_context_attribs = reinterpret_cast<decltype(api.create_context_attribs)>(symbol("OSMesaCreateContextAttribs"));
  api.destroy_context = reinterpret_cast<decltype(api.destroy_context)>(symbol("OSMesaDestroyContext"));
  api.make_current = reinterpret_cast<decltype(api.make_current)>(symbol("OSMesaMakeCurrent"));
  api.get_proc_address = reinterpret_cast<decltype(api.get_proc_address)>(symbol("OSMesaGetProcAddress"));
  return api;  // the library stays loaded for the life of the process
}

}  // namespace

const OsMesaApi& osmesa() {
  static const OsMesaApi api = load();
  return api;
}

}  // namespace tptdg::render::detail
