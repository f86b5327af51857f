#include "eye_rig.h"

#include <memory>

#include "control/gaze_controller.h"
#include "render/gl_fixture.h"

namespace periskin::testing {

EyeRig::EyeRig() : q(robot.home()) {}

void EyeRig::fixate(const Vec3& target) {
  q = solve_fixation(robot, q, target).q;
}

Iso3 EyeRig::eye_pose(Side side) const {
  const int link = *robot.link_index(side == Side::Left ? "l_eye" : "r_eye");
  return robot.link_poses(q)[static_cast<std::size_t>(link)];
}

SceneView EyeRig::scene() const {
  SceneView view;
  view.floor_z = -robot.root_height();
  const std::vector<Iso3> poses = robot.link_poses(q);
  const int head = *robot.link_index("head");
  const int left_eye = *robot.link_index("l_eye"), right_eye = *robot.link_index("r_eye");
  for (const BodyShape& s : robot.shapes()) {
    if (s.link == head || s.link == left_eye || s.link == right_eye) continue;
    ViewShape v;
    v.kind = static_cast<ViewShape::Kind>(static_cast<int>(s.kind));
    v.pose = poses[static_cast<std::size_t>(s.link)] * s.local;
    v.size = s.size;
    v.color = s.color;
    view.shapes.push_back(v);
  }
  for (const RigSphere& s : spheres) {
    ViewShape v;
    v.kind = ViewShape::Kind::Sphere;
    v.pose = Iso3(Eigen::Translation3d(s.centre));
    v.size = Vec3(s.radius, s.radius, s.radius);
    v.color = s.colour;
    view.shapes.push_back(v);
  }
  for (const RigCube& c : cubes) {
    ViewShape v;
    v.kind = ViewShape::Kind::Box;
    v.pose = c.pose;
    v.size = Vec3(c.side, c.side, c.side);
    v.color = c.colour;
    view.shapes.push_back(v);
  }
  return view;
}

EyeRenderer& EyeRig::renderer() {
  static std::unique_ptr<EyeRenderer> eyes;
  if (!eyes) eyes = std::make_unique<EyeRenderer>(shared_renderer());
  headless_context();
  return *eyes;
}

EyeRig::Pair EyeRig::render() {
  const SceneView view = scene();
  EyeRenderer& r = renderer();
  Pair p;
  p.left = r.render(view, eye_pose(Side::Left), intrinsics);
  p.right = r.render(view, eye_pose(Side::Right), intrinsics);
  return p;
}

EyeRig::Pair EyeRig::observe(StereoPipeline& pipeline, double time) {
  return observe(pipeline, time, eye_pose(Side::Left), eye_pose(Side::Right));
}

EyeRig::Pair EyeRig::observe(StereoPipeline& pipeline, double time, const Iso3& believed_left,
                             const Iso3& believed_right) {
  Pair p = render();
  pipeline.process(time, {&p.left, believed_left, intrinsics},
                   {&p.right, believed_right, intrinsics});
  return p;
}

}  // namespace periskin::testing
