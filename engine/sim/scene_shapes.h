// The solids of a SceneView: the body's shapes at a set of link poses and the
// simulated objects from the primitives they collide with. The 3D view and the
// robot's eyes draw the same solids (the eyes without their own head).
#pragma once

#include <span>

#include "core/math.h"
#include "physics/physics_object.h"
#include "robot/robot_model.h"
#include "sim/scene_view.h"

namespace periskin {

// ViewShape::pick_id of objects: kObjectPickBase + object id (body shapes use their index).
inline constexpr int kObjectPickBase = 1 << 20;

// Every body shape at `link_poses` (RobotModel::link_poses order), except those on
// `skipped_links`.
void add_body_shapes(const RobotModel& robot, std::span<const Iso3> link_poses, SceneView& view,
                     std::span<const int> skipped_links = {});
void add_object_shapes(std::span<const ObjectState> objects, SceneView& view);

}  // namespace periskin
