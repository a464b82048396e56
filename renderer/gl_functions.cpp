#include "gl_functions.hpp"

#include <string>

#include "osmesa_library.hpp"
#include "tptdg/error.hpp"

namespace tptdg::render::detail {
namespace {

GlFunctions load_functions() {
  GlFunctions f;
#define TPTDG_GL_LOAD(type, name)                                                               \
  f.name = reinterpret_cast<type>(osmesa().get_proc_address("gl" #name));                         \
  if (f.name == nullptr) {                                                                      \
    throw Error(std::string("gl canvas: OpenGL entry point gl" #name                            \
                            " is missing; install Mesa's OSMesa 22 or newer (libosmesa6-dev)")); \
  }
  TPTDG_GL_FUNCTIONS(TPTDG_GL_LOAD)
#undef TPTDG_GL_LOAD
  return f;
}

}  // namespace

const GlFunctions& gl_functions() {
  // Caller holds gl_mutex(), so a plain function-local static (itself thread-safe) is enough.
  static const GlFunctions functions = load_functions();
  return functions;
}

}  // namespace tptdg::render::detail
