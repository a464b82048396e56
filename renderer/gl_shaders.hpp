#pragma once
/// \file
/// Private: the GLSL 3.30 programs of the 3-D canvas (lit meshes, wide lines, markers).

#include "gl_functions.hpp"

namespace tptdg::render::detail {

/// Attribute locations shared by the C++ side and the shaders.
enum GlAttribute : GLuint {
  k_mesh_position = 0,
  k_mesh_normal = 1,
  k_mesh_color = 2,
  k_mesh_value = 3,
  k_line_prev = 0,
  k_line_cur = 1,
  k_line_next = 2,
  k_line_side = 3,
  k_marker_corner = 0,
  k_marker_centre = 1,
};

/// Lit (Blinn-Phong, two-sided headlight) or flat triangle meshes with per-vertex colours.
struct MeshProgram {
  GLuint id = 0;
  GLint view = -1;        // mat4: model to eye
  GLint projection = -1;  // mat4: eye to clip
  GLint lit = -1;         // int: 0 flat, 1 lit
  GLint material = -1;    // vec4: ambient, diffuse, specular, shininess
  GLint light = -1;       // vec3: unit direction toward the light, eye space
  GLint ortho = -1;       // int: 1 when the view direction is -z everywhere
  GLint map_count = -1;   // int: colour-map stops, 0 for vertex colours
  GLint map_value = -1;   // float[16]: stop values (shifted and scaled, see gl_canvas.cpp)
  GLint map_color = -1;   // vec4[16]: straight stop colours
};

/// Polylines expanded to screen-aligned strips of constant pixel width in the vertex shader.
struct LineProgram {
  GLuint id = 0;
  GLint mvp = -1;         // mat4: model to clip
  GLint viewport = -1;    // vec2: framebuffer size, pixels
  GLint half_width = -1;  // float: pixels
  GLint color = -1;       // vec4: premultiplied
};

/// Instanced screen-aligned polygons (discs, squares) of constant pixel size.
struct MarkerProgram {
  GLuint id = 0;
  GLint mvp = -1;
  GLint viewport = -1;
  GLint size = -1;   // float: pixels; template corners are scaled by it
  GLint color = -1;  // vec4: premultiplied
};

/// Compiles and links each program; throws tptdg::Error with the driver's log on failure.
MeshProgram make_mesh_program(const GlFunctions& gl);
LineProgram make_line_program(const GlFunctions& gl);
MarkerProgram make_marker_program(const GlFunctions& gl);

}  // namespace tptdg::render::detail
