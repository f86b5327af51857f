#include "physics/physics_params.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "core/error.h"

namespace periskin {
namespace {

std::string field_of(const PhysicsParams& p) {
  try {
    p.validate();
  } catch (const Error& e) {
    return e.where().field;
  }
  return "(valid)";
}

TEST(PhysicsParams, DefaultsAreValidAndMatchTheDocumentedModel) {
  const PhysicsParams p;
  EXPECT_EQ(field_of(p), "(valid)");
  EXPECT_EQ(p.max_objects, 64);
  EXPECT_LT(p.gravity.z(), 0);
  EXPECT_LE(p.min_patch_radius, p.max_patch_radius);
}

TEST(PhysicsParams, EachBadFieldIsNamed) {
  const double nan = std::nan("");
  struct Case {
    std::function<void(PhysicsParams&)> spoil;
    const char* field;
  };
  const Case cases[] = {
      {[&](PhysicsParams& p) { p.gravity.x() = nan; }, "physics.gravity"},
      {[](PhysicsParams& p) { p.gravity.z() = -1e5; }, "physics.gravity"},
      {[](PhysicsParams& p) { p.max_objects = -1; }, "physics.max_objects"},
      {[](PhysicsParams& p) { p.max_objects = 1000000; }, "physics.max_objects"},
      {[](PhysicsParams& p) { p.solver_iterations = 0; }, "physics.solver_iterations"},
      {[&](PhysicsParams& p) { p.world_radius = nan; }, "physics.world_radius"},
      {[](PhysicsParams& p) { p.collision_margin = 0.5; }, "physics.collision_margin"},
      {[](PhysicsParams& p) { p.body_friction = -1; }, "physics.body_friction"},
      {[](PhysicsParams& p) { p.body_restitution = 2; }, "physics.body_restitution"},
      {[](PhysicsParams& p) { p.floor_friction = 1e9; }, "physics.floor_friction"},
      {[](PhysicsParams& p) { p.floor_restitution = -0.1; }, "physics.floor_restitution"},
      {[&](PhysicsParams& p) { p.skin_compliance = nan; }, "physics.skin_compliance"},
      {[](PhysicsParams& p) { p.min_patch_radius = 0; }, "physics.min_patch_radius"},
      {[](PhysicsParams& p) { p.max_patch_radius = 0.005; }, "physics.max_patch_radius"},
      {[](PhysicsParams& p) { p.full_scale_force = 0; }, "physics.full_scale_force"},
  };
  for (const Case& c : cases) {
    PhysicsParams p;
    c.spoil(p);
    EXPECT_EQ(field_of(p), c.field);
  }
}

TEST(PhysicsParams, TheMessageSaysWhatIsWrong) {
  PhysicsParams p;
  p.max_objects = -5;
  try {
    p.validate();
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("-5"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("physics.max_objects"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace periskin
