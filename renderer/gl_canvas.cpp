#include "tptdg/render/gl_canvas.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <numbers>
#include <string>
#include <vector>

#include "gl_context.hpp"
#include "gl_functions.hpp"
#include "gl_shaders.hpp"
#include "tptdg/error.hpp"
#include "tptdg/render/gl_mesh.hpp"

namespace tptdg::render {
namespace {

using detail::GlFunctions;

// Segments of the disc marker polygon: the chord error of a 20 px disc is 0.05 px.
constexpr int k_disc_segments = 32;
// Polygon offset (units) that pushes surfaces behind lines lying on them, on top of the
// slope-dependent factor set from the widest depth-tested line.
constexpr float k_offset_units = 2.0f;
constexpr float k_offset_factor_max = 16.0f;

struct MeshVertex {
  float position[3];
  float normal[3];
  float color[4];
  float value;  // GlMesh::values mapped so the colour map's stops span [0, 1]
};

struct LineVertex {
  float prev[3];
  float cur[3];
  float next[3];
  float side;
};

// When a mesh is drawn: the backdrop first, then opaque meshes, then translucent ones (see
// GlCanvas::render).
enum class DrawGroup { backdrop, opaque, translucent };

// Translucent: some colour's alpha below 1, not colour-mapped.
bool is_translucent(const GlMesh& mesh) {
  if (!mesh.values.empty()) return false;
  if (mesh.colors.empty()) return mesh.color.a < 1.0f;
  return std::any_of(mesh.colors.begin(), mesh.colors.end(), [](const GlColor& c) { return c.a < 1.0f; });
}

struct MeshDraw {
  std::size_t first = 0;  // into the index buffer
  std::size_t count = 0;
  bool lit = true;
  DrawGroup group = DrawGroup::opaque;
  GlMaterial material;
  int map_count = 0;  // colour-map stops, 0: vertex colours
  float map_value[k_max_color_stops] = {};
  float map_color[4 * k_max_color_stops] = {};
};

// Maps values so the colour map's first and last stops land on 0 and 1: floats then resolve
// stops finely even for values with a large offset (1e6 + small variations).
struct ValueMap {
  double offset = 0.0;
  double scale = 1.0;
  float operator()(double v) const { return static_cast<float>((v - offset) * scale); }
};

ValueMap value_map(const std::vector<GlColorStop>& stops) {
  ValueMap m;
  if (stops.empty()) return m;
  m.offset = stops.front().value;
  const double span = stops.back().value - stops.front().value;
  m.scale = span > 0.0 ? 1.0 / span : 1.0;
  return m;
}

struct LineDraw {
  std::size_t first = 0;
  std::size_t count = 0;
  const GlPolyline* line = nullptr;
};

struct MarkerDraw {
  std::size_t first_instance = 0;
  std::size_t count = 0;
  const GlMarkers* markers = nullptr;
};

float clamp01(float v) { return std::clamp(v, 0.0f, 1.0f); }

GlColor clamped(const GlColor& c) { return {clamp01(c.r), clamp01(c.g), clamp01(c.b), clamp01(c.a)}; }

void premultiplied(const GlColor& straight, float out[4]) {
  const GlColor c = clamped(straight);
  out[0] = c.r * c.a;
  out[1] = c.g * c.a;
  out[2] = c.b * c.a;
  out[3] = c.a;
}

void put(float out[3], const Vec3& v) {
  out[0] = static_cast<float>(v.x());
  out[1] = static_cast<float>(v.y());
  out[2] = static_cast<float>(v.z());
}

Vec3 to_model(const GlView& view, const Vec3& world) {
  return view.scale().cwiseProduct(world - view.centre());
}

// Splits a polyline at non-finite points, drops consecutive duplicates, and appends each piece's
// strip (two vertices a point, sides -1 and +1) to the buffers.
void append_line(const GlView& view, const GlPolyline& line, std::vector<LineVertex>& vertices,
                 std::vector<std::uint32_t>& indices) {
  std::vector<std::vector<Vec3>> pieces(1);
  bool broken = false;
  for (const Vec3& p : line.points) {
    if (!p.allFinite()) {
      broken = true;
      if (!pieces.back().empty()) pieces.emplace_back();
      continue;
    }
    const Vec3 m = to_model(view, p);
    if (pieces.back().empty() || pieces.back().back() != m) pieces.back().push_back(m);
  }
  for (auto& piece : pieces) {
    bool closed = line.closed && !broken;
    if (closed && piece.size() > 1 && piece.front() == piece.back()) piece.pop_back();
    if (piece.size() < 2) continue;
    if (piece.size() < 3) closed = false;
    const std::size_t n = piece.size();
    const std::size_t points = closed ? n + 1 : n;  // a closed strip repeats its first point
    const auto base = static_cast<std::uint32_t>(vertices.size());
    for (std::size_t k = 0; k < points; ++k) {
      const std::size_t i = k % n;
      const Vec3& cur = piece[i];
      const Vec3& prev = closed ? piece[(i + n - 1) % n] : piece[i == 0 ? 0 : i - 1];
      const Vec3& next = closed ? piece[(i + 1) % n] : piece[i + 1 == n ? i : i + 1];
      for (const float side : {-1.0f, 1.0f}) {
        LineVertex v{};
        put(v.prev, prev);
        put(v.cur, cur);
        put(v.next, next);
        v.side = side;
        vertices.push_back(v);
      }
    }
    for (std::uint32_t k = 0; k + 1 < points; ++k) {
      const std::uint32_t a = base + 2 * k;
      indices.insert(indices.end(), {a, a + 1, a + 2, a + 1, a + 3, a + 2});
    }
  }
}

Eigen::Matrix4f to_float(const Eigen::Matrix4d& m) { return m.cast<float>(); }

}  // namespace

struct GlCanvas::Impl {
  std::unique_ptr<detail::GlContext> context;
  detail::MeshProgram mesh_program;
  detail::LineProgram line_program;
  detail::MarkerProgram marker_program;
  GLuint mesh_vao = 0, mesh_vbo = 0, mesh_ibo = 0;
  GLuint line_vao = 0, line_vbo = 0, line_ibo = 0;
  GLuint disc_vao = 0, disc_vbo = 0, disc_ibo = 0;
  GLuint square_vao = 0, square_vbo = 0, square_ibo = 0;
  GLuint instance_vbo = 0;
  GLsizei disc_index_count = 0;
  // Framebuffers for the current size: multisampled (drawn into) and single-sample (read back).
  int fb_width = 0, fb_height = 0, fb_samples = -1;
  GLuint msaa_fbo = 0, msaa_color = 0, msaa_depth = 0;
  GLuint resolve_fbo = 0, resolve_color = 0, resolve_depth = 0;
  GlInfo info;

  // Caller holds gl_mutex(). Leaves the context current.
  void ensure_context() {
    if (context) {
      context->make_current();
      return;
    }
    auto made = std::make_unique<detail::GlContext>();
    made->make_current();
    try {
      const GlFunctions& gl = detail::gl_functions();
      mesh_program = detail::make_mesh_program(gl);
      line_program = detail::make_line_program(gl);
      marker_program = detail::make_marker_program(gl);
      make_buffers(gl);
    } catch (...) {
      detail::GlContext::release();
      throw;
    }
    info.renderer = made->renderer();
    info.version = made->version();
    info.max_samples = made->max_samples();
    info.max_size = made->max_renderbuffer_size();
    info.threads = detail::gl_rasterizer_threads();
    context = std::move(made);
  }

  void make_buffers(const GlFunctions& gl) {
    GLuint buffers[9];
    gl.GenBuffers(9, buffers);
    mesh_vbo = buffers[0];
    mesh_ibo = buffers[1];
    line_vbo = buffers[2];
    line_ibo = buffers[3];
    disc_vbo = buffers[4];
    disc_ibo = buffers[5];
    square_vbo = buffers[6];
    square_ibo = buffers[7];
    instance_vbo = buffers[8];
    GLuint arrays[4];
    gl.GenVertexArrays(4, arrays);
    mesh_vao = arrays[0];
    line_vao = arrays[1];
    disc_vao = arrays[2];
    square_vao = arrays[3];

    gl.BindVertexArray(mesh_vao);
    gl.BindBuffer(GL_ARRAY_BUFFER, mesh_vbo);
    gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, mesh_ibo);
    const auto mesh_stride = static_cast<GLsizei>(sizeof(MeshVertex));
    gl.EnableVertexAttribArray(detail::k_mesh_position);
    gl.VertexAttribPointer(detail::k_mesh_position, 3, GL_FLOAT, GL_FALSE, mesh_stride,
                           reinterpret_cast<void*>(offsetof(MeshVertex, position)));
    gl.EnableVertexAttribArray(detail::k_mesh_normal);
    gl.VertexAttribPointer(detail::k_mesh_normal, 3, GL_FLOAT, GL_FALSE, mesh_stride,
                           reinterpret_cast<void*>(offsetof(MeshVertex, normal)));
    gl.EnableVertexAttribArray(detail::k_mesh_color);
    gl.VertexAttribPointer(detail::k_mesh_color, 4, GL_FLOAT, GL_FALSE, mesh_stride,
                           reinterpret_cast<void*>(offsetof(MeshVertex, color)));
    gl.EnableVertexAttribArray(detail::k_mesh_value);
    gl.VertexAttribPointer(detail::k_mesh_value, 1, GL_FLOAT, GL_FALSE, mesh_stride,
                           reinterpret_cast<void*>(offsetof(MeshVertex, value)));

    gl.BindVertexArray(line_vao);
    gl.BindBuffer(GL_ARRAY_BUFFER, line_vbo);
    gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, line_ibo);
    const auto line_stride = static_cast<GLsizei>(sizeof(LineVertex));
    gl.EnableVertexAttribArray(detail::k_line_prev);
    gl.VertexAttribPointer(detail::k_line_prev, 3, GL_FLOAT, GL_FALSE, line_stride,
                           reinterpret_cast<void*>(offsetof(LineVertex, prev)));
    gl.EnableVertexAttribArray(detail::k_line_cur);
    gl.VertexAttribPointer(detail::k_line_cur, 3, GL_FLOAT, GL_FALSE, line_stride,
                           reinterpret_cast<void*>(offsetof(LineVertex, cur)));
    gl.EnableVertexAttribArray(detail::k_line_next);
    gl.VertexAttribPointer(detail::k_line_next, 3, GL_FLOAT, GL_FALSE, line_stride,
                           reinterpret_cast<void*>(offsetof(LineVertex, next)));
    gl.EnableVertexAttribArray(detail::k_line_side);
    gl.VertexAttribPointer(detail::k_line_side, 1, GL_FLOAT, GL_FALSE, line_stride,
                           reinterpret_cast<void*>(offsetof(LineVertex, side)));

    // Marker templates: corners in units of the marker size (disc diameter, square side).
    std::vector<float> disc{0.0f, 0.0f};
    std::vector<std::uint32_t> disc_indices;
    for (int k = 0; k < k_disc_segments; ++k) {
      const double a = 2.0 * std::numbers::pi * k / k_disc_segments;
      disc.push_back(static_cast<float>(0.5 * std::cos(a)));
      disc.push_back(static_cast<float>(0.5 * std::sin(a)));
      const auto i = static_cast<std::uint32_t>(k + 1);
      disc_indices.insert(disc_indices.end(),
                          {0u, i, static_cast<std::uint32_t>(k + 1 == k_disc_segments ? 1 : k + 2)});
    }
    disc_index_count = static_cast<GLsizei>(disc_indices.size());
    const float square[] = {-0.5f, -0.5f, 0.5f, -0.5f, 0.5f, 0.5f, -0.5f, 0.5f};
    const std::uint32_t square_indices[] = {0, 1, 2, 0, 2, 3};
    auto setup_marker = [&](GLuint vao, GLuint vbo, GLuint ibo, const void* corners,
                            std::size_t corner_bytes, const void* idx, std::size_t idx_bytes) {
      gl.BindVertexArray(vao);
      gl.BindBuffer(GL_ARRAY_BUFFER, vbo);
      gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(corner_bytes), corners,
                    GL_STATIC_DRAW);
      gl.EnableVertexAttribArray(detail::k_marker_corner);
      gl.VertexAttribPointer(detail::k_marker_corner, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
      gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo);
      gl.BufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(idx_bytes), idx,
                    GL_STATIC_DRAW);
      gl.EnableVertexAttribArray(detail::k_marker_centre);
      gl.VertexAttribDivisor(detail::k_marker_centre, 1);
    };
    setup_marker(disc_vao, disc_vbo, disc_ibo, disc.data(), disc.size() * sizeof(float),
                 disc_indices.data(), disc_indices.size() * sizeof(std::uint32_t));
    setup_marker(square_vao, square_vbo, square_ibo, square, sizeof(square), square_indices,
                 sizeof(square_indices));
    gl.BindVertexArray(0);
  }

  void delete_framebuffers(const GlFunctions& gl) {
    const GLuint fbos[] = {msaa_fbo, resolve_fbo};
    const GLuint rbs[] = {msaa_color, msaa_depth, resolve_color, resolve_depth};
    gl.DeleteFramebuffers(2, fbos);
    gl.DeleteRenderbuffers(4, rbs);
    msaa_fbo = msaa_color = msaa_depth = resolve_fbo = resolve_color = resolve_depth = 0;
    fb_width = fb_height = 0;
    fb_samples = -1;
  }

  // Framebuffers of width x height with `samples` (0: none); reused while the size stays.
  void ensure_framebuffers(const GlFunctions& gl, int width, int height, int samples) {
    if (width == fb_width && height == fb_height && samples == fb_samples) return;
    delete_framebuffers(gl);
    auto check = [&](const char* which) {
      const GLenum status = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
      if (status != GL_FRAMEBUFFER_COMPLETE) {
        char code[16];
        std::snprintf(code, sizeof code, "0x%04X", status);
        throw Error(std::string("gl canvas: the ") + which + " framebuffer of " +
                    std::to_string(width) + "x" + std::to_string(height) + " px is incomplete (" +
                    code + "); use a smaller size or fewer samples");
      }
    };
    gl.GenFramebuffers(1, &resolve_fbo);
    gl.BindFramebuffer(GL_FRAMEBUFFER, resolve_fbo);
    gl.GenRenderbuffers(1, &resolve_color);
    gl.BindRenderbuffer(GL_RENDERBUFFER, resolve_color);
    gl.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                               resolve_color);
    if (samples == 0) {
      gl.GenRenderbuffers(1, &resolve_depth);
      gl.BindRenderbuffer(GL_RENDERBUFFER, resolve_depth);
      gl.RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
      gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                                 resolve_depth);
    }
    check("single-sample");
    if (samples > 0) {
      gl.GenFramebuffers(1, &msaa_fbo);
      gl.BindFramebuffer(GL_FRAMEBUFFER, msaa_fbo);
      gl.GenRenderbuffers(1, &msaa_color);
      gl.BindRenderbuffer(GL_RENDERBUFFER, msaa_color);
      gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
      gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                                 msaa_color);
      gl.GenRenderbuffers(1, &msaa_depth);
      gl.BindRenderbuffer(GL_RENDERBUFFER, msaa_depth);
      gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width,
                                        height);
      gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                                 msaa_depth);
      check("multisampled");
    }
    fb_width = width;
    fb_height = height;
    fb_samples = samples;
  }
};

namespace {

// Detaches the context from this thread when a render ends, normally or by an exception, so the
// next render may come from any thread.
struct ReleaseOnExit {
  ~ReleaseOnExit() { detail::GlContext::release(); }
};

void check_gl_errors(const GlFunctions& gl, const char* where) {
  const GLenum error = gl.GetError();
  if (error == GL_NO_ERROR) return;
  while (gl.GetError() != GL_NO_ERROR) {
  }
  char code[16];
  std::snprintf(code, sizeof code, "0x%04X", error);
  throw Error(std::string("gl canvas: OpenGL error ") + code + " while " + where +
              (error == GL_OUT_OF_MEMORY ? "; out of memory: render a smaller image"
                                         : "; this is a bug in tptdg, please report it"));
}

}  // namespace

GlCanvas::GlCanvas(GlCanvasOptions options) : options_(options), impl_(std::make_unique<Impl>()) {
  if (!(options_.samples >= 0 && options_.samples <= 64)) {
    throw Error("gl canvas: samples = " + std::to_string(options_.samples) +
                " is out of range; use 0 (no MSAA), 2 or 4");
  }
  if (!(options_.supersample >= 1 && options_.supersample <= 4)) {
    throw Error("gl canvas: supersample = " + std::to_string(options_.supersample) +
                " is out of range; use 1 to 4");
  }
  if (!(std::isfinite(options_.max_framebuffer_bytes) && options_.max_framebuffer_bytes > 0.0)) {
    throw Error("gl canvas: max_framebuffer_bytes must be > 0");
  }
}

GlCanvas::~GlCanvas() {
  if (impl_ && impl_->context) {
    // Destroying the context frees every object it owns; it is current nowhere (renders detach).
    std::lock_guard<std::mutex> lock(detail::gl_mutex());
    impl_.reset();
  }
}

GlCanvas::GlCanvas(GlCanvas&&) noexcept = default;
GlCanvas& GlCanvas::operator=(GlCanvas&& other) noexcept {
  if (this != &other) {
    if (impl_ && impl_->context) {
      std::lock_guard<std::mutex> lock(detail::gl_mutex());
      impl_.reset();
    }
    options_ = other.options_;
    impl_ = std::move(other.impl_);
  }
  return *this;
}

GlInfo GlCanvas::info() {
  if (!impl_) throw Error("gl canvas: used after being moved from; use the moved-to canvas");
  std::lock_guard<std::mutex> lock(detail::gl_mutex());
  ReleaseOnExit release;
  impl_->ensure_context();
  return impl_->info;
}

Image GlCanvas::render(const GlScene& scene, const GlView& view) {
  if (!impl_) throw Error("gl canvas: used after being moved from; use the moved-to canvas");
  validate_scene(scene);
  const int width = view.width();
  const int height = view.height();
  check_image_size(width, height, "gl canvas");
  const int ss = options_.supersample;
  const int fw = width * ss;
  const int fh = height * ss;

  // CPU side first, outside the lock: vertex data in model coordinates (see GlView::scale).
  std::vector<MeshVertex> mesh_vertices;
  std::vector<std::uint32_t> mesh_indices;
  std::vector<MeshDraw> mesh_draws;
  for (const GlMesh& mesh : scene.meshes) {
    const auto base = static_cast<std::uint32_t>(mesh_vertices.size());
    std::vector<Vec3> normals;
    if (mesh.lit) {
      if (mesh.normals.empty()) {
        normals = compute_normals(mesh, view.scale());
      } else {
        // Normals transform with the inverse scale (the inverse transpose of a diagonal).
        normals.reserve(mesh.normals.size());
        const Vec3 inv = view.scale().cwiseInverse();
        for (const Vec3& n : mesh.normals) {
          const Vec3 m = inv.cwiseProduct(n);
          normals.push_back(m.norm() > 0.0 ? Vec3(m.normalized()) : Vec3::UnitZ());
        }
      }
    }
    const bool mapped = !mesh.values.empty();
    const ValueMap map = value_map(mesh.colormap);
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
      MeshVertex v{};
      v.value = mapped ? map(mesh.values[i]) : 0.0f;
      put(v.position, to_model(view, mesh.positions[i]));
      put(v.normal, mesh.lit ? normals[i] : Vec3::UnitZ());
      const GlColor c = clamped(mesh.colors.empty() ? mesh.color : mesh.colors[i]);
      v.color[0] = c.r;  // straight alpha: the shader lights, then premultiplies
      v.color[1] = c.g;
      v.color[2] = c.b;
      v.color[3] = c.a;
      mesh_vertices.push_back(v);
    }
    MeshDraw draw;
    draw.first = mesh_indices.size();
    draw.count = mesh.triangles.size();
    draw.lit = mesh.lit;
    draw.group = mesh.backdrop ? DrawGroup::backdrop : is_translucent(mesh) ? DrawGroup::translucent : DrawGroup::opaque;
    draw.material = mesh.material;
    if (mapped) {
      draw.map_count = static_cast<int>(mesh.colormap.size());
      for (int k = 0; k < draw.map_count; ++k) {
        const GlColorStop& stop = mesh.colormap[static_cast<std::size_t>(k)];
        draw.map_value[k] = map(stop.value);
        const GlColor c = clamped(stop.color);
        draw.map_color[4 * k + 0] = c.r;
        draw.map_color[4 * k + 1] = c.g;
        draw.map_color[4 * k + 2] = c.b;
        draw.map_color[4 * k + 3] = c.a;
      }
    }
    for (const std::uint32_t t : mesh.triangles) mesh_indices.push_back(base + t);
    mesh_draws.push_back(draw);
  }

  std::vector<LineVertex> line_vertices;
  std::vector<std::uint32_t> line_indices;
  std::vector<LineDraw> line_draws;
  double offset_half_width = 0.0;  // the widest depth-tested line or marker, framebuffer pixels
  for (const GlPolyline& line : scene.lines) {
    LineDraw draw;
    draw.first = line_indices.size();
    append_line(view, line, line_vertices, line_indices);
    draw.count = line_indices.size() - draw.first;
    draw.line = &line;
    if (draw.count > 0) line_draws.push_back(draw);
    if (line.depth == GlDepth::tested) offset_half_width = std::max(offset_half_width, 0.5 * line.width_px * ss);
  }
  std::vector<float> instances;
  std::vector<MarkerDraw> marker_draws;
  for (const GlMarkers& markers : scene.markers) {
    MarkerDraw draw;
    draw.first_instance = instances.size() / 3;
    for (const Vec3& p : markers.points) {
      const Vec3 m = to_model(view, p);
      instances.insert(instances.end(), {static_cast<float>(m.x()), static_cast<float>(m.y()),
                                         static_cast<float>(m.z())});
    }
    draw.count = markers.points.size();
    draw.markers = &markers;
    if (draw.count > 0) marker_draws.push_back(draw);
    if (markers.depth == GlDepth::tested) {
      offset_half_width = std::max(offset_half_width, 0.5 * (markers.size_px + markers.edge_width_px) * ss);
    }
  }

  std::lock_guard<std::mutex> lock(detail::gl_mutex());
  ReleaseOnExit release;
  Impl& im = *impl_;
  im.ensure_context();
  const GlFunctions& gl = detail::gl_functions();
  if (fw > im.info.max_size || fh > im.info.max_size) {
    throw Error("gl canvas: " + std::to_string(width) + "x" + std::to_string(height) +
                " px at supersample " + std::to_string(ss) + " needs a " + std::to_string(fw) +
                "x" + std::to_string(fh) + " px framebuffer but the driver allows " +
                std::to_string(im.info.max_size) + " px per side; lower the size or supersample");
  }
  const int samples = options_.samples <= 1 ? 0 : std::min(options_.samples, im.info.max_samples);
  const double bytes = static_cast<double>(fw) * fh * (8.0 * std::max(samples, 1) + 4.0);
  if (bytes > options_.max_framebuffer_bytes) {
    throw Error("gl canvas: " + std::to_string(width) + "x" + std::to_string(height) + " px with " +
                std::to_string(samples) + " samples and supersample " + std::to_string(ss) +
                " needs " + std::to_string(static_cast<long long>(bytes / 1e6)) +
                " MB of framebuffer, over max_framebuffer_bytes (" +
                std::to_string(static_cast<long long>(options_.max_framebuffer_bytes / 1e6)) +
                " MB); lower the size, samples or supersample");
  }
  im.ensure_framebuffers(gl, fw, fh, samples);
  check_gl_errors(gl, "making framebuffers");

  gl.BindFramebuffer(GL_FRAMEBUFFER, samples > 0 ? im.msaa_fbo : im.resolve_fbo);
  gl.Viewport(0, 0, fw, fh);
  float background[4];
  premultiplied(scene.background, background);
  gl.ClearColor(background[0], background[1], background[2], background[3]);
  gl.ClearDepth(1.0);
  gl.DepthMask(GL_TRUE);
  gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_LEQUAL);
  gl.Enable(GL_BLEND);
  gl.BlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  gl.Disable(GL_CULL_FACE);

  const Eigen::Matrix4f view_matrix = to_float(view.view_matrix());
  const Eigen::Matrix4f projection = to_float(view.projection_matrix());
  const Eigen::Matrix4f mvp = to_float(view.projection_matrix() * view.view_matrix());

  // Meshes: uploaded once, drawn in two groups (backdrop, then depth-tested).
  if (!mesh_draws.empty()) {
    gl.BindVertexArray(im.mesh_vao);
    gl.BindBuffer(GL_ARRAY_BUFFER, im.mesh_vbo);
    gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh_vertices.size() * sizeof(MeshVertex)),
                  mesh_vertices.data(), GL_STREAM_DRAW);
    gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, im.mesh_ibo);
    gl.BufferData(GL_ELEMENT_ARRAY_BUFFER,
                  static_cast<GLsizeiptr>(mesh_indices.size() * sizeof(std::uint32_t)),
                  mesh_indices.data(), GL_STREAM_DRAW);
  }
  auto meshes_pass = [&](DrawGroup group) {
    if (mesh_draws.empty()) return;
    gl.UseProgram(im.mesh_program.id);
    gl.UniformMatrix4fv(im.mesh_program.view, 1, GL_FALSE, view_matrix.data());
    gl.UniformMatrix4fv(im.mesh_program.projection, 1, GL_FALSE, projection.data());
    const Vec3 light = scene.light.normalized();
    gl.Uniform3f(im.mesh_program.light, static_cast<float>(light.x()),
                 static_cast<float>(light.y()), static_cast<float>(light.z()));
    gl.Uniform1i(im.mesh_program.ortho, view.orthographic() ? 1 : 0);
    gl.BindVertexArray(im.mesh_vao);
    for (const MeshDraw& draw : mesh_draws) {
      if (draw.group != group) continue;
      gl.Uniform1i(im.mesh_program.lit, draw.lit ? 1 : 0);
      gl.Uniform4f(im.mesh_program.material, draw.material.ambient, draw.material.diffuse,
                   draw.material.specular, draw.material.shininess);
      gl.Uniform1i(im.mesh_program.map_count, draw.map_count);
      if (draw.map_count > 0) {
        gl.Uniform1fv(im.mesh_program.map_value, draw.map_count, draw.map_value);
        gl.Uniform4fv(im.mesh_program.map_color, draw.map_count, draw.map_color);
      }
      gl.DrawElements(GL_TRIANGLES, static_cast<GLsizei>(draw.count), GL_UNSIGNED_INT,
                      reinterpret_cast<void*>(draw.first * sizeof(std::uint32_t)));
    }
  };

  if (!line_draws.empty()) {
    gl.BindVertexArray(im.line_vao);
    gl.BindBuffer(GL_ARRAY_BUFFER, im.line_vbo);
    gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(line_vertices.size() * sizeof(LineVertex)),
                  line_vertices.data(), GL_STREAM_DRAW);
    gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, im.line_ibo);
    gl.BufferData(GL_ELEMENT_ARRAY_BUFFER,
                  static_cast<GLsizeiptr>(line_indices.size() * sizeof(std::uint32_t)),
                  line_indices.data(), GL_STREAM_DRAW);
  }
  if (!marker_draws.empty()) {
    gl.BindBuffer(GL_ARRAY_BUFFER, im.instance_vbo);
    gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(instances.size() * sizeof(float)),
                  instances.data(), GL_STREAM_DRAW);
  }

  auto draw_line = [&](const LineDraw& draw, const GlColor& color) {
    float c[4];
    premultiplied(color, c);
    gl.Uniform4f(im.line_program.color, c[0], c[1], c[2], c[3]);
    gl.Uniform1f(im.line_program.half_width, static_cast<float>(0.5 * draw.line->width_px * ss));
    gl.DrawElements(GL_TRIANGLES, static_cast<GLsizei>(draw.count), GL_UNSIGNED_INT,
                    reinterpret_cast<void*>(draw.first * sizeof(std::uint32_t)));
  };
  auto lines_pass = [&](GlDepth depth, bool hidden) {
    if (line_draws.empty()) return;
    gl.UseProgram(im.line_program.id);
    gl.UniformMatrix4fv(im.line_program.mvp, 1, GL_FALSE, mvp.data());
    gl.Uniform2f(im.line_program.viewport, static_cast<float>(fw), static_cast<float>(fh));
    gl.BindVertexArray(im.line_vao);
    for (const LineDraw& draw : line_draws) {
      if (draw.line->depth != depth) continue;
      if (hidden) {
        if (draw.line->hidden_color) draw_line(draw, *draw.line->hidden_color);
      } else {
        draw_line(draw, draw.line->color);
      }
    }
  };
  auto markers_pass = [&](GlDepth depth) {
    if (marker_draws.empty()) return;
    gl.UseProgram(im.marker_program.id);
    gl.UniformMatrix4fv(im.marker_program.mvp, 1, GL_FALSE, mvp.data());
    gl.Uniform2f(im.marker_program.viewport, static_cast<float>(fw), static_cast<float>(fh));
    for (const MarkerDraw& draw : marker_draws) {
      const GlMarkers& m = *draw.markers;
      if (m.depth != depth) continue;
      const bool disc = m.shape == GlMarkerShape::disc;
      gl.BindVertexArray(disc ? im.disc_vao : im.square_vao);
      gl.BindBuffer(GL_ARRAY_BUFFER, im.instance_vbo);
      gl.VertexAttribPointer(detail::k_marker_centre, 3, GL_FLOAT, GL_FALSE, 0,
                             reinterpret_cast<void*>(draw.first_instance * 3 * sizeof(float)));
      const GLsizei indices = disc ? im.disc_index_count : 6;
      auto shape = [&](double size_px, const GlColor& color) {
        float c[4];
        premultiplied(color, c);
        gl.Uniform4f(im.marker_program.color, c[0], c[1], c[2], c[3]);
        gl.Uniform1f(im.marker_program.size, static_cast<float>(size_px * ss));
        gl.DrawElementsInstanced(GL_TRIANGLES, indices, GL_UNSIGNED_INT, nullptr,
                                 static_cast<GLsizei>(draw.count));
      };
      if (m.edge_width_px > 0.0) {
        shape(m.size_px + m.edge_width_px, m.edge_color);
        if (m.size_px > m.edge_width_px) shape(m.size_px - m.edge_width_px, m.color);
      } else {
        shape(m.size_px, m.color);
      }
    }
  };

  // The backdrop, in order and covered by everything else; then depth-tested meshes, lines and
  // markers; then the hidden parts of lines that ask for them (where something is nearer than
  // the line); then everything drawn on top, each group in scene order.
  gl.Disable(GL_DEPTH_TEST);
  gl.DepthMask(GL_FALSE);
  meshes_pass(DrawGroup::backdrop);
  lines_pass(GlDepth::backdrop, false);
  markers_pass(GlDepth::backdrop);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthMask(GL_TRUE);
  gl.DepthFunc(GL_LEQUAL);
  // Push surfaces back by the depth they span over half the widest line, so a line lying on a
  // surface (or a marker sitting on it) is not half hidden where the surface slopes.
  gl.Enable(GL_POLYGON_OFFSET_FILL);
  gl.PolygonOffset(std::min(1.0f + static_cast<float>(offset_half_width), k_offset_factor_max),
                   k_offset_units);
  meshes_pass(DrawGroup::opaque);
  // Translucent meshes blend without writing depth, so a triangle never hides part of one drawn
  // later (their triangles come sorted back to front, and where two cross, the wrong-order
  // fragment still blends instead of vanishing); then their depth alone, so that lines behind
  // them take their hidden colour.
  gl.DepthMask(GL_FALSE);
  meshes_pass(DrawGroup::translucent);
  gl.ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  gl.DepthMask(GL_TRUE);
  meshes_pass(DrawGroup::translucent);
  gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  gl.Disable(GL_POLYGON_OFFSET_FILL);
  lines_pass(GlDepth::tested, false);
  markers_pass(GlDepth::tested);
  gl.DepthMask(GL_FALSE);
  gl.DepthFunc(GL_GREATER);
  lines_pass(GlDepth::tested, true);
  gl.Disable(GL_DEPTH_TEST);
  lines_pass(GlDepth::on_top, false);
  markers_pass(GlDepth::on_top);
  gl.DepthMask(GL_TRUE);
  gl.DepthFunc(GL_LEQUAL);
  gl.BindVertexArray(0);
  check_gl_errors(gl, "drawing");

  if (samples > 0) {
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, im.msaa_fbo);
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, im.resolve_fbo);
    gl.BlitFramebuffer(0, 0, fw, fh, 0, 0, fw, fh, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, im.resolve_fbo);
  gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 4);
  std::vector<std::uint32_t> pixels(static_cast<std::size_t>(fw) * static_cast<std::size_t>(fh));
  // BGRA with 8_8_8_8_REV packs each pixel as the native uint32 0xAARRGGBB: Cairo's layout.
  gl.ReadPixels(0, 0, fw, fh, GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV, pixels.data());
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
  check_gl_errors(gl, "reading pixels");

  Image image(width, height, 0);
  const auto w = static_cast<std::size_t>(width);
  const auto sfw = static_cast<std::size_t>(fw);
  if (ss == 1) {
    for (int y = 0; y < height; ++y) {
      // GL rows are bottom-up.
      const std::uint32_t* src = pixels.data() + static_cast<std::size_t>(height - 1 - y) * sfw;
      std::copy(src, src + w, image.pixels.begin() + static_cast<std::ptrdiff_t>(y * w));
    }
  } else {
    const std::uint32_t n = static_cast<std::uint32_t>(ss * ss);
    for (int y = 0; y < height; ++y) {
      for (int x = 0; x < width; ++x) {
        std::uint32_t sum[4] = {0, 0, 0, 0};
        for (int dy = 0; dy < ss; ++dy) {
          const std::size_t row = static_cast<std::size_t>(fh - 1 - (y * ss + dy));
          for (int dx = 0; dx < ss; ++dx) {
            const std::uint32_t p = pixels[row * sfw + static_cast<std::size_t>(x * ss + dx)];
            for (int k = 0; k < 4; ++k) sum[k] += (p >> (8 * k)) & 0xFFu;
          }
        }
        std::uint32_t out = 0;
        for (int k = 0; k < 4; ++k) out |= ((sum[k] + n / 2) / n) << (8 * k);
        image.at(x, y) = out;
      }
    }
  }
  return image;
}

Image render_gl(const GlScene& scene, const GlCamera& camera, int width, int height,
                const GlCanvasOptions& options) {
  GlCanvas canvas(options);
  return canvas.render(scene, make_view(scene, camera, width, height));
}

}  // namespace tptdg::render
