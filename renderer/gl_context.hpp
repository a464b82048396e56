#pragma once
/// \file
/// Private: an OSMesa core-profile context and the process-wide lock that serialises all GL work.

#include <mutex>
#include <string>
#include <vector>

namespace tptdg::render::detail {

/// The one lock every OpenGL call in the process is made under. GlCanvas holds it for a whole
/// render, so canvases may be used from any thread, one render at a time.
std::mutex& gl_mutex();

/// An OSMesa OpenGL >= 3.3 core-profile context. It renders into framebuffer objects only; OSMesa
/// still needs a bound client buffer, so a 1x1 dummy is bound. Caller holds gl_mutex() for every
/// member call, the constructor and the destructor.
class GlContext {
 public:
  /// Creates the context; throws tptdg::Error if OSMesa cannot create one or its version is < 3.3.
  GlContext();
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  /// Makes the context current in the calling thread; throws tptdg::Error on failure.
  void make_current();
  /// Detaches whatever context is current in the calling thread.
  static void release();

  /// GL_RENDERER, GL_VERSION as reported by the driver (read at construction).
  const std::string& renderer() const { return renderer_; }
  const std::string& version() const { return version_; }
  /// GL_MAX_SAMPLES and GL_MAX_RENDERBUFFER_SIZE.
  int max_samples() const { return max_samples_; }
  int max_renderbuffer_size() const { return max_renderbuffer_size_; }

 private:
  void* context_ = nullptr;  // OSMesaContext; void* keeps <GL/osmesa.h> out of this header
  std::vector<unsigned char> dummy_buffer_;
  std::string renderer_;
  std::string version_;
  int max_samples_ = 0;
  int max_renderbuffer_size_ = 0;
};

/// The llvmpipe rasteriser thread count this process uses (LP_NUM_THREADS; see gl_canvas.hpp).
int gl_rasterizer_threads();

}  // namespace tptdg::render::detail
