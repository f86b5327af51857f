// The OpenGL 3.3 core renderer of a SceneView. Draws into whatever framebuffer
// is bound (a window's or a Framebuffer), so the GUI and headless runs share it.
#pragma once

#include <filesystem>
#include <memory>

#include "render/camera.h"
#include "render/render_options.h"
#include "sim/scene_view.h"

namespace periskin {

class Renderer {
 public:
  // Needs a current GL 3.3 core context, and is used with that context only
  // (vertex arrays are not shared between contexts). Loads shaders from `shader_dir`
  // (default: resource_dir("shaders")); throws Error with the shader's file and
  // line when one fails to compile.
  explicit Renderer(const std::filesystem::path& shader_dir = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Clears and draws the scene into the bound framebuffer of size width x height,
  // at the options' quality level (render_options.h; the level's multisampling is
  // the bound framebuffer's, see msaa_samples_for). Non-finite or degenerate items
  // of the scene are skipped; a bad size, camera or option throws Error, as does
  // any GL error raised while drawing. The fast level's programs are compiled on
  // its first frame.
  //
  // GL state on return, so that Dear ImGui (or anything) can draw on top: the
  // framebuffer bound on entry is bound again (GL_FRAMEBUFFER, both targets),
  // viewport (0, 0, width, height); no program, vertex array or array buffer
  // bound; texture units 0 and 1 with no 2D texture, unit 0 active; depth
  // test, blending, face culling, polygon offset, scissor and stencil test
  // disabled; depth writes and all colour channels enabled; blend function
  // (SRC_ALPHA, ONE_MINUS_SRC_ALPHA) for colour, (ONE, ONE_MINUS_SRC_ALPHA)
  // for alpha; clear colour the background's bottom colour. The framebuffer's
  // alpha is 1 everywhere, its colours are sRGB-encoded by the shaders (no
  // GL_FRAMEBUFFER_SRGB needed or set).
  void render(const SceneView& scene, const Camera& camera, int width, int height,
              const RenderOptions& options = {});

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace periskin
