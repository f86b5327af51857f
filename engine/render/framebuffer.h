// An offscreen render target (multisampled colour + depth, resolved on read).
#pragma once

#include "render/image.h"

namespace periskin {

class Framebuffer {
 public:
  // Needs a current GL context.
  Framebuffer(int width, int height, int msaa_samples = 4);
  ~Framebuffer();
  Framebuffer(const Framebuffer&) = delete;
  Framebuffer& operator=(const Framebuffer&) = delete;

  void bind();  // subsequent drawing goes here; viewport set to the full size
  int width() const { return width_; }
  int height() const { return height_; }
  // Resolves the samples and reads the pixels back (top row first).
  Image read() const;
  // The same into `out`, whose buffer is reused when it has the size already (the eyes
  // read a pair 30 times a simulated second: a fresh 300 KB image each time was a share
  // of their cost in allocation and page faults).
  void read_into(Image& out) const;
  // Resolves the colour into `draw_framebuffer` (0: a window's), which must be
  // single-sampled and at least this size; the bindings found on entry stay.
  void resolve_into(unsigned draw_framebuffer) const;
  int samples() const { return samples_; }  // after clamping to GL_MAX_SAMPLES; 0 = single-sampled

 private:
  void allocate();
  void release();
  int width_ = 0, height_ = 0, samples_ = 0;
  unsigned msaa_fbo_ = 0, msaa_color_ = 0, msaa_depth_ = 0;
  unsigned resolve_fbo_ = 0, resolve_color_ = 0;
};

}  // namespace periskin
