#include "sim/view_builder.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace periskin {

ViewOptions ViewOptions::from_scene(const SceneDescription& scene) {
  ViewOptions o;
  o.visible_parts.insert(scene.skin.visible.begin(), scene.skin.visible.end());
  o.show_floor = scene.view.floor;
  o.show_receptive_fields = scene.skin.show_receptive_fields;
  o.selected = scene.skin.selected;
  o.receptive_field.params = scene.pps;
  return o;
}

namespace {
// A cylinder as a cone whose apex is far away (ViewCone has no cylinders of its own).
constexpr double kFarApex = 50.0;  // m
}  // namespace

std::vector<ViewCone> receptive_field_cones(const ReceptiveField& field, const Vec3& position,
                                            const Vec3& normal) {
  std::vector<ViewCone> cones;
  const RfGeometry& g = field.geometry();
  const double top = field.height_above();
  const auto cone = [&](double apex_below, double half_angle, double from, double to) {
    ViewCone c;
    c.apex = (position - normal * apex_below).cast<float>();
    c.axis = normal.cast<float>();
    c.start = static_cast<float>(apex_below + from);
    c.length = static_cast<float>(apex_below + to);
    c.half_angle = static_cast<float>(half_angle);
    cones.push_back(c);
  };
  switch (g.preset) {
    case RfPreset::Custom:
      cone(g.custom.apex_offset, g.custom.half_angle, 0.0, top);
      break;
    case RfPreset::Later:
      cone(g.apex_offset, std::atan(g.tan_half), 0.0, top);
      break;
    case RfPreset::Original: {
      const double h = std::min(g.original.cyl_height, top), r = std::sqrt(g.original.cyl_r2);
      // The cylinder from its top down to the skin, so that its flat end lies on the skin.
      ViewCone c;
      c.apex = (position + normal * (h + kFarApex)).cast<float>();
      c.axis = (-normal).cast<float>();
      c.start = static_cast<float>(kFarApex);
      c.length = static_cast<float>(kFarApex + h);
      c.half_angle = static_cast<float>(std::atan(r / (kFarApex + h)));
      cones.push_back(c);
      cone(0.0, std::atan(std::sqrt(g.original.cone_slope2)), h, top);  // 50 degrees from the normal
      break;
    }
  }
  return cones;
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

Vec4f taxel_colour_high_contrast(double activation, double pressure) {
  const Vec4f idle(0.16f, 0.17f, 0.19f, 1.0f);
  const Vec4f bright_green(0.55f, 1.0f, 0.45f, 1.0f);
  if (pressure > 0) return Vec4f(0.80f, 0.05f, 0.05f, 1.0f);
  const float t = static_cast<float>(std::clamp(activation, 0.0, 1.0));
  return idle + (bright_green - idle) * t;
}

Vec4f touch_ring_colour() {
  return Vec4f(1.0f, 1.0f, 1.0f, 1.0f);
}

Vec4f selection_ring_colour() {
  return Vec4f(1.0f, 0.80f, 0.18f, 1.0f);
}

Vec4f voter_ring_colour() {
  return Vec4f(0.20f, 0.90f, 1.0f, 1.0f);
}

Vec4f control_arrow_colour(ControlMode mode) {
  return mode == ControlMode::Reach ? Vec4f(0.25f, 0.50f, 1.0f, 1.0f)
                                    : Vec4f(0.95f, 0.25f, 0.85f, 1.0f);
}

namespace {
bool is_selected(const ViewOptions& o, SkinPartId part, int slot) {
  return std::find(o.selected.begin(), o.selected.end(), TaxelRef{part, slot}) != o.selected.end();
}

bool control_shown(const World& world, const ViewOptions& o) {
  return o.show_control && world.controller().mode() != ControlMode::Off;
}

// The slots of the taxels that voted this tick (sorted), or none when the controller
// is off, nothing voted, or the leading part is not `part_index`.
std::vector<int> voter_slots(const World& world, const ViewOptions& o, std::size_t part_index) {
  const AvoidReachStatus& st = world.controller().status();
  if (!control_shown(world, o) || st.voters <= 0 || st.active_part < 0 ||
      static_cast<std::size_t>(st.active_part) != part_index)
    return {};
  std::vector<int> slots = st.voting_ids;
  std::sort(slots.begin(), slots.end());
  return slots;
}

// P and the commanded direction while the controller moves (or a part votes), always on
// the outer side of the skin so that the body never hides it: reaching, from P along +N
// (toward the object); avoiding, along -N with its head at P (the push that P obeys; an
// arrow from P along -N would run inside the limb). Translucent when no velocity is
// commanded (e.g. the motion stopped at the maximum distance from home).
void add_control_arrow(const World& world, const ViewOptions& o, SceneView& view) {
  const AvoidReachStatus& st = world.controller().status();
  if (!control_shown(world, o) || st.active_part < 0) return;
  if (st.voters <= 0 && st.phase != ControlPhase::Moving) return;
  const double n = st.normal.norm();
  if (!st.point.allFinite() || !std::isfinite(n) || n < 1e-9) return;
  if (!std::isfinite(o.control_arrow_length) || o.control_arrow_length <= 0) return;
  const Vec3 outward = st.point + st.normal / n * o.control_arrow_length;
  const bool reach = world.controller().mode() == ControlMode::Reach;
  ViewArrow a;
  a.from = (reach ? st.point : outward).cast<float>();
  a.to = (reach ? outward : st.point).cast<float>();
  a.radius = 0.0035f;
  a.color = control_arrow_colour(world.controller().mode());
  if (st.cartesian_velocity.isZero()) a.color.w() = 0.45f;
  view.arrows.push_back(a);
}
}  // namespace

SceneView build_scene_view(const World& world, const ViewOptions& options) {
  SceneView view;
  view.show_floor = options.show_floor;
  view.floor_z = -world.robot().root_height();

  if (options.show_body) add_body_shapes(world.robot(), world.link_poses(), view);
  // Objects, drawn from the same primitives they collide with.
  add_object_shapes(world.objects(), view);

  const auto& parts = world.skin().parts();
  const auto& state = world.skin_state();
  for (std::size_t p = 0; p < parts.size(); ++p) {
    const SkinPart& part = parts[p];
    const bool visible = options.show_taxels && options.visible_parts.count(part.id);
    const Iso3& pose = world.part_pose(part);
    const std::vector<int> voters = visible ? voter_slots(world, options, p) : std::vector<int>{};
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
        const double activation = state[p].activation[slot], pressure = state[p].pressure[slot];
        vt.color = options.high_contrast ? taxel_colour_high_contrast(activation, pressure)
                                         : taxel_colour(activation, pressure);
        vt.radius = options.taxel_radius;
        vt.highlighted = selected;
        if (options.high_contrast && !selected && pressure > 0) {
          vt.highlighted = true;
          vt.ring_color = touch_ring_colour();
        }
        if (!selected && std::binary_search(voters.begin(), voters.end(), t.slot)) {
          vt.highlighted = true;
          vt.ring_color = voter_ring_colour();
        }
        view.taxels.push_back(vt);
      }
      if (selected && options.show_receptive_fields) {
        // The field is where the robot believes the taxel is (the peripersonal space's):
        // on the taxel itself, or with the paper's fields on its module's centre.
        const Iso3& believed = world.believed().part_pose(p);
        Vec3 rf_pos = believed * t.position;
        Vec3 rf_nrm = (believed.linear() * t.normal).normalized();
        const int centre = world.pps().part(p).representation_of_slot(t.slot);
        if (world.pps().params().fields == TaxelFields::Virtual && centre >= 0) {
          const TaxelPose& v = world.pps().virtual_poses(p)[static_cast<std::size_t>(centre)];
          rf_pos = v.position;
          rf_nrm = v.normal.normalized();
        }
        const ReceptiveField field(options.receptive_field.params);
        for (const ViewCone& c : receptive_field_cones(field, rf_pos, rf_nrm)) view.cones.push_back(c);
      }
    }
  }
  add_control_arrow(world, options, view);
  GhostView ghosts;
  ghosts.body = options.show_body;
  ghosts.taxel_parts = options.show_taxels ? &options.visible_parts : nullptr;
  ghosts.taxel_radius = options.taxel_radius;
  add_ghosts(world, options.ghosts, ghosts, view);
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
