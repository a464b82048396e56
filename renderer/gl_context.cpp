#include "gl_context.hpp"

#include <algorithm>
#include <cstdlib>
#include <string>
#include <thread>

#include "gl_functions.hpp"
#include "osmesa_library.hpp"
#include "tptdg/error.hpp"

namespace tptdg::render::detail {
namespace {

constexpr int k_min_major = 3;
constexpr int k_min_minor = 3;
// Rasteriser threads when LP_NUM_THREADS is unset; see gl_canvas.hpp ("Determinism").
constexpr int k_default_threads = 2;

int threads_from_environment() {
  const char* value = std::getenv("LP_NUM_THREADS");
  if (value == nullptr) return -1;
  char* end = nullptr;
  const long n = std::strtol(value, &end, 10);
  return (end != value && *end == '\0' && n >= 0 && n <= 1024) ? static_cast<int>(n) : -1;
}

// llvmpipe reads LP_NUM_THREADS once, when OSMesa makes its screen (the first context of the
// process); fixing it here, before that, keeps the count the same run after run.
void fix_rasterizer_threads() {
  if (std::getenv("LP_NUM_THREADS") == nullptr) {
    setenv("LP_NUM_THREADS", std::to_string(k_default_threads).c_str(), 0);
  }
}

OSMesaContext as_osmesa(void* p) { return static_cast<OSMesaContext>(p); }

}  // namespace

std::mutex& gl_mutex() {
  static std::mutex mutex;
  return mutex;
}

int gl_rasterizer_threads() {
  const int n = threads_from_environment();
  return n >= 0 ? n : k_default_threads;
}

GlContext::GlContext() : dummy_buffer_(4, 0) {
  fix_rasterizer_threads();
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            0,
                            OSMESA_STENCIL_BITS,
                            0,
                            OSMESA_ACCUM_BITS,
                            0,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            k_min_major,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            k_min_minor,
                            0};
  context_ = osmesa().create_context_attribs(attributes, nullptr);
  if (context_ == nullptr) {
    throw Error(
        "gl canvas: OSMesa cannot create an OpenGL 3.3 core-profile context; install Mesa's "
        "OSMesa with llvmpipe (libosmesa6 from Debian 12) and do not set GALLIUM_DRIVER to "
        "softpipe");
  }
  try {
    make_current();
    const GlFunctions& gl = gl_functions();
    GLint major = 0;
    GLint minor = 0;
    gl.GetIntegerv(GL_MAJOR_VERSION, &major);
    gl.GetIntegerv(GL_MINOR_VERSION, &minor);
    const auto* version = reinterpret_cast<const char*>(gl.GetString(GL_VERSION));
    const auto* renderer = reinterpret_cast<const char*>(gl.GetString(GL_RENDERER));
    version_ = version != nullptr ? version : "unknown";
    renderer_ = renderer != nullptr ? renderer : "unknown";
    if (major < k_min_major || (major == k_min_major && minor < k_min_minor)) {
      throw Error("gl canvas: OSMesa gives OpenGL " + version_ +
                  " but 3.3 core is needed; install Mesa 17 or newer with llvmpipe");
    }
    gl.GetIntegerv(GL_MAX_SAMPLES, &max_samples_);
    gl.GetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_renderbuffer_size_);
    release();
  } catch (...) {
    release();
    osmesa().destroy_context(as_osmesa(context_));
    throw;
  }
}

GlContext::~GlContext() {
  if (context_ != nullptr) osmesa().destroy_context(as_osmesa(context_));
}

void GlContext::make_current() {
  if (osmesa().make_current(as_osmesa(context_), dummy_buffer_.data(), GL_UNSIGNED_BYTE, 1, 1) !=
      GL_TRUE) {
    throw Error("gl canvas: OSMesaMakeCurrent failed; the OSMesa context is unusable (out of memory?)");
  }
}

void GlContext::release() { osmesa().make_current(nullptr, nullptr, 0, 0, 0); }

}  // namespace tptdg::render::detail
