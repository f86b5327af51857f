#include "core/object_surface.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/rng.h"

namespace periskin {
namespace {

TEST(ObjectSurface, SphereNearestPointAndDepth) {
  const ObjectSurface s = ObjectSurface::sphere(0.02);
  SurfaceQuery q = s.query(Vec3(0, 0, 0.05));
  EXPECT_FALSE(q.inside);
  EXPECT_TRUE(q.nearest.isApprox(Vec3(0, 0, 0.02)));
  q = s.query(Vec3(0.005, 0, 0));
  EXPECT_TRUE(q.inside);
  EXPECT_NEAR(q.depth, 0.015, 1e-15);
  EXPECT_TRUE(q.nearest.isApprox(Vec3(0.02, 0, 0)));
  EXPECT_DOUBLE_EQ(s.extent_along(Vec3::UnitZ()), 0.02);
  EXPECT_DOUBLE_EQ(s.bounding_radius(), 0.02);
}

TEST(ObjectSurface, BoxFacesEdgesCornersAndInside) {
  const Mat3 r = Eigen::AngleAxisd(0.4, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  const ObjectSurface b = ObjectSurface::box(Vec3(0.01, 0.02, 0.03), r);
  // Points given in the box's axes, rotated into the common frame.
  const auto at = [&](double x, double y, double z) { return Vec3(r * Vec3(x, y, z)); };
  SurfaceQuery q = b.query(at(0.05, 0, 0));  // off a face
  EXPECT_FALSE(q.inside);
  EXPECT_TRUE(q.nearest.isApprox(at(0.01, 0, 0), 1e-12));
  q = b.query(at(0.05, 0.05, 0));  // off an edge
  EXPECT_TRUE(q.nearest.isApprox(at(0.01, 0.02, 0), 1e-12));
  q = b.query(at(-0.05, 0.05, -0.05));  // off a corner
  EXPECT_TRUE(q.nearest.isApprox(at(-0.01, 0.02, -0.03), 1e-12));
  q = b.query(at(0.0, 0.015, 0.0));  // inside, nearest to the +y face
  EXPECT_TRUE(q.inside);
  EXPECT_NEAR(q.depth, 0.005, 1e-12);
  EXPECT_TRUE(q.nearest.isApprox(at(0, 0.02, 0), 1e-12));
  EXPECT_NEAR(b.extent_along(r.col(2)), 0.03, 1e-12);
  EXPECT_NEAR(b.extent_along((r.col(0) + r.col(1)).normalized()), 0.03 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(b.bounding_radius(), Vec3(0.01, 0.02, 0.03).norm(), 1e-15);
}

TEST(ObjectSurface, DumbbellBallsAndBar) {
  const ObjectSurface t = ObjectSurface::dumbbell(0.012, 0.018, 0.0045, Mat3::Identity());
  SurfaceQuery q = t.query(Vec3(0.018, 0, 0.05));  // above a ball
  EXPECT_FALSE(q.inside);
  EXPECT_TRUE(q.nearest.isApprox(Vec3(0.018, 0, 0.012), 1e-12));
  q = t.query(Vec3(0, 0, 0.01));  // just above the bar's middle
  EXPECT_TRUE(q.nearest.isApprox(Vec3(0, 0, 0.0045), 1e-12));
  q = t.query(Vec3(0, 0.002, 0));  // inside the bar
  EXPECT_TRUE(q.inside);
  EXPECT_NEAR(q.depth, 0.0025, 1e-12);
  q = t.query(Vec3(-0.02, 0, 0));  // inside a ball
  EXPECT_TRUE(q.inside);
  EXPECT_NEAR(q.depth, 0.010, 1e-12);
  EXPECT_NEAR(t.extent_along(Vec3::UnitZ()), 0.012, 1e-15);
  EXPECT_NEAR(t.extent_along(Vec3::UnitX()), 0.030, 1e-15);
  EXPECT_NEAR(t.bounding_radius(), 0.030, 1e-15);
}

TEST(ObjectSurface, NearestPointIsTheNearestOfTheSurface) {
  Rng rng(5);
  const Mat3 r = Eigen::AngleAxisd(1.1, Vec3(-1, 2, 0.5).normalized()).toRotationMatrix();
  for (const ObjectSurface& s : {ObjectSurface::box(Vec3(0.02, 0.01, 0.03), r),
                                 ObjectSurface::dumbbell(0.012, 0.018, 0.0045, r)}) {
    for (int k = 0; k < 200; ++k) {
      const Vec3 p(rng.uniform(-0.08, 0.08), rng.uniform(-0.08, 0.08), rng.uniform(-0.08, 0.08));
      const SurfaceQuery q = s.query(p);
      if (q.inside) continue;
      const double d = (q.nearest - p).norm();
      // No other surface point (the nearest ones to far points all around) is nearer.
      for (int j = 0; j < 50; ++j) {
        const Vec3 u = Vec3(rng.gaussian(), rng.gaussian(), rng.gaussian()).normalized();
        const Vec3 surface_point = s.query(u * 1.0).nearest;  // the nearest to a far point
        EXPECT_GE((surface_point - p).norm(), d - 1e-12);
      }
      // The nearest point is on the surface: querying it gives itself.
      EXPECT_LT((s.query(q.nearest).nearest - q.nearest).norm(), 1e-9);
    }
  }
}

TEST(ObjectSurface, PointKnowsNothing) {
  const ObjectSurface p = ObjectSurface::point();
  EXPECT_FALSE(p.known());
  EXPECT_EQ(p.extent_along(Vec3::UnitZ()), 0.0);
  EXPECT_TRUE(p.finite());
  ObjectSurface bad = ObjectSurface::sphere(std::nan(""));
  EXPECT_FALSE(bad.finite());
}

}  // namespace
}  // namespace periskin
