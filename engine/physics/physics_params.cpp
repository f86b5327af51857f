#include "physics/physics_params.h"

#include "core/limits.h"
#include "core/validation.h"

namespace periskin {

void PhysicsParams::validate() const {
  const FieldCheck check("physics");
  check.finite("gravity", gravity);
  check.require(gravity.norm() <= 1000.0, "gravity", "is absurd (more than 1000 m/s^2)");
  check.count("max_objects", max_objects, 0, limits::kMaxObjects);
  check.count("solver_iterations", solver_iterations, 1, 1000);
  check.in_range("world_radius", world_radius, Interval::closed(1.0, 1e4), "m");
  check.in_range("collision_margin", collision_margin, Interval::closed(1e-5, 0.005), "m");
  check.in_range("body_friction", body_friction, Interval::closed(0.0, 10.0));
  check.in_range("body_restitution", body_restitution, Interval::closed(0.0, 1.0));
  check.in_range("floor_friction", floor_friction, Interval::closed(0.0, 10.0));
  check.in_range("floor_restitution", floor_restitution, Interval::closed(0.0, 1.0));
  check.in_range("skin_compliance", skin_compliance, Interval::closed(0.0, 0.05), "m");
  check.in_range("min_patch_radius", min_patch_radius, Interval::closed(1e-4, 0.2), "m");
  check.in_range("max_patch_radius", max_patch_radius, Interval::closed(1e-4, 0.2), "m");
  check.require(max_patch_radius >= min_patch_radius, "max_patch_radius",
                "is smaller than min_patch_radius");
  check.in_range("full_scale_force", full_scale_force, Interval::closed(1e-3, 1e4), "N");
}

}  // namespace periskin
