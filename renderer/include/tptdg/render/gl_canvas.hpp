#pragma once
/// \file
/// The headless 3-D canvas: renders a GlScene through a GlView with OpenGL 3.3 core on OSMesa
/// (Mesa's llvmpipe software rasteriser, no display) into an Image, multisample anti-aliased.
///
/// Thread safety: every OpenGL call in the process is made under one process-wide lock, and a
/// canvas makes its context current only for the duration of a render (then detaches it), so any
/// thread may use any canvas and concurrent renders, on one canvas or on several, are safe: they
/// run one after another (destroying or moving a canvas while another thread renders with it is a
/// data race, as for any object). make_view() and GlView::project() are pure and thread safe.
/// llvmpipe itself rasterises with several threads.
///
/// Determinism: the same scene, view and options give byte-identical pixels run after run on one
/// machine (tested). llvmpipe's rasteriser thread count is read once per process from
/// LP_NUM_THREADS; when the first canvas makes its context and LP_NUM_THREADS is unset, it is set
/// to 2, so the count never depends on the machine's core count. (With Mesa 22.3 the pixels were
/// also the same for 1, 2 and 3 threads; the fixed count guards against drivers where they are
/// not.) Setting the environment is not thread safe: make the first context (a render or info())
/// before starting threads that read the environment, or set LP_NUM_THREADS yourself at start-up.
/// Mesa keeps compiled shaders in ~/.cache/mesa_shader_cache; that changes speed, not pixels.
/// Across machines (other CPUs, Mesa or LLVM versions) pixels may differ slightly: compare with a
/// tolerance there.

#include <memory>
#include <string>

#include "tptdg/render/gl_camera.hpp"
#include "tptdg/render/gl_scene.hpp"
#include "tptdg/render/image.hpp"

namespace tptdg::render {

/// Quality settings of a canvas.
struct GlCanvasOptions {
  /// MSAA samples per pixel: 0 or 1 (none), 2 or 4 (llvmpipe's maximum; larger values are
  /// clamped to what the driver supports).
  int samples = 4;
  /// Render at this many times the size in each direction and average down (1 to 4): 2 with 4x
  /// MSAA gives 16 samples per pixel for thin lines, at about 4x the time.
  int supersample = 1;
  /// Largest multisampled framebuffer allowed, bytes (colour + depth, all samples); bigger
  /// renders throw instead of exhausting memory.
  double max_framebuffer_bytes = 2.0e9;
};

/// What the driver reported when the context was made.
struct GlInfo {
  std::string renderer;
  std::string version;
  int max_samples = 0;
  int max_size = 0;
  /// llvmpipe rasteriser threads in use (LP_NUM_THREADS).
  int threads = 0;
};

/// A reusable OSMesa rendering context with its shaders and framebuffers. The context is made on
/// the first render (or info()) and kept; reuse one canvas for many frames. Movable, not copyable.
class GlCanvas {
 public:
  /// Stores the options; throws tptdg::Error if they are out of range. Makes no context yet.
  explicit GlCanvas(GlCanvasOptions options = {});
  ~GlCanvas();
  GlCanvas(GlCanvas&&) noexcept;
  GlCanvas& operator=(GlCanvas&&) noexcept;
  GlCanvas(const GlCanvas&) = delete;
  GlCanvas& operator=(const GlCanvas&) = delete;

  /// Renders `scene` as framed by `view` into a view.width() x view.height() image (ARGB32
  /// premultiplied, top-down). Throws tptdg::Error for an invalid scene (validate_scene), a size
  /// over the limits, or when no OpenGL 3.3 core context can be made.
  Image render(const GlScene& scene, const GlView& view);

  /// Driver facts; makes the context if there is none yet (throws like render()).
  GlInfo info();

  const GlCanvasOptions& options() const { return options_; }

 private:
  struct Impl;
  GlCanvasOptions options_;
  std::unique_ptr<Impl> impl_;
};

/// One-shot convenience: frames `scene` with `camera` and renders it with a temporary canvas.
/// For several images, keep a GlCanvas (context and shader set-up cost tens of ms).
Image render_gl(const GlScene& scene, const GlCamera& camera, int width, int height,
                const GlCanvasOptions& options = {});

}  // namespace tptdg::render
