#include "render/picking.h"

#include <gtest/gtest.h>

#include <cmath>

namespace periskin {
namespace {

Ray ray_from(const Vec3& origin, const Vec3& through) {
  return {origin, (through - origin).normalized()};
}

ViewShape make_shape(ViewShape::Kind kind, const Vec3& size, const Vec3& at, int id = 1) {
  ViewShape s;
  s.kind = kind;
  s.size = size;
  s.pose.translation() = at;
  s.pick_id = id;
  return s;
}

TEST(Picking, EachKindIsHitAtItsSurface) {
  const Vec3 at(0.5, 0.2, 0.1);
  const Ray r = ray_from(Vec3(-2, 0.2, 0.1), at);  // along +x through the centre
  const double to_centre = 2.5;
  struct Case {
    ViewShape::Kind kind;
    Vec3 size;
    double front;  // distance from the centre to the surface facing the ray
  } cases[] = {
      {ViewShape::Kind::Box, Vec3(0.2, 0.1, 0.1), 0.1},
      {ViewShape::Kind::Sphere, Vec3(0.07, 0, 0), 0.07},
      {ViewShape::Kind::Ellipsoid, Vec3(0.09, 0.02, 0.03), 0.09},
      {ViewShape::Kind::Capsule, Vec3(0.03, 0, 0.2), 0.03},
      {ViewShape::Kind::Cylinder, Vec3(0.04, 0.02, 0.1), 0.03},  // mid-height radius
  };
  for (const Case& c : cases) {
    const auto t = intersect(r, make_shape(c.kind, c.size, at));
    ASSERT_TRUE(t.has_value()) << int(c.kind);
    EXPECT_NEAR(*t, to_centre - c.front, 1e-9) << int(c.kind);
  }
}

TEST(Picking, RotatedShapesUseTheirOwnAxes) {
  // A capsule lying along world x (its local z rotated onto x): the ray along x
  // meets the hemispherical end.
  ViewShape s = make_shape(ViewShape::Kind::Capsule, Vec3(0.02, 0, 0.3), Vec3::Zero());
  s.pose.linear() = Eigen::AngleAxisd(kPi / 2, Vec3::UnitY()).toRotationMatrix();
  const auto t = intersect(ray_from(Vec3(-1, 0, 0), Vec3::Zero()), s);
  ASSERT_TRUE(t.has_value());
  EXPECT_NEAR(*t, 1 - 0.15 - 0.02, 1e-9);
}

TEST(Picking, TaperedCylinderCapsAndMisses) {
  const ViewShape s = make_shape(ViewShape::Kind::Cylinder, Vec3(0.05, 0.01, 0.2), Vec3::Zero());
  // From below through the wide cap, from above through the narrow one.
  EXPECT_NEAR(*intersect(ray_from(Vec3(0.03, 0, -1), Vec3(0.03, 0, 0)), s), 0.9, 1e-9);
  // The narrow top cap (r 0.01) is missed; the wall is met where its radius is 0.03, at z = 0.
  EXPECT_NEAR(*intersect(ray_from(Vec3(0.03, 0, 1), Vec3(0.03, 0, 0)), s), 1.0, 1e-9);
  EXPECT_FALSE(intersect(ray_from(Vec3(-1, 0.2, 0), Vec3(0, 0.2, 0)), s).has_value());
}

TEST(Picking, BehindTheOriginIsNotAHit) {
  const ViewShape s = make_shape(ViewShape::Kind::Sphere, Vec3(0.1, 0, 0), Vec3::Zero());
  EXPECT_FALSE(intersect({Vec3(1, 0, 0), Vec3(1, 0, 0)}, s).has_value());
  // From inside, the far wall is hit.
  EXPECT_NEAR(*intersect({Vec3::Zero(), Vec3(1, 0, 0)}, s), 0.1, 1e-12);
}

TEST(Picking, NearestPickableShapeWins) {
  SceneView scene;
  scene.shapes = {make_shape(ViewShape::Kind::Sphere, Vec3(0.1, 0, 0), Vec3(1, 0, 0), 7),
                  make_shape(ViewShape::Kind::Sphere, Vec3(0.1, 0, 0), Vec3(0.5, 0, 0), 9)};
  const auto hit = pick(scene, ray_from(Vec3(-1, 0, 0), Vec3::Zero()));
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(hit->kind, PickHit::Kind::Shape);
  EXPECT_EQ(hit->index, 1);
  EXPECT_EQ(hit->pick_id, 9);
  EXPECT_NEAR(hit->distance, 1.4, 1e-9);
  EXPECT_TRUE(hit->point.isApprox(Vec3(0.4, 0, 0), 1e-9));
}

TEST(Picking, OpaqueUnpickableShapesOccludeTranslucentOnesDoNot) {
  SceneView scene;
  scene.shapes = {make_shape(ViewShape::Kind::Sphere, Vec3(0.1, 0, 0), Vec3(1, 0, 0), 7),
                  make_shape(ViewShape::Kind::Box, Vec3(0.1, 0.5, 0.5), Vec3(0.5, 0, 0), -1)};
  const Ray r = ray_from(Vec3(-1, 0, 0), Vec3::Zero());
  EXPECT_FALSE(pick(scene, r).has_value());
  scene.shapes[1].color.w() = 0.3f;
  const auto hit = pick(scene, r);
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(hit->pick_id, 7);
}

TEST(Picking, TaxelOnACoverIsPickedInFrontOfIt) {
  SceneView scene;
  scene.shapes = {make_shape(ViewShape::Kind::Box, Vec3(0.1, 0.2, 0.2), Vec3(0.05, 0, 0), -1)};
  ViewTaxel a, b;
  a.position = Vec3f(0, 0, 0);  // on the cover's front face, facing -x
  a.normal = -Vec3f::UnitX();
  b.position = Vec3f(0, 0.01, 0);
  b.normal = -Vec3f::UnitX();
  scene.taxels = {a, b};
  const auto hit = pick(scene, ray_from(Vec3(-1, 0.0105, 0.001), Vec3(0, 0.0105, 0.001)));
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(hit->kind, PickHit::Kind::Taxel);
  EXPECT_EQ(hit->index, 1);
  // Between the taxels: the cover, which is not pickable, answers nothing.
  EXPECT_FALSE(pick(scene, ray_from(Vec3(-1, 0.005, 0), Vec3(0, 0.005, 0))).has_value());
}

TEST(Picking, TaxelsSeenFromBehindAreIgnored) {
  SceneView scene;
  ViewTaxel t;
  t.normal = Vec3f::UnitX();  // facing away from a ray coming from -x
  scene.taxels = {t};
  EXPECT_FALSE(pick(scene, ray_from(Vec3(-1, 0, 0), Vec3::Zero())).has_value());
  scene.taxels[0].normal = -Vec3f::UnitX();
  EXPECT_TRUE(pick(scene, ray_from(Vec3(-1, 0, 0), Vec3::Zero())).has_value());
}

TEST(Picking, NonFiniteInputIsIgnoredNotACrash) {
  SceneView scene;
  scene.shapes = {make_shape(ViewShape::Kind::Sphere, Vec3(NAN, 0, 0), Vec3::Zero())};
  ViewTaxel t;
  t.position = Vec3f(NAN, 0, 0);
  t.normal = -Vec3f::UnitX();
  scene.taxels = {t};
  EXPECT_FALSE(pick(scene, ray_from(Vec3(-1, 0, 0), Vec3::Zero())).has_value());
}

}  // namespace
}  // namespace periskin
