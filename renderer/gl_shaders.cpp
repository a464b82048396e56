#include "gl_shaders.hpp"

#include <string>
#include <vector>

#include "tptdg/error.hpp"

namespace tptdg::render::detail {
namespace {

constexpr const char* k_mesh_vs = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_color;
layout(location = 3) in float a_value;
uniform mat4 u_view;
uniform mat4 u_projection;
out vec3 v_position;
out vec3 v_normal;
out vec4 v_color;
out float v_value;
void main() {
  v_value = a_value;
  vec4 eye = u_view * vec4(a_position, 1.0);
  v_position = eye.xyz;
  v_normal = mat3(u_view) * a_normal;  // u_view is a rotation plus a translation
  v_color = a_color;
  gl_Position = u_projection * eye;
}
)";

constexpr const char* k_mesh_fs = R"(#version 330 core
in vec3 v_position;
in vec3 v_normal;
in vec4 v_color;
in float v_value;
uniform int u_lit;
uniform vec4 u_material;
uniform vec3 u_light;
uniform int u_ortho;
uniform int u_map_count;
uniform float u_map_value[16];
uniform vec4 u_map_color[16];
out vec4 frag_color;
vec4 colormap(float v) {
  if (v <= u_map_value[0]) return u_map_color[0];
  for (int i = 1; i < u_map_count; ++i) {
    if (v <= u_map_value[i]) {
      float span = u_map_value[i] - u_map_value[i - 1];
      float t = span > 0.0 ? (v - u_map_value[i - 1]) / span : 1.0;
      return mix(u_map_color[i - 1], u_map_color[i], t);
    }
  }
  return u_map_color[u_map_count - 1];
}
void main() {
  vec4 base = u_map_count > 0 ? colormap(v_value) : v_color;
  vec3 rgb = base.rgb;
  if (u_lit != 0) {
    vec3 n = normalize(v_normal);
    vec3 v = u_ortho != 0 ? vec3(0.0, 0.0, 1.0) : normalize(-v_position);
    // Two-sided: light whichever face is seen (flip the normal toward the viewer).
    if (dot(n, v) < 0.0) n = -n;
    float diffuse = max(dot(n, u_light), 0.0);
    vec3 h = normalize(u_light + v);
    float specular = diffuse > 0.0 ? pow(max(dot(n, h), 0.0), u_material.w) : 0.0;
    rgb = rgb * (u_material.x + u_material.y * diffuse) + vec3(u_material.z * specular);
  }
  rgb = clamp(rgb, 0.0, 1.0);
  frag_color = vec4(rgb * base.a, base.a);  // premultiplied, like the Image layout
}
)";

constexpr const char* k_line_vs = R"(#version 330 core
layout(location = 0) in vec3 a_prev;
layout(location = 1) in vec3 a_cur;
layout(location = 2) in vec3 a_next;
layout(location = 3) in float a_side;
uniform mat4 u_mvp;
uniform vec2 u_viewport;
uniform float u_half_width;
vec2 to_pixels(vec4 clip) { return clip.xy / clip.w * 0.5 * u_viewport; }
void main() {
  vec4 c = u_mvp * vec4(a_cur, 1.0);
  vec2 p = to_pixels(c);
  vec2 t0 = p - to_pixels(u_mvp * vec4(a_prev, 1.0));
  vec2 t1 = to_pixels(u_mvp * vec4(a_next, 1.0)) - p;
  float l0 = length(t0);
  float l1 = length(t1);
  // Ends (prev or next equal to cur) and segments seen end-on borrow the other direction.
  if (l0 < 1e-6) { t0 = t1; l0 = l1; }
  if (l1 < 1e-6) { t1 = t0; l1 = l0; }
  if (l0 < 1e-6) { t0 = vec2(1.0, 0.0); l0 = 1.0; t1 = t0; l1 = 1.0; }
  t0 /= l0;
  t1 /= l1;
  vec2 n0 = vec2(-t0.y, t0.x);
  vec2 n1 = vec2(-t1.y, t1.x);
  vec2 m = n0 + n1;
  float ml = length(m);
  vec2 miter = ml > 1e-6 ? m / ml : n0;
  // Mitre length 1 / cos(half the turn), limited to 4 half-widths at sharp turns.
  float len = u_half_width / max(dot(miter, n0), 0.25);
  c.xy += miter * (len * a_side) / (0.5 * u_viewport) * c.w;
  gl_Position = c;
}
)";

constexpr const char* k_marker_vs = R"(#version 330 core
layout(location = 0) in vec2 a_corner;
layout(location = 1) in vec3 a_centre;
uniform mat4 u_mvp;
uniform vec2 u_viewport;
uniform float u_size;
void main() {
  vec4 c = u_mvp * vec4(a_centre, 1.0);
  c.xy += a_corner * u_size / (0.5 * u_viewport) * c.w;
  gl_Position = c;
}
)";

constexpr const char* k_flat_fs = R"(#version 330 core
uniform vec4 u_color;
out vec4 frag_color;
void main() { frag_color = u_color; }
)";

GLuint compile(const GlFunctions& gl, GLenum type, const char* source, const char* what) {
  const GLuint shader = gl.CreateShader(type);
  gl.ShaderSource(shader, 1, &source, nullptr);
  gl.CompileShader(shader);
  GLint ok = GL_FALSE;
  gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint length = 0;
    gl.GetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(static_cast<std::size_t>(std::max(length, 1)), '\0');
    gl.GetShaderInfoLog(shader, length, nullptr, log.data());
    gl.DeleteShader(shader);
    std::string text(log.data());
    for (char& ch : text) if (ch == '\n') ch = ' ';
    throw Error(std::string("gl canvas: the ") + what + " shader does not compile on this driver (" +
                text + "); use Mesa's OSMesa 22 or newer");
  }
  return shader;
}

GLuint link(const GlFunctions& gl, const char* vs, const char* fs, const char* what) {
  const GLuint v = compile(gl, GL_VERTEX_SHADER, vs, what);
  GLuint f = 0;
  try {
    f = compile(gl, GL_FRAGMENT_SHADER, fs, what);
  } catch (...) {
    gl.DeleteShader(v);
    throw;
  }
  const GLuint program = gl.CreateProgram();
  gl.AttachShader(program, v);
  gl.AttachShader(program, f);
  gl.LinkProgram(program);
  gl.DeleteShader(v);  // flagged; freed with the program
  gl.DeleteShader(f);
  GLint ok = GL_FALSE;
  gl.GetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint length = 0;
    gl.GetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(static_cast<std::size_t>(std::max(length, 1)), '\0');
    gl.GetProgramInfoLog(program, length, nullptr, log.data());
    gl.DeleteProgram(program);
    std::string text(log.data());
    for (char& ch : text) if (ch == '\n') ch = ' ';
    throw Error(std::string("gl canvas: the ") + what + " program does not link (" + text +
                "); use Mesa's OSMesa 22 or newer");
  }
  return program;
}

}  // namespace

MeshProgram make_mesh_program(const GlFunctions& gl) {
  MeshProgram p;
  p.id = link(gl, k_mesh_vs, k_mesh_fs, "mesh");
  p.view = gl.GetUniformLocation(p.id, "u_view");
  p.projection = gl.GetUniformLocation(p.id, "u_projection");
  p.lit = gl.GetUniformLocation(p.id, "u_lit");
  p.material = gl.GetUniformLocation(p.id, "u_material");
  p.light = gl.GetUniformLocation(p.id, "u_light");
  p.ortho = gl.GetUniformLocation(p.id, "u_ortho");
  p.map_count = gl.GetUniformLocation(p.id, "u_map_count");
  p.map_value = gl.GetUniformLocation(p.id, "u_map_value");
  p.map_color = gl.GetUniformLocation(p.id, "u_map_color");
  return p;
}

LineProgram make_line_program(const GlFunctions& gl) {
  LineProgram p;
  p.id = link(gl, k_line_vs, k_flat_fs, "line");
  p.mvp = gl.GetUniformLocation(p.id, "u_mvp");
  p.viewport = gl.GetUniformLocation(p.id, "u_viewport");
  p.half_width = gl.GetUniformLocation(p.id, "u_half_width");
  p.color = gl.GetUniformLocation(p.id, "u_color");
  return p;
}

MarkerProgram make_marker_program(const GlFunctions& gl) {
  MarkerProgram p;
  p.id = link(gl, k_marker_vs, k_flat_fs, "marker");
  p.mvp = gl.GetUniformLocation(p.id, "u_mvp");
  p.viewport = gl.GetUniformLocation(p.id, "u_viewport");
  p.size = gl.GetUniformLocation(p.id, "u_size");
  p.color = gl.GetUniformLocation(p.id, "u_color");
  return p;
}

}  // namespace tptdg::render::detail
