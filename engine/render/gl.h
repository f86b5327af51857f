// Internal to render/: the OpenGL 3.3 core API, declared straight from the
// Khronos core header and resolved by glvnd's libOpenGL at link time, so no
// loader library is needed. Only render/*.cpp include this.
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/glcorearb.h>

#include <string>

namespace periskin::gl {

// Throws Error("OpenGL error 0x0502 (GL_INVALID_OPERATION) in <where>") when
// glGetError reports anything; drains the whole error queue.
void check_errors(const char* where);

// The GL_RENDERER and GL_VERSION strings of the current context, "" when none.
std::string renderer_string();
std::string version_string();

}  // namespace periskin::gl
