// For the GL tests and benchmarks of the stereo pipeline: the iCub's body and a
// few coloured spheres and cubes, seen by its two eye cameras (EyeRenderer) from the TRUE
// eye poses of RobotModel's eye chains, with a stereo pipeline fed by the
// believed ones (exact unless a test perturbs them).
#pragma once

#include <vector>

#include "core/camera_intrinsics.h"
#include "core/image.h"
#include "perception/stereo_pipeline.h"
#include "render/eye_camera.h"
#include "robot/robot_model.h"
#include "sim/scene_view.h"

namespace periskin::testing {

struct RigSphere {
  Vec3 centre = Vec3::Zero();  // root frame, m
  double radius = 0.03;
  Vec4f colour = Vec4f(0.95f, 0.55f, 0.1f, 1.0f);  // the scenes' orange ball
};

// A cube (the scenes' cube: a box with equal sides), turned by `pose`'s rotation.
struct RigCube {
  Iso3 pose = Iso3::Identity();  // root frame, m: the centre and the faces' orientation
  double side = 0.035;
  Vec4f colour = Vec4f(0.85f, 0.2f, 0.2f, 1.0f);  // the demos' red cube
};

class EyeRig {
 public:
  EyeRig();  // home posture, head and eyes straight ahead; the process's headless GL context

  RobotModel robot = RobotModel::icub_v2();
  JointVector q;
  std::vector<RigSphere> spheres;
  std::vector<RigCube> cubes;
  CameraIntrinsics intrinsics;

  // Head and eyes (tilt, version, vergence) fixating `target` (solve_fixation).
  void fixate(const Vec3& target);
  // The true eye pose (camera frame in the root frame) at q.
  Iso3 eye_pose(Side side) const;
  // The body without its own head (the cameras sit inside it), the spheres, the cubes, the
  // floor.
  SceneView scene() const;
  struct Pair {
    Image left, right;
  };
  Pair render();
  // Renders the pair and hands it to `pipeline` with the true poses as beliefs, or with
  // the given believed poses.
  Pair observe(StereoPipeline& pipeline, double time);
  Pair observe(StereoPipeline& pipeline, double time, const Iso3& believed_left,
               const Iso3& believed_right);

 private:
  EyeRenderer& renderer();
};

}  // namespace periskin::testing
