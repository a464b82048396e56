#pragma once
/// \file
/// Private: the OpenGL 3.3 core entry points the OSMesa canvas uses, loaded once through
/// OSMesaGetProcAddress (no GL loader library is needed; Mesa's entry points dispatch to whichever
/// context is current in the calling thread, so one table serves every context).

#include <GL/glcorearb.h>

namespace tptdg::render::detail {

// OpenGL 1.1 entry points whose glcorearb.h typedefs vanish when <GL/gl.h> (pulled in by
// <GL/osmesa.h>) is included first.
using PolygonOffsetFn = void(APIENTRY*)(GLfloat factor, GLfloat units);
using DrawElementsFn = void(APIENTRY*)(GLenum mode, GLsizei count, GLenum type, const void* indices);

// X-macro: (type of the function pointer, name without the "gl" prefix).
#define TPTDG_GL_FUNCTIONS(X)                                              \
  X(PFNGLGETSTRINGPROC, GetString)                                         \
  X(PFNGLGETINTEGERVPROC, GetIntegerv)                                     \
  X(PFNGLGETERRORPROC, GetError)                                           \
  X(PFNGLVIEWPORTPROC, Viewport)                                           \
  X(PFNGLCLEARCOLORPROC, ClearColor)                                       \
  X(PFNGLCLEARDEPTHPROC, ClearDepth)                                       \
  X(PFNGLCLEARPROC, Clear)                                                 \
  X(PFNGLENABLEPROC, Enable)                                               \
  X(PFNGLDISABLEPROC, Disable)                                             \
  X(PFNGLBLENDFUNCSEPARATEPROC, BlendFuncSeparate)                         \
  X(PFNGLDEPTHFUNCPROC, DepthFunc)                                         \
  X(PFNGLDEPTHMASKPROC, DepthMask)                                         \
  X(PFNGLCOLORMASKPROC, ColorMask)                                         \
  X(PolygonOffsetFn, PolygonOffset)                                        \
  X(PFNGLPIXELSTOREIPROC, PixelStorei)                                     \
  X(PFNGLREADPIXELSPROC, ReadPixels)                                       \
  X(PFNGLREADBUFFERPROC, ReadBuffer)                                       \
  X(PFNGLDRAWBUFFERPROC, DrawBuffer)                                       \
  X(PFNGLFINISHPROC, Finish)                                               \
  X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                             \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)                       \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                             \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer)             \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)               \
  X(PFNGLBLITFRAMEBUFFERPROC, BlitFramebuffer)                             \
  X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers)                           \
  X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers)                     \
  X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer)                           \
  X(PFNGLRENDERBUFFERSTORAGEPROC, RenderbufferStorage)                     \
  X(PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC, RenderbufferStorageMultisample) \
  X(PFNGLCREATESHADERPROC, CreateShader)                                   \
  X(PFNGLDELETESHADERPROC, DeleteShader)                                   \
  X(PFNGLSHADERSOURCEPROC, ShaderSource)                                   \
  X(PFNGLCOMPILESHADERPROC, CompileShader)                                 \
  X(PFNGLGETSHADERIVPROC, GetShaderiv)                                     \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                           \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram)                                 \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                                 \
  X(PFNGLATTACHSHADERPROC, AttachShader)                                   \
  X(PFNGLBINDATTRIBLOCATIONPROC, BindAttribLocation)                       \
  X(PFNGLLINKPROGRAMPROC, LinkProgram)                                     \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                                   \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)                         \
  X(PFNGLUSEPROGRAMPROC, UseProgram)                                       \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)                       \
  X(PFNGLUNIFORM1IPROC, Uniform1i)                                         \
  X(PFNGLUNIFORM1FPROC, Uniform1f)                                         \
  X(PFNGLUNIFORM2FPROC, Uniform2f)                                         \
  X(PFNGLUNIFORM3FPROC, Uniform3f)                                         \
  X(PFNGLUNIFORM4FPROC, Uniform4f)                                         \
  X(PFNGLUNIFORM1FVPROC, Uniform1fv)                                       \
  X(PFNGLUNIFORM4FVPROC, Uniform4fv)                                       \
  X(PFNGLUNIFORMMATRIX3FVPROC, UniformMatrix3fv)                           \
  X(PFNGLUNIFORMMATRIX4FVPROC, UniformMatrix4fv)                           \
  X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                             \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)                       \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                             \
  X(PFNGLGENBUFFERSPROC, GenBuffers)                                       \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                                 \
  X(PFNGLBINDBUFFERPROC, BindBuffer)                                       \
  X(PFNGLBUFFERDATAPROC, BufferData)                                       \
  X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)                     \
  X(PFNGLVERTEXATTRIBDIVISORPROC, VertexAttribDivisor)                     \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray)             \
  X(DrawElementsFn, DrawElements)                                          \
  X(PFNGLDRAWELEMENTSINSTANCEDPROC, DrawElementsInstanced)

/// The loaded entry points, e.g. `gl.Clear(GL_COLOR_BUFFER_BIT)`.
struct GlFunctions {
#define TPTDG_GL_DECLARE(type, name) type name = nullptr;
  TPTDG_GL_FUNCTIONS(TPTDG_GL_DECLARE)
#undef TPTDG_GL_DECLARE
};

/// The process-wide table, loaded on first use; needs a current OSMesa context the first time and
/// the caller must hold gl_mutex(). Throws tptdg::Error naming the first missing entry point.
const GlFunctions& gl_functions();

}  // namespace tptdg::render::detail
