#include "render/shader.hpp"

#include <regex>
#include <sstream>
#include <vector>

#include "render/embedded.hpp"

namespace vp::render {

namespace {

// Mesa's info log says "0:LINE(COL): error: ..."; rewrite each such line as "FILE:LINE:COL: ...".
std::string name_lines(const std::string& log, const std::string& file_name) {
  static const std::regex mesa(R"(^\s*\d+:(\d+)\((\d+)\):\s*(.*)$)");
  std::istringstream in(log);
  std::string line, out;
  while (std::getline(in, line)) {
    std::smatch m;
    if (std::regex_match(line, m, mesa)) line = file_name + ":" + m[1].str() + ":" + m[2].str() + ": " + m[3].str();
    else if (!line.empty()) line = file_name + ": " + line;
    if (!line.empty()) out += (out.empty() ? "" : "; ") + line;
  }
  return out.empty() ? file_name + ": failed without a log" : out;
}

}  // namespace

namespace {
// The info log of a shader or a program (glGetShaderiv + glGetShaderInfoLog, or the Program pair).
template <class GetParameter, class GetLog>
std::string info_log(GLuint object, GetParameter get_parameter, GetLog get_log) {
  GLint size = 0;
  get_parameter(object, GL_INFO_LOG_LENGTH, &size);
  std::vector<char> log(static_cast<std::size_t>(std::max(size, 1)), '\0');
  get_log(object, size, nullptr, log.data());
  return log.data();
}
}  // namespace

GLuint compile_shader(GLenum stage, const std::string& file_name, const std::string& source) {
  const GLuint shader = glCreateShader(stage);
  const char* text = source.c_str();
  const GLint length = static_cast<GLint>(source.size());
  glShaderSource(shader, 1, &text, &length);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    const std::string log = info_log(shader, glGetShaderiv, glGetShaderInfoLog);
    glDeleteShader(shader);
    throw RenderError("shader compile error: " + name_lines(log, "shaders/" + file_name));
  }
  return shader;
}

Program::Program(const std::string& vertex_file, const std::string& fragment_file) {
  const GLuint vs = compile_shader(GL_VERTEX_SHADER, vertex_file, std::string(embedded(vertex_file)));
  GLuint fs = 0;
  try {
    fs = compile_shader(GL_FRAGMENT_SHADER, fragment_file, std::string(embedded(fragment_file)));
  } catch (...) {
    glDeleteShader(vs);
    throw;
  }
  id_ = glCreateProgram();
  glAttachShader(id_, vs);
  glAttachShader(id_, fs);
  glLinkProgram(id_);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(id_, GL_LINK_STATUS, &ok);
  if (!ok) {
    const std::string log = info_log(id_, glGetProgramiv, glGetProgramInfoLog);
    glDeleteProgram(id_);
    throw RenderError("shader link error (shaders/" + vertex_file + " + shaders/" + fragment_file + "): " + log);
  }
}

Program::~Program() {
  if (id_) glDeleteProgram(id_);
}

GLint Program::uniform(const char* name) const {
  const GLint location = glGetUniformLocation(id_, name);
  if (location < 0) throw RenderError(std::string("shader program has no uniform '") + name + "'");
  return location;
}

}  // namespace vp::render
