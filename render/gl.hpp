// OpenGL through OSMesa only: with GL_GLEXT_PROTOTYPES the gl* entry points resolve to
// libOSMesa's own. (Linking libGL or libOpenGL as well would route them to a dispatcher with
// no current context, and every call would silently do nothing.)
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <stdexcept>
#include <string>

namespace vp::render {

struct RenderError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace vp::render
