#include "app/ui/eye_textures.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>

namespace periskin::app {

EyeTextures::~EyeTextures() {
  if (names_[0] || names_[1]) glDeleteTextures(2, names_);
}

bool EyeTextures::update(const Image& left, const Image& right, std::uint64_t serial) {
  if (!gate_.due(serial)) return false;
  if (left.width <= 0 || left.height <= 0 || right.width != left.width ||
      right.height != left.height)
    return false;
  const bool resize = left.width != width_ || left.height != height_ || !names_[0];
  if (!names_[0]) glGenTextures(2, names_);
  GLint previous = 0;
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &previous);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  const Image* images[2] = {&left, &right};
  for (int i = 0; i < 2; ++i) {
    glBindTexture(GL_TEXTURE_2D, names_[i]);
    if (resize) {
      // Enlarged, the eyes' pixels stay sharp, as the pipeline saw them; reduced, averaged.
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
      glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, left.width, left.height, 0, GL_RGBA,
                   GL_UNSIGNED_BYTE, images[i]->rgba.data());
    } else {
      glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, left.width, left.height, GL_RGBA, GL_UNSIGNED_BYTE,
                      images[i]->rgba.data());
    }
  }
  glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(previous));
  width_ = left.width;
  height_ = left.height;
  gate_.uploaded(serial);
  return true;
}

}  // namespace periskin::app
