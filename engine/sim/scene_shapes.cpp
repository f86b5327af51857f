#include "sim/scene_shapes.h"

#include <algorithm>

namespace periskin {

namespace {
ViewShape::Kind view_kind(BodyShape::Kind k) {
  switch (k) {
    case BodyShape::Kind::Box:
      return ViewShape::Kind::Box;
    case BodyShape::Kind::Cylinder:
      return ViewShape::Kind::Cylinder;
    case BodyShape::Kind::Sphere:
      return ViewShape::Kind::Sphere;
    case BodyShape::Kind::Capsule:
      return ViewShape::Kind::Capsule;
    case BodyShape::Kind::Ellipsoid:
      return ViewShape::Kind::Ellipsoid;
  }
  return ViewShape::Kind::Box;
}
}  // namespace

void add_body_shapes(const RobotModel& robot, std::span<const Iso3> link_poses, SceneView& view,
                     std::span<const int> skipped_links) {
  const auto& shapes = robot.shapes();
  view.shapes.reserve(view.shapes.size() + shapes.size());
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    const BodyShape& s = shapes[i];
    if (std::find(skipped_links.begin(), skipped_links.end(), s.link) != skipped_links.end())
      continue;
    ViewShape v;
    v.kind = view_kind(s.kind);
    v.pose = link_poses[static_cast<std::size_t>(s.link)] * s.local;
    v.size = s.size;
    v.color = s.color;
    v.pick_id = static_cast<int>(i);
    view.shapes.push_back(v);
  }
}

void add_object_shapes(std::span<const ObjectState> objects, SceneView& view) {
  for (const ObjectState& o : objects) {
    for (const ObjectPrimitive& prim : object_primitives(o.shape, o.size)) {
      ViewShape v;
      v.kind = view_kind(prim.kind);
      v.pose = o.pose * prim.local;
      v.size = prim.size;
      v.color = o.color;
      v.pick_id = kObjectPickBase + o.id;
      view.shapes.push_back(v);
    }
  }
}

}  // namespace periskin
