#include "physics/bullet_shapes.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"

namespace periskin {
namespace {

using Kind = BodyShape::Kind;

// Farthest reach of a Bullet shape (margin included) along a local direction.
double reach(const btCollisionShape& shape, const Vec3& dir) {
  const auto& convex = static_cast<const btConvexShape&>(shape);
  return to_eigen(convex.localGetSupportingVertex(to_bt(dir))).dot(dir);
}

TEST(BulletShapes, PosesRoundTrip) {
  Iso3 pose = Iso3::Identity();
  pose.linear() = Eigen::AngleAxisd(0.7, Vec3(1, -2, 0.5).normalized()).matrix();
  pose.translation() = Vec3(0.1, -0.2, 0.3);
  const Iso3 back = to_eigen(to_bt(pose));
  EXPECT_TRUE(back.isApprox(pose, 1e-15));
  const Vec3 p(0.3, 0.2, -0.1);
  EXPECT_TRUE(to_eigen(to_bt(pose) * to_bt(p)).isApprox(pose * p, 1e-15));
}

TEST(BulletShapes, OuterSurfaceMatchesTheNominalSize) {
  const double margin = 0.001;
  struct Case {
    Kind kind;
    Vec3 size;
    Vec3 dir;
    double expected;  // nominal reach along dir
  };
  const Case cases[] = {
      {Kind::Box, Vec3(0.069, 0.065, 0.022), Vec3::UnitZ(), 0.011},
      {Kind::Box, Vec3(0.069, 0.065, 0.022), Vec3::UnitX(), 0.0345},
      {Kind::Cylinder, Vec3(0.03, 0.03, 0.1), Vec3::UnitX(), 0.03},
      {Kind::Cylinder, Vec3(0.03, 0.03, 0.1), Vec3::UnitZ(), 0.05},
      {Kind::Sphere, Vec3(0.02, 0, 0), Vec3(1, 1, 1).normalized(), 0.02},
      {Kind::Capsule, Vec3(0.0068, 0.0068, 0.02), Vec3::UnitZ(), 0.0168},
      {Kind::Capsule, Vec3(0.0068, 0.0068, 0.02), Vec3::UnitY(), 0.0068},
      {Kind::Ellipsoid, Vec3(0.062, 0.058, 0.05), Vec3::UnitX(), 0.062},
      {Kind::Ellipsoid, Vec3(0.062, 0.058, 0.05), Vec3::UnitZ(), 0.05},
  };
  for (const Case& c : cases) {
    const auto shape = make_primitive_shape(c.kind, c.size, margin);
    ASSERT_TRUE(shape->isConvex());
    EXPECT_NEAR(reach(*shape, c.dir), c.expected, 0.0005)
        << static_cast<int>(c.kind) << " along " << c.dir.transpose();
  }
}

TEST(BulletShapes, TaperedCylinderIsAHullWithBothRadii) {
  // The forearm cover: r 4.2 cm at -z, 3.3 cm at +z, 14 cm long.
  const double margin = 0.001;
  const auto shape = make_primitive_shape(Kind::Cylinder, Vec3(0.042, 0.033, 0.14), margin);
  ASSERT_EQ(shape->getShapeType(), CONVEX_HULL_SHAPE_PROXYTYPE);
  const auto& hull = static_cast<const btConvexHullShape&>(*shape);
  ASSERT_EQ(hull.getNumPoints(), 2 * kHullSegments);
  for (int i = 0; i < hull.getNumPoints(); ++i) {
    const Vec3 p = to_eigen(hull.getUnscaledPoints()[i]);
    // Points plus Bullet's margin lie on the nominal surface.
    const double nominal = p.z() < 0 ? 0.042 : 0.033;
    EXPECT_NEAR(p.head<2>().norm() + margin, nominal, 1e-12) << i;
    EXPECT_NEAR(std::abs(p.z()) + margin, 0.07, 1e-12) << i;
  }
  EXPECT_NEAR(reach(*shape, Vec3::UnitX()), 0.042, 0.0005);
  EXPECT_NEAR(reach(*shape, Vec3::UnitZ()), 0.07, 0.0005);
}

TEST(BulletShapes, BadSizesAreErrors) {
  for (const Kind k : {Kind::Box, Kind::Cylinder, Kind::Sphere, Kind::Capsule, Kind::Ellipsoid}) {
    EXPECT_THROW(make_primitive_shape(k, Vec3(-0.1, 0.1, 0.1), 0.001), Error);
    EXPECT_THROW(make_primitive_shape(k, Vec3(std::nan(""), 0.1, 0.1), 0.001), Error);
  }
  EXPECT_THROW(make_primitive_shape(Kind::Box, Vec3(0.1, 0, 0.1), 0.001), Error);
}

}  // namespace
}  // namespace periskin
