#include "render/shader_program.h"

#include <algorithm>
#include <vector>

#include "core/error.h"
#include "render/gl.h"
#include "render/shader_source.h"

namespace periskin {

namespace {
std::string shader_log(GLuint shader) {
  GLint length = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
  glGetShaderInfoLog(shader, length, nullptr, log.data());
  log.resize(log.find('\0') == std::string::npos ? log.size() : log.find('\0'));
  return log;
}

std::string program_log(GLuint program) {
  GLint length = 0;
  glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
  glGetProgramInfoLog(program, length, nullptr, log.data());
  log.resize(log.find('\0') == std::string::npos ? log.size() : log.find('\0'));
  return log;
}

GLuint compile(GLenum stage, const std::filesystem::path& file,
               const std::vector<std::string>& defines) {
  const ShaderSource source = load_shader_source(file, defines);
  const GLuint shader = glCreateShader(stage);
  const char* text = source.text.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    const std::string log = shader_log(shader);
    glDeleteShader(shader);
    throw Error("GLSL compile error:\n" + log, locate_shader_error(log, source));
  }
  return shader;
}
}  // namespace

ShaderProgram::ShaderProgram(const std::filesystem::path& vertex_file,
                             const std::filesystem::path& fragment_file,
                             const std::vector<std::string>& defines) {
  const GLuint vs = compile(GL_VERTEX_SHADER, vertex_file, defines);
  GLuint fs = 0;
  try {
    fs = compile(GL_FRAGMENT_SHADER, fragment_file, defines);
  } catch (...) {
    glDeleteShader(vs);
    throw;
  }
  program_ = glCreateProgram();
  glAttachShader(program_, vs);
  glAttachShader(program_, fs);
  glLinkProgram(program_);
  glDetachShader(program_, vs);
  glDetachShader(program_, fs);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = GL_FALSE;
  glGetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    const std::string log = program_log(program_);
    glDeleteProgram(program_);
    program_ = 0;
    throw Error("GLSL link error (with " + fragment_file.string() + "):\n" + log,
                SourceLocation(vertex_file.string()));
  }
}

ShaderProgram::~ShaderProgram() {
  if (program_) glDeleteProgram(program_);
}

void ShaderProgram::use() const {
  glUseProgram(program_);
}

int ShaderProgram::uniform(const std::string& name) const {
  auto it = locations_.find(name);
  if (it != locations_.end()) return it->second;
  const int location = glGetUniformLocation(program_, name.c_str());
  locations_.emplace(name, location);
  return location;
}

}  // namespace periskin
