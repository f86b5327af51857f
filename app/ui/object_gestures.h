// The geometry behind the mouse gestures on objects, kept apart from ImGui so
// that it can be tested alone:
//   throw  from the camera toward the taxel under the pointer, else toward the
//          point of the pointer's ray closest to the robot;
//   drag   the grabbed object follows the pointer on the plane through it that
//          faces the camera.
#pragma once

#include <optional>

#include "render/camera.h"
#include "sim/object_movers.h"
#include "sim/view_builder.h"
#include "sim/world.h"

namespace periskin::app {

// Where a throw along `ray` aims: the visible taxel the ray meets (pick_taxel), else
// the point of the ray closest to the robot (to the nearest link origin).
Vec3 throw_target(const World& world, const ViewOptions& view, const Ray& ray);

// A throw of `kind` at `speed` from just in front of the camera (so the object is not
// born inside the near clipping plane) to `target`.
ThrowRequest throw_from_camera(const Camera& camera, const ObjectKind& kind, double speed,
                               const Vec3& target);

// The plane through `point` facing the camera (normal toward the eye).
struct DragPlane {
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::UnitX();
};
DragPlane drag_plane(const Camera& camera, const Vec3& point);
// Where `ray` meets the plane; nullopt when it is parallel to it or meets it behind the origin.
std::optional<Vec3> intersect(const DragPlane& plane, const Ray& ray);

}  // namespace periskin::app
