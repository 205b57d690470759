// GLSL programs from the sources embedded at build time (shaders/*.vert, *.frag). Compile and
// link errors name the file and line.
#pragma once

#include <string>

#include "render/gl.hpp"

namespace vp::render {

class Program {
 public:
  Program(const std::string& vertex_file, const std::string& fragment_file);  // throws RenderError
  ~Program();
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;
  void use() const { glUseProgram(id_); }
  GLint uniform(const char* name) const;  // throws if the program has no such uniform
  GLuint id() const { return id_; }

 private:
  GLuint id_ = 0;
};

// Compiles one stage; throws RenderError "FILE:LINE: message" on failure (for tests: any source).
GLuint compile_shader(GLenum stage, const std::string& file_name, const std::string& source);

}  // namespace vp::render
