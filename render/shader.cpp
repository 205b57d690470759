#include "render/shader.hpp"

#include <cctype>
#include <sstream>
#include <vector>

#include "render/embedded.hpp"

namespace vp::render {

namespace {

// The digits at `pos` (advanced past them); empty if there are none.
std::string digits(const std::string& s, std::size_t& pos) {
  const std::size_t start = pos;
  while (pos < s.size() && std::isdigit(static_cast<unsigned char>(s[pos]))) ++pos;
  return s.substr(start, pos - start);
}

// A line of Mesa's log, "  SOURCE:LINE(COLUMN): message", as "FILE:LINE:COLUMN: message"; false
// if it has another form. (By hand: std::regex set off gcc 12's false uninitialised warnings
// inside <regex> in the sanitizer build.)
bool mesa_line(const std::string& line, const std::string& file_name, std::string& named) {
  std::size_t pos = 0;
  while (pos < line.size() && std::isspace(static_cast<unsigned char>(line[pos]))) ++pos;
  if (digits(line, pos).empty() || pos >= line.size() || line[pos++] != ':') return false;
  const std::string row = digits(line, pos);
  if (row.empty() || pos >= line.size() || line[pos++] != '(') return false;
  const std::string column = digits(line, pos);
  if (column.empty() || line.compare(pos, 2, "):") != 0) return false;
  pos += 2;
  while (pos < line.size() && std::isspace(static_cast<unsigned char>(line[pos]))) ++pos;
  named = file_name + ":" + row + ":" + column + ": " + line.substr(pos);
  return true;
}

// Mesa's info log says "0:LINE(COL): error: ..."; rewrite each such line as "FILE:LINE:COL: ...".
std::string name_lines(const std::string& log, const std::string& file_name) {
  std::istringstream in(log);
  std::string line, out;
  while (std::getline(in, line)) {
    std::string named;
    if (mesa_line(line, file_name, named))
      line = named;
    else if (!line.empty())
      line = file_name + ": " + line;
    if (!line.empty()) out += (out.empty() ? "" : "; ") + line;
  }
  return out.empty() ? file_name + ": failed without a log" : out;
}

}  // namespace

namespace {
// Empty when the shader's or program's status (GL_COMPILE_STATUS, GL_LINK_STATUS) is set; else
// its info log ("failed without a log" if the driver wrote none). The getters are glGetShaderiv +
// glGetShaderInfoLog, or the Program pair.
template <class GetParameter, class GetLog>
std::string failure_log(GLuint object, GLenum status, GetParameter get_parameter, GetLog get_log) {
  GLint ok = 0;
  get_parameter(object, status, &ok);
  if (ok) return {};
  GLint size = 0;
  get_parameter(object, GL_INFO_LOG_LENGTH, &size);
  std::vector<char> log(static_cast<std::size_t>(std::max(size, 1)), '\0');
  get_log(object, size, nullptr, log.data());
  return log[0] ? std::string(log.data()) : std::string("failed without a log");
}
}  // namespace

GLuint compile_shader(GLenum stage, const std::string& file_name, const std::string& source) {
  const GLuint shader = glCreateShader(stage);
  const char* text = source.c_str();
  const GLint length = static_cast<GLint>(source.size());
  glShaderSource(shader, 1, &text, &length);
  glCompileShader(shader);
  const std::string log = failure_log(shader, GL_COMPILE_STATUS, glGetShaderiv, glGetShaderInfoLog);
  if (!log.empty()) {
    glDeleteShader(shader);
    throw RenderError("shader compile error: " + name_lines(log, "shaders/" + file_name));
  }
  return shader;
}

Program::Program(const std::string& vertex_file, const std::string& fragment_file) {
  const GLuint vs = compile_shader(GL_VERTEX_SHADER, vertex_file, kShaderPreamble + std::string(embedded(vertex_file)));
  GLuint fs = 0;
  try {
    fs = compile_shader(GL_FRAGMENT_SHADER, fragment_file, kShaderPreamble + std::string(embedded(fragment_file)));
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
  const std::string log = failure_log(id_, GL_LINK_STATUS, glGetProgramiv, glGetProgramInfoLog);
  if (!log.empty()) {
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
