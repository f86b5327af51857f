#include "physics/physics_object.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "core/error.h"
#include "support/test_support.h"

namespace periskin {
namespace {

constexpr ObjectShape kShapes[] = {ObjectShape::Sphere, ObjectShape::Cube, ObjectShape::Toy};

// Farthest point of a primitive from the object origin, and the nearest point of its
// surface (for the inner radius), sampled over its surface.
double farthest(const ObjectPrimitive& p) {
  double best = 0;
  for (int i = -4; i <= 4; ++i)
    for (int j = -4; j <= 4; ++j)
      for (int k = -4; k <= 4; ++k) {
        Vec3 l(i / 4.0, j / 4.0, k / 4.0);
        Vec3 local;
        switch (p.kind) {
          case BodyShape::Kind::Sphere:
            if (l.norm() == 0) continue;
            local = l.normalized() * p.size.x();
            break;
          case BodyShape::Kind::Box:
            local = 0.5 * l.cwiseProduct(p.size);
            break;
          case BodyShape::Kind::Cylinder: {
            Vec2 xy(l.x(), l.y());
            if (xy.norm() > 0) xy = xy.normalized() * p.size.x();
            local = Vec3(xy.x(), xy.y(), 0.5 * l.z() * p.size.z());
            break;
          }
          default:
            local = Vec3::Zero();
        }
        best = std::max(best, (p.local * local).norm());
      }
  return best;
}

TEST(PhysicsObject, NamesRoundTrip) {
  for (const ObjectShape s : kShapes) {
    EXPECT_EQ(object_shape_from_name(object_shape_name(s)), s);
  }
  EXPECT_FALSE(object_shape_from_name("pyramid").has_value());
}

TEST(PhysicsObject, PrimitivesFitTheirBoundingRadius) {
  for (const ObjectShape s : kShapes) {
    for (const double size : {0.01, 0.05}) {
      const std::vector<ObjectPrimitive> prims = object_primitives(s, size);
      ASSERT_FALSE(prims.empty());
      double reach = 0;
      for (const ObjectPrimitive& p : prims) reach = std::max(reach, farthest(p));
      // The bounding radius is tight: the farthest sampled point reaches it.
      EXPECT_LE(reach, object_bounding_radius(s, size) * (1 + 1e-9)) << object_shape_name(s);
      EXPECT_GE(reach, object_bounding_radius(s, size) * 0.98) << object_shape_name(s);
      EXPECT_GT(object_inner_radius(s, size), 0);
      EXPECT_LE(object_inner_radius(s, size), object_bounding_radius(s, size));
      EXPECT_GT(object_curvature_radius(s, size), 0);
    }
  }
}

TEST(PhysicsObject, ToyIsADumbbellAlongX) {
  const std::vector<ObjectPrimitive> p = object_primitives(ObjectShape::Toy, 0.05);
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[0].kind, BodyShape::Kind::Sphere);
  EXPECT_EQ(p[1].kind, BodyShape::Kind::Sphere);
  EXPECT_EQ(p[2].kind, BodyShape::Kind::Cylinder);
  EXPECT_NEAR(p[0].local.translation().x(), -p[1].local.translation().x(), 1e-15);
  EXPECT_GT(std::abs(p[0].local.translation().x()), 0.01);
  EXPECT_TRUE((p[2].local.linear().col(2)).isApprox(Vec3::UnitX()));  // the bar's axis
  EXPECT_NEAR(object_curvature_radius(ObjectShape::Toy, 0.05), p[0].size.x(), 1e-15);
}

std::string field_of(const std::function<void()>& f) {
  return testing::error_field(f, "(valid)");
}

TEST(PhysicsObject, ValidationNamesTheField) {
  const ObjectSpec good;
  EXPECT_EQ(field_of([&] { validate_object_spec(good); }), "(valid)");
  const double nan = std::nan("");
  struct Case {
    std::function<void(ObjectSpec&)> spoil;
    const char* field;
  };
  const Case cases[] = {
      {[&](ObjectSpec& s) { s.size = nan; }, "object.size"},
      {[](ObjectSpec& s) { s.size = kMinObjectSize / 2; }, "object.size"},
      {[](ObjectSpec& s) { s.size = kMaxObjectSize * 2; }, "object.size"},
      {[](ObjectSpec& s) { s.mass = -1; }, "object.mass"},
      {[](ObjectSpec& s) { s.mass = kMaxObjectMass * 10; }, "object.mass"},
      {[](ObjectSpec& s) { s.color.x() = 2; }, "object.color"},
      {[&](ObjectSpec& s) { s.pose.translation().z() = nan; }, "object.pose"},
      {[](ObjectSpec& s) { s.pose.linear() = Vec3(1, 1, -1).asDiagonal(); }, "object.pose"},
      {[](ObjectSpec& s) { s.linear_velocity = Vec3(kMaxObjectSpeed, 1, 0); },
       "object.linear_velocity"},
      {[&](ObjectSpec& s) { s.angular_velocity.y() = nan; }, "object.angular_velocity"},
      {[](ObjectSpec& s) { s.friction = -0.1; }, "object.friction"},
      {[](ObjectSpec& s) { s.restitution = 1.5; }, "object.restitution"},
      {[](ObjectSpec& s) { s.rolling_friction = 1; }, "object.rolling_friction"},
  };
  for (const Case& c : cases) {
    ObjectSpec s;
    c.spoil(s);
    EXPECT_EQ(field_of([&] { validate_object_spec(s); }), c.field);
  }
  EXPECT_EQ(field_of([] { validate_velocity(Vec3(0, 0, 3), 2.0, "x.v"); }), "x.v");
  EXPECT_EQ(field_of([] { validate_velocity(Vec3(0, 0, 1), 2.0, "x.v"); }), "(valid)");
}

}  // namespace
}  // namespace periskin
