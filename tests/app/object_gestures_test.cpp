// The geometry of the throw and drag gestures.
#include "app/ui/object_gestures.h"

#include <gtest/gtest.h>

#include "app_test_support.h"

namespace periskin::app {
namespace {

constexpr const char* kScene = "[scene]\nname = \"gestures\"\n[camera]\npreset = \"left_arm\"\n";

TEST(ObjectGesturesTest, ThrowTargetIsTheTaxelUnderTheRay) {
  AppState s = testing::app_state(kScene);
  const TaxelRef t{SkinPartId::LeftForearm, 291};
  const Vec3 p = s.world->taxel_position(*s.world->skin().find(t.part), *s.world->find_taxel(t));
  const Vec3 eye = s.camera.eye();
  const Vec3 target = throw_target(*s.world, s.view, Ray{eye, (p - eye).normalized()});
  // The first taxel the ray meets: this one or one in front of it, within a few mm of the ray.
  EXPECT_LT((target - p).norm(), 0.03);
  EXPECT_LE((target - eye).norm(), (p - eye).norm() + 1e-9);
}

TEST(ObjectGesturesTest, WithoutATaxelTheTargetIsTheRaysPointClosestToTheRobot) {
  AppState s = testing::app_state(kScene);
  s.view.visible_parts.clear();  // no taxel can be hit
  const Ray ray{Vec3(-2.0, 0.3, 0.2), Vec3::UnitX()};
  const Vec3 target = throw_target(*s.world, s.view, ray);
  EXPECT_NEAR((target - ray.origin).cross(ray.direction).norm(), 0.0, 1e-9);  // on the ray
  double nearest = 1e9;
  for (const Iso3& l : s.world->link_poses())
    nearest = std::min(nearest, (l.translation() - target).norm());
  // No other point of the ray is closer to a link origin.
  for (double step : {-0.05, 0.05}) {
    const Vec3 q = target + step * ray.direction;
    double d = 1e9;
    for (const Iso3& l : s.world->link_poses()) d = std::min(d, (l.translation() - q).norm());
    EXPECT_GE(d, nearest - 1e-9);
  }
}

TEST(ObjectGesturesTest, ThrowStartsInFrontOfTheCameraAndAimsAtTheTarget) {
  Camera c;
  ObjectKind kind;
  kind.size = 0.04;
  const Vec3 target(0, 0, 0.1);
  const ThrowRequest r = throw_from_camera(c, kind, 4.0, target);
  const Vec3 eye = c.eye();
  EXPECT_GT((r.from - eye).norm(), 0.05);  // past the near clipping plane
  EXPECT_LT((r.from - target).norm(), (eye - target).norm());
  EXPECT_NEAR((r.from - eye).normalized().dot((target - eye).normalized()), 1.0, 1e-9);
  EXPECT_EQ(r.target, target);
  EXPECT_DOUBLE_EQ(r.speed, 4.0);
  EXPECT_DOUBLE_EQ(r.object.size, 0.04);
}

TEST(ObjectGesturesTest, DragPlaneFacesTheCameraAndRaysMeetIt) {
  Camera c;
  const Vec3 p(0.1, 0.2, 0.3);
  const DragPlane plane = drag_plane(c, p);
  EXPECT_NEAR(plane.normal.norm(), 1.0, 1e-12);
  EXPECT_NEAR(plane.normal.dot((c.eye() - p).normalized()), 1.0, 1e-12);
  const Ray through = c.ray(400, 200, 1280, 720);
  const auto hit = intersect(plane, through);
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR((*hit - p).dot(plane.normal), 0.0, 1e-9);
  EXPECT_NEAR((*hit - through.origin).cross(through.direction).norm(), 0.0, 1e-9);
}

TEST(ObjectGesturesTest, ParallelOrBackwardRaysMissThePlane) {
  DragPlane plane;
  plane.point = Vec3::Zero();
  plane.normal = Vec3::UnitZ();
  EXPECT_FALSE(intersect(plane, Ray{Vec3(0, 0, 1), Vec3::UnitX()}).has_value());
  EXPECT_FALSE(intersect(plane, Ray{Vec3(0, 0, 1), Vec3::UnitZ()}).has_value());
  EXPECT_TRUE(intersect(plane, Ray{Vec3(0, 0, 1), -Vec3::UnitZ()}).has_value());
}

}  // namespace
}  // namespace periskin::app
