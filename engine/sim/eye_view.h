// What the robot's eyes see, for the host that renders them: the simulation has no
// GL, so when the perception needs a pair of eye images, the perceive stage fills an
// EyeView (the TRUE eye poses, the intrinsics, the solids in front of the eyes) and
// asks the EyeImageSource the host plugged in (render/eye_camera.h's EyeRenderer in
// the window loop, `periskin run` and the GL tests) for the two images. The
// perception then gets them with the BELIEVED eye poses (tick.h: eye_images).
//
// [SECTION] Eye poses
// [SECTION] Eye view and its source
#pragma once

#include <span>

#include "core/camera_intrinsics.h"
#include "core/image.h"
#include "core/math.h"
#include "physics/physics_object.h"
#include "robot/robot_model.h"
#include "sim/scene_view.h"

namespace periskin {

// ---- [SECTION] Eye poses -----------------------------------------------------------------------
// The eye cameras' frames in the root frame (x right, y down, z ahead: the links
// l_eye / r_eye), from a set of link poses: the true ones to render from, the
// believed ones to triangulate with.
struct EyePoses {
  Iso3 left = Iso3::Identity(), right = Iso3::Identity();
};
// Throws Error when the robot has no eye links.
EyePoses eye_poses(const RobotModel& robot, std::span<const Iso3> link_poses);

// ---- [SECTION] Eye view and its source ---------------------------------------------------------
struct EyeView {
  double stamp = 0;          // s, the simulated time the images show
  EyePoses eyes;             // true
  StereoIntrinsics cameras;  // the images are cameras.left/right.width x height
  // The body without its head and eyes (the cameras sit inside it), the simulated
  // objects, the floor; no taxel colours, receptive fields or arrows.
  SceneView scene;
};

// The solids of an EyeView at `link_poses` (true).
SceneView eye_scene(const RobotModel& robot, std::span<const Iso3> link_poses,
                    std::span<const ObjectState> objects);

// Two eye images the source holds (valid and unchanged until its next render_eyes).
struct EyeImagePair {
  const Image& left;
  const Image& right;
};

class EyeImageSource {
 public:
  virtual ~EyeImageSource() = default;
  // Renders both eyes of `view` (each its intrinsics' size) into images it keeps: the pair
  // is rendered 30 times a simulated second, and buffers reused cost no allocation.
  virtual EyeImagePair render_eyes(const EyeView& view) = 0;
};

}  // namespace periskin
