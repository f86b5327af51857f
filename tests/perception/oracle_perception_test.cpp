#include "perception/oracle_perception.h"

#include <gtest/gtest.h>

namespace periskin {
namespace {

std::vector<TrueObject> one_cube() {
  const ObjectSurface cube = ObjectSurface::box(Vec3::Constant(0.02), Mat3::Identity());
  return {TrueObject(4, Vec3(0.1, 0.2, 0.3), Vec3(0, 0, -0.1), cube.bounding_radius(), cube)};
}

TEST(OraclePerception, ReportsTheShapeWhenItIsKnown) {
  OraclePerception oracle;
  Rng rng(1);
  oracle.update(0.0, one_cube(), rng);
  ASSERT_EQ(oracle.objects().size(), 1u);
  const TrackedObject& o = oracle.objects()[0];
  EXPECT_EQ(o.id, 4);
  EXPECT_EQ(o.surface.kind, ObjectSurface::Kind::Box);
  EXPECT_NEAR(o.radius, 0.02 * std::sqrt(3.0), 1e-12);
}

TEST(OraclePerception, RadiusOnlyOrNothing) {
  OracleParams p;
  p.shape_known = false;
  Rng rng(1);
  OraclePerception radius_only(p);
  radius_only.update(0.0, one_cube(), rng);
  EXPECT_FALSE(radius_only.objects()[0].surface.known());
  EXPECT_GT(radius_only.objects()[0].radius, 0.0);
  p.shape_known = true;
  p.radius_known = false;  // as the original's visual events: radius -1, no shape
  OraclePerception nothing(p);
  nothing.update(0.0, one_cube(), rng);
  EXPECT_FALSE(nothing.objects()[0].surface.known());
  EXPECT_EQ(nothing.objects()[0].radius, -1.0);
}

TEST(OraclePerception, UpdatesAtTheCameraRate) {
  OracleParams p;
  p.rate = 10;
  OraclePerception oracle(p);
  Rng rng(1);
  auto truth = one_cube();
  oracle.update(0.0, truth, rng);
  truth[0].position.z() = 0.25;
  oracle.update(0.05, truth, rng);  // between two frames: the old estimate stays
  EXPECT_DOUBLE_EQ(oracle.objects()[0].position.z(), 0.3);
  oracle.update(0.1, truth, rng);
  EXPECT_DOUBLE_EQ(oracle.objects()[0].position.z(), 0.25);
}

}  // namespace
}  // namespace periskin
