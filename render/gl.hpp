// OpenGL for both worlds. Natively through OSMesa only: with GL_GLEXT_PROTOTYPES the gl* entry
// points resolve to libOSMesa's own (linking libGL or libOpenGL as well would route them to a
// dispatcher with no current context, and every call would silently do nothing). In the
// browser (emscripten) the same calls are WebGL2's, OpenGL ES 3.0.
#pragma once

#ifdef __EMSCRIPTEN__
#include <GLES3/gl3.h>
#else
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#endif

#include <stdexcept>
#include <string>

namespace vp::render {

struct RenderError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The lines each shader in shaders/ is given when loaded: GLSL 3.30 core on OSMesa, GLSL ES
// 3.00 with its precision on WebGL2 (the files themselves carry neither). `#line 1` keeps
// compile errors at the file's own line numbers.
#ifdef __EMSCRIPTEN__
inline constexpr const char* kShaderPreamble = "#version 300 es\nprecision highp float;\n#line 1\n";
#else
inline constexpr const char* kShaderPreamble = "#version 330 core\n#line 1\n";
#endif

}  // namespace vp::render
