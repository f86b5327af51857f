#include "sim/eye_view.h"

#include <array>
#include <string>

#include "core/error.h"
#include "sim/scene_shapes.h"

namespace periskin {

namespace {
int link_of(const RobotModel& robot, const char* name) {
  const auto index = robot.link_index(name);
  if (!index) throw Error(std::string("the robot has no eye link ") + name);
  return *index;
}
}  // namespace

EyePoses eye_poses(const RobotModel& robot, std::span<const Iso3> link_poses) {
  return {link_poses[static_cast<std::size_t>(link_of(robot, "l_eye"))],
          link_poses[static_cast<std::size_t>(link_of(robot, "r_eye"))]};
}

SceneView eye_scene(const RobotModel& robot, std::span<const Iso3> link_poses,
                    std::span<const ObjectState> objects) {
  SceneView view;
  view.floor_z = -robot.root_height();
  const std::array<int, 3> own_head = {link_of(robot, "head"), link_of(robot, "l_eye"),
                                       link_of(robot, "r_eye")};
  add_body_shapes(robot, link_poses, view, own_head);
  add_object_shapes(objects, view);
  return view;
}

}  // namespace periskin
