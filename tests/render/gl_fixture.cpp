#include "gl_fixture.h"

#include <memory>

#include "render/framebuffer.h"

namespace periskin::testing {

GlContext& headless_context() {
  static std::unique_ptr<GlContext> context = create_headless_context();
  context->make_current();
  return *context;
}

Renderer& shared_renderer() {
  headless_context();
  static Renderer renderer;
  return renderer;
}

Image render_offscreen(const SceneView& scene, const Camera& camera, int w, int h,
                       const RenderOptions& options) {
  Renderer& renderer = shared_renderer();
  Framebuffer fb(w, h, msaa_samples_for(options.quality));
  fb.bind();
  renderer.render(scene, camera, w, h, options);
  return fb.read();
}

Eigen::Vector2d project_to_pixel(const Camera& c, const Vec3& p, int w, int h) {
  const Vec4 clip = c.projection(double(w) / h) * c.view() * p.homogeneous();
  const Vec3 ndc = clip.head<3>() / clip.w();
  return {(ndc.x() + 1) * 0.5 * w, (1 - ndc.y()) * 0.5 * h};
}

std::array<int, 3> rgb_at(const Image& image, int x, int y) {
  const std::uint8_t* p = image.pixel(x, y);
  return {p[0], p[1], p[2]};
}

}  // namespace periskin::testing
