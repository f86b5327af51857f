// Shared by the GL tests: one headless context per test process, and small
// helpers to render a SceneView offscreen and look at its pixels.
#pragma once

#include <array>

#include "render/camera.h"
#include "render/gl_context.h"
#include "render/image.h"
#include "render/renderer.h"
#include "sim/scene_view.h"

namespace periskin::testing {

// The process's headless context (created on first use, made current).
// Throws Error (failing the test) when no headless GL is available.
GlContext& headless_context();

// A renderer on that context with the project's shaders, created once.
Renderer& shared_renderer();

// Renders `scene` into a fresh w x h Framebuffer with the samples of the options'
// level (4 for high) and reads it back.
Image render_offscreen(const SceneView& scene, const Camera& camera, int w, int h,
                       const RenderOptions& options = {});

// Pixel (column, row from the top) of a world point seen by `camera` in a w x h image.
Eigen::Vector2d project_to_pixel(const Camera& camera, const Vec3& world, int w, int h);

// The RGB of a pixel, 0..255.
std::array<int, 3> rgb_at(const Image& image, int x, int y);

}  // namespace periskin::testing
