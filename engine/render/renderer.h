// The OpenGL 3.3 core renderer of a SceneView. Draws into whatever framebuffer
// is bound (a window's or a Framebuffer), so the GUI and headless runs share it.
#pragma once

#include <filesystem>
#include <memory>

#include "render/camera.h"
#include "sim/scene_view.h"

namespace periskin {

class Renderer {
 public:
  // Needs a current GL 3.3 core context. Loads shaders from `shader_dir`
  // (default: resource_dir("shaders")); throws Error with the shader's file and
  // line when one fails to compile.
  explicit Renderer(const std::filesystem::path& shader_dir = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Clears and draws the scene into the bound framebuffer of size width x height.
  void render(const SceneView& scene, const Camera& camera, int width, int height);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace periskin
