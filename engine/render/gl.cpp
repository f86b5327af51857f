#include "render/gl.h"

#include <cstdio>

#include "core/error.h"

namespace periskin::gl {

namespace {
const char* error_name(GLenum e) {
  switch (e) {
    case GL_INVALID_ENUM:
      return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE:
      return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION:
      return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION:
      return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY:
      return "GL_OUT_OF_MEMORY";
    default:
      return "unknown GL error";
  }
}

std::string get_string(GLenum name) {
  const GLubyte* s = glGetString(name);
  return s ? reinterpret_cast<const char*>(s) : "";
}
}  // namespace

void check_errors(const char* where) {
  std::string found;
  // A context without errors answers GL_NO_ERROR at once; the bound keeps a lost
  // context (which may report forever) from looping.
  for (int i = 0; i < 16; ++i) {
    const GLenum e = glGetError();
    if (e == GL_NO_ERROR) break;
    char code[16];
    std::snprintf(code, sizeof code, "0x%04x", e);
    if (!found.empty()) found += ", ";
    found += std::string(code) + " (" + error_name(e) + ")";
  }
  if (!found.empty()) throw Error("OpenGL error " + found + " in " + where);
}

std::string renderer_string() {
  return get_string(GL_RENDERER);
}
std::string version_string() {
  return get_string(GL_VERSION);
}

}  // namespace periskin::gl
