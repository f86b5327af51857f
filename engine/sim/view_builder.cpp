#include "sim/view_builder.h"

#include <algorithm>
#include <limits>

namespace periskin {

ViewOptions ViewOptions::from_scene(const SceneDescription& scene) {
  ViewOptions o;
  o.visible_parts.insert(scene.skin.visible.begin(), scene.skin.visible.end());
  o.show_floor = scene.view.floor;
  o.show_receptive_fields = scene.skin.show_receptive_fields;
  o.selected = scene.skin.selected;
  return o;
}

Vec4f taxel_colour(double activation, double pressure) {
  const Vec4f idle(0.52f, 0.53f, 0.55f, 1.0f);
  const Vec4f green(0.10f, 0.85f, 0.25f, 1.0f);
  const Vec4f red(0.92f, 0.10f, 0.08f, 1.0f);
  if (pressure > 0) {
    const float t = static_cast<float>(std::clamp(0.45 + pressure / 255.0, 0.0, 1.0));
    return idle + (red - idle) * t;
  }
  const float t = static_cast<float>(std::clamp(activation, 0.0, 1.0));
  return idle + (green - idle) * t;
}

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

bool is_selected(const ViewOptions& o, SkinPartId part, int slot) {
  return std::find(o.selected.begin(), o.selected.end(), TaxelRef{part, slot}) != o.selected.end();
}
}  // namespace

SceneView build_scene_view(const World& world, const ViewOptions& options) {
  SceneView view;
  view.show_floor = options.show_floor;
  view.floor_z = -world.robot().root_height();

  if (options.show_body) {
    const auto& shapes = world.robot().shapes();
    view.shapes.reserve(shapes.size());
    for (std::size_t i = 0; i < shapes.size(); ++i) {
      const BodyShape& s = shapes[i];
      ViewShape v;
      v.kind = view_kind(s.kind);
      v.pose = world.link_pose(s.link) * s.local;
      v.size = s.size;
      v.color = s.color;
      v.pick_id = static_cast<int>(i);
      view.shapes.push_back(v);
    }
  }

  // Objects, drawn from the same primitives they collide with.
  for (const ObjectState& o : world.objects()) {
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

  const auto& parts = world.skin().parts();
  const auto& state = world.skin_state();
  for (std::size_t p = 0; p < parts.size(); ++p) {
    const SkinPart& part = parts[p];
    const bool visible = options.show_taxels && options.visible_parts.count(part.id);
    const Iso3& pose = world.part_pose(part);
    for (const Taxel& t : part.taxels) {
      const bool selected = is_selected(options, part.id, t.slot);
      if (!visible && !selected) continue;
      const auto slot = static_cast<std::size_t>(t.slot);
      const Vec3 pos = pose * t.position;
      const Vec3 nrm = (pose.linear() * t.normal).normalized();
      if (visible) {
        ViewTaxel vt;
        vt.position = pos.cast<float>();
        vt.normal = nrm.cast<float>();
        vt.color = taxel_colour(state[p].activation[slot], state[p].pressure[slot]);
        vt.radius = options.taxel_radius;
        vt.highlighted = selected;
        view.taxels.push_back(vt);
      }
      if (selected && options.show_receptive_fields) {
        const auto& rf = options.receptive_field;
        ViewCone c;
        c.apex = (pos - nrm * rf.apex_offset).cast<float>();
        c.axis = nrm.cast<float>();
        c.start = static_cast<float>(rf.apex_offset);
        c.length = static_cast<float>(rf.apex_offset + rf.extent);
        c.half_angle = static_cast<float>(rf.half_angle);
        view.cones.push_back(c);
      }
    }
  }
  return view;
}

std::optional<TaxelRef> pick_taxel(const World& world, const ViewOptions& options,
                                   const Vec3& origin, const Vec3& direction, double tolerance) {
  const Vec3 dir = direction.normalized();
  double best_t = std::numeric_limits<double>::infinity();
  std::optional<TaxelRef> best;
  for (const SkinPart& part : world.skin().parts()) {
    if (!options.visible_parts.count(part.id)) continue;
    const Iso3& pose = world.part_pose(part);
    for (const Taxel& t : part.taxels) {
      const Vec3 p = pose * t.position;
      const Vec3 n = pose.linear() * t.normal;
      if (n.dot(dir) >= 0) continue;  // facing away from the viewer
      const double along = (p - origin).dot(dir);
      if (along <= 0 || along >= best_t) continue;
      const double perp = ((p - origin) - along * dir).norm();
      if (perp <= tolerance) {
        best_t = along;
        best = TaxelRef{part.id, t.slot};
      }
    }
  }
  return best;
}

}  // namespace periskin
