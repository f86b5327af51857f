#include "render/draw_order.h"

#include <gtest/gtest.h>

#include <cmath>

namespace periskin {
namespace {

ViewShape shape_at(double x, float alpha) {
  ViewShape s;
  s.kind = ViewShape::Kind::Sphere;
  s.size = Vec3(0.05, 0, 0);
  s.pose.translation() = Vec3(x, 0, 0);
  s.color.w() = alpha;
  return s;
}

TEST(DrawOrder, OnlyTranslucentShapesAndAllConesAreListed) {
  SceneView scene;
  scene.shapes = {shape_at(0, 1.0f), shape_at(1, 0.5f)};
  scene.cones.resize(2);
  ViewArrow solid_arrow, glass_arrow;
  glass_arrow.color.w() = 0.3f;
  scene.arrows = {solid_arrow, glass_arrow};
  const auto order = translucent_draw_order(scene, Vec3(-5, 0, 0), Vec3(1, 0, 0));
  int shapes = 0, cones = 0, arrows = 0;
  for (const auto& item : order) {
    if (item.kind == TranslucentItem::Kind::Shape) {
      ++shapes;
      EXPECT_EQ(item.index, 1);
    }
    if (item.kind == TranslucentItem::Kind::Cone) ++cones;
    if (item.kind == TranslucentItem::Kind::Arrow) {
      ++arrows;
      EXPECT_EQ(item.index, 1);
    }
  }
  EXPECT_EQ(shapes, 1);
  EXPECT_EQ(cones, 2);
  EXPECT_EQ(arrows, 1);
}

TEST(DrawOrder, FarthestIsDrawnFirst) {
  SceneView scene;
  scene.shapes = {shape_at(0.2, 0.5f), shape_at(2.0, 0.5f), shape_at(-1.0, 0.5f)};
  ViewCone cone;
  cone.apex = Vec3f(1.0f, 0, 0);
  cone.axis = Vec3f::UnitX();
  cone.start = 0;
  cone.length = 0.2f;  // centre at x = 1.1
  scene.cones = {cone};
  const auto order = translucent_draw_order(scene, Vec3(-5, 0, 0), Vec3(1, 0, 0));
  ASSERT_EQ(order.size(), 4u);
  for (std::size_t i = 1; i < order.size(); ++i) EXPECT_GE(order[i - 1].depth, order[i].depth);
  EXPECT_EQ(order[0].index, 1);  // x = 2
  EXPECT_EQ(order[1].kind, TranslucentItem::Kind::Cone);
  EXPECT_EQ(order[3].index, 2);  // x = -1, nearest
  // Seen from the other side, the order reverses.
  const auto back = translucent_draw_order(scene, Vec3(5, 0, 0), Vec3(-1, 0, 0));
  EXPECT_EQ(back[0].index, 2);
  EXPECT_EQ(back[3].index, 1);
}

TEST(DrawOrder, TiesKeepSceneOrderAndNonFiniteItemsAreDropped) {
  SceneView scene;
  scene.shapes = {shape_at(1, 0.5f), shape_at(1, 0.5f), shape_at(NAN, 0.5f)};
  const auto order = translucent_draw_order(scene, Vec3::Zero(), Vec3::UnitX());
  ASSERT_EQ(order.size(), 2u);
  EXPECT_EQ(order[0].index, 0);
  EXPECT_EQ(order[1].index, 1);
}

TEST(DrawOrder, ConeCentreIsTheMiddleOfItsDrawnVolume) {
  ViewCone c;
  c.apex = Vec3f(1, 2, 3);
  c.axis = Vec3f(0, 0, 2);  // not unit: normalised
  c.start = 0.1f;
  c.length = 0.3f;
  EXPECT_TRUE(cone_centre(c).isApprox(Vec3(1, 2, 3.2), 1e-6));
}

TEST(DrawOrder, TranslucencyIsDecidedByAlpha) {
  EXPECT_FALSE(is_translucent(Vec4f(1, 1, 1, 1)));
  EXPECT_TRUE(is_translucent(Vec4f(1, 1, 1, 0.5f)));
  EXPECT_TRUE(is_translucent(Vec4f(1, 1, 1, 0)));
}

}  // namespace
}  // namespace periskin
