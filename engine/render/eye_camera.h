// The robot's eye cameras: a pinhole camera at an eye pose, drawn by the
// Renderer into a small offscreen framebuffer.
//
// The GL projection reproduces the intrinsics exactly: a point that
// CameraIntrinsics::project() sends to pixel (u, v) (OpenCV's convention,
// (0, 0) the centre of the top-left pixel) is rasterised at the centre of
// pixel (u, v) of the image read back (top row first). Lens distortion, when
// the intrinsics have it, is applied after rendering by resampling a wider
// pinhole image through the distortion model (bilinear), so the image matches
// CameraIntrinsics::project() with distortion too.
#pragma once

#include <memory>

#include "core/camera_intrinsics.h"
#include "core/image.h"
#include "core/math.h"
#include "render/renderer.h"

namespace periskin {

// The GL matrices of a pinhole camera. `pose` is the camera frame in the world
// (x right, y down, z forward: the iCub eye frames); near and far in m.
CameraFrame pinhole_camera_frame(const Iso3& pose, const CameraIntrinsics& intrinsics,
                                 double near_clip = 0.01, double far_clip = 20.0);

// Renders eye images with one Renderer. Cheap on llvmpipe: the fast quality level
// (single-sampled, no shadow map, vertex lighting: render_options.h), framebuffers
// kept between calls.
class EyeRenderer {
 public:
  // Needs the renderer's GL context current whenever it is used.
  explicit EyeRenderer(Renderer& renderer);
  ~EyeRenderer();
  EyeRenderer(const EyeRenderer&) = delete;
  EyeRenderer& operator=(const EyeRenderer&) = delete;

  // The scene seen from `pose` through `intrinsics` (validated: throws Error naming
  // the field), intrinsics.width x intrinsics.height.
  Image render(const SceneView& scene, const Iso3& pose, const CameraIntrinsics& intrinsics);
  // The same into `out`, its buffer reused when it has the size already.
  void render_into(const SceneView& scene, const Iso3& pose, const CameraIntrinsics& intrinsics,
                   Image& out);

  RenderOptions& options() { return options_; }

 private:
  struct Target;
  Target& target_for(int width, int height);
  Renderer& renderer_;
  RenderOptions options_;
  std::vector<std::unique_ptr<Target>> targets_;  // one per size rendered (at most a few)
};

}  // namespace periskin
