#include "physics/physics_params.h"

#include <cmath>
#include <string>

#include "core/error.h"

namespace periskin {

namespace {

[[noreturn]] void fail(const std::string& field, const std::string& what) {
  throw Error(what, SourceLocation("", 0, 0, "physics." + field));
}

void check_range(const std::string& field, double v, double lo, double hi) {
  if (!std::isfinite(v)) fail(field, "must be a finite number");
  if (v < lo || v > hi)
    fail(field, std::to_string(v) + " is outside [" + std::to_string(lo) + ", " +
                    std::to_string(hi) + "]");
}

}  // namespace

void PhysicsParams::validate() const {
  if (!all_finite(gravity)) fail("gravity", "must be finite");
  if (gravity.norm() > 1000.0) fail("gravity", "is absurd (more than 1000 m/s^2)");
  if (max_objects < 0 || max_objects > 10000)
    fail("max_objects", std::to_string(max_objects) + " is outside [0, 10000]");
  if (solver_iterations < 1 || solver_iterations > 1000)
    fail("solver_iterations", std::to_string(solver_iterations) + " is outside [1, 1000]");
  check_range("world_radius", world_radius, 1.0, 1e4);
  check_range("collision_margin", collision_margin, 1e-5, 0.005);
  check_range("body_friction", body_friction, 0.0, 10.0);
  check_range("body_restitution", body_restitution, 0.0, 1.0);
  check_range("floor_friction", floor_friction, 0.0, 10.0);
  check_range("floor_restitution", floor_restitution, 0.0, 1.0);
  check_range("skin_compliance", skin_compliance, 0.0, 0.05);
  check_range("min_patch_radius", min_patch_radius, 1e-4, 0.2);
  check_range("max_patch_radius", max_patch_radius, 1e-4, 0.2);
  if (max_patch_radius < min_patch_radius)
    fail("max_patch_radius", "is smaller than min_patch_radius");
  check_range("full_scale_force", full_scale_force, 1e-3, 1e4);
}

}  // namespace periskin
