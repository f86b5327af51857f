#include "render/framebuffer.h"

#include <algorithm>
#include <cstring>
#include <string>

#include "core/error.h"
#include "render/gl.h"

namespace periskin {

namespace {
// Restores the framebuffer bindings found on entry (read() must not change
// where the caller draws).
class FramebufferBindingGuard {
 public:
  FramebufferBindingGuard() {
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw_);
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read_);
  }
  ~FramebufferBindingGuard() {
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(draw_));
    glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(read_));
  }
  FramebufferBindingGuard(const FramebufferBindingGuard&) = delete;
  FramebufferBindingGuard& operator=(const FramebufferBindingGuard&) = delete;

 private:
  GLint draw_ = 0, read_ = 0;
};

void require_complete(GLenum target, const char* what) {
  const GLenum status = glCheckFramebufferStatus(target);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw Error(std::string(what) + " framebuffer is incomplete (status " + std::to_string(status) +
                ")");
}
}  // namespace

Framebuffer::Framebuffer(int width, int height, int msaa_samples) : width_(width), height_(height) {
  GLint max_size = 0, max_samples = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  if (max_size <= 0) throw Error("Framebuffer needs a current OpenGL context");
  if (width <= 0 || height <= 0 || width > max_size || height > max_size)
    throw Error("framebuffer size " + std::to_string(width) + "x" + std::to_string(height) +
                " is out of range (1.." + std::to_string(max_size) + ")");
  if (msaa_samples < 0 || msaa_samples > 64)
    throw Error("msaa_samples " + std::to_string(msaa_samples) + " is out of range (0..64)");
  samples_ = std::min(msaa_samples <= 1 ? 0 : msaa_samples, static_cast<int>(max_samples));

  FramebufferBindingGuard keep;
  try {
    allocate();
  } catch (...) {
    release();
    throw;
  }
}

void Framebuffer::allocate() {
  glGenRenderbuffers(1, &msaa_color_);
  glBindRenderbuffer(GL_RENDERBUFFER, msaa_color_);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_RGBA8, width_, height_);
  glGenRenderbuffers(1, &msaa_depth_);
  glBindRenderbuffer(GL_RENDERBUFFER, msaa_depth_);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_DEPTH24_STENCIL8, width_, height_);
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  glGenFramebuffers(1, &msaa_fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msaa_color_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                            msaa_depth_);
  require_complete(GL_FRAMEBUFFER, "multisampled");

  glGenTextures(1, &resolve_color_);
  glBindTexture(GL_TEXTURE_2D, resolve_color_);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width_, height_, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glBindTexture(GL_TEXTURE_2D, 0);
  glGenFramebuffers(1, &resolve_fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, resolve_color_, 0);
  require_complete(GL_FRAMEBUFFER, "resolve");
  gl::check_errors("Framebuffer::Framebuffer");
}

Framebuffer::~Framebuffer() {
  release();
}

void Framebuffer::release() {
  glDeleteFramebuffers(1, &resolve_fbo_);
  glDeleteTextures(1, &resolve_color_);
  glDeleteFramebuffers(1, &msaa_fbo_);
  glDeleteRenderbuffers(1, &msaa_depth_);
  glDeleteRenderbuffers(1, &msaa_color_);
  resolve_fbo_ = resolve_color_ = msaa_fbo_ = msaa_depth_ = msaa_color_ = 0;
}

void Framebuffer::bind() {
  glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_);
  glViewport(0, 0, width_, height_);
}

void Framebuffer::resolve_into(unsigned draw_framebuffer) const {
  FramebufferBindingGuard keep;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, msaa_fbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, draw_framebuffer);
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  gl::check_errors("Framebuffer::resolve_into");
}

Image Framebuffer::read() const {
  Image image;
  read_into(image);
  return image;
}

void Framebuffer::read_into(Image& image) const {
  FramebufferBindingGuard keep;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, msaa_fbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_);
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo_);

  GLint pack_alignment = 4;
  glGetIntegerv(GL_PACK_ALIGNMENT, &pack_alignment);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  image.width = width_;
  image.height = height_;
  image.rgba.resize(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_) * 4);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
  glPixelStorei(GL_PACK_ALIGNMENT, pack_alignment);
  gl::check_errors("Framebuffer::read");

  // GL's rows start at the bottom; Image's at the top: swapped in place.
  const std::size_t row = static_cast<std::size_t>(width_) * 4;
  for (int y = 0, z = height_ - 1; y < z; ++y, --z) {
    std::uint8_t* a = &image.rgba[static_cast<std::size_t>(y) * row];
    std::swap_ranges(a, a + row, &image.rgba[static_cast<std::size_t>(z) * row]);
  }
}

}  // namespace periskin
