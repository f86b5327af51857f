#include "core/camera_intrinsics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"

namespace periskin {

TEST(CameraIntrinsics, DefaultsAreTheICubEyes) {
  const CameraIntrinsics k;
  EXPECT_EQ(k.width, 320);
  EXPECT_EQ(k.height, 240);
  EXPECT_NEAR(k.fx, 220, 1e-12);
  EXPECT_NEAR(k.fy, 220, 1e-12);
  EXPECT_FALSE(k.has_distortion());
  EXPECT_NO_THROW(k.validate());
}

TEST(CameraIntrinsics, ProjectsThePinholeModel) {
  CameraIntrinsics k;
  k.cx = 158.5;
  k.cy = 121.25;
  const auto centre = k.project(Vec3(0, 0, 2));
  ASSERT_TRUE(centre);
  EXPECT_NEAR(centre->x(), 158.5, 1e-12);
  EXPECT_NEAR(centre->y(), 121.25, 1e-12);
  // x right, y down: a point up and to the right lands above and right of the centre.
  const auto p = k.project(Vec3(0.1, -0.05, 0.5));
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->x(), 158.5 + 220 * 0.2, 1e-9);
  EXPECT_NEAR(p->y(), 121.25 - 220 * 0.1, 1e-9);
  EXPECT_FALSE(k.project(Vec3(0, 0, -1)));
  EXPECT_FALSE(k.project(Vec3(0, 0, 0)));
  EXPECT_FALSE(k.project(Vec3(std::nan(""), 0, 1)));
}

TEST(CameraIntrinsics, UndistortInvertsDistort) {
  CameraIntrinsics k;
  k.k1 = -0.37;
  k.k2 = 0.18;
  k.p1 = 0.0009;
  k.p2 = -0.0011;
  ASSERT_TRUE(k.has_distortion());
  for (double x = -0.6; x <= 0.6; x += 0.15)
    for (double y = -0.45; y <= 0.45; y += 0.15) {
      const Vec2 n(x, y);
      const Vec2 back = k.undistort(k.distort(n));
      EXPECT_NEAR(back.x(), x, 1e-6) << x << " " << y;
      EXPECT_NEAR(back.y(), y, 1e-6) << x << " " << y;
    }
  // Barrel distortion (k1 < 0) pulls the corners in.
  EXPECT_LT(k.distort(Vec2(0.5, 0)).x(), 0.5);
}

TEST(CameraIntrinsics, InImageUsesPixelEdges) {
  const CameraIntrinsics k;
  EXPECT_TRUE(k.in_image(Vec2(-0.49, -0.49)));
  EXPECT_FALSE(k.in_image(Vec2(-0.51, 10)));
  EXPECT_TRUE(k.in_image(Vec2(319.49, 239.49)));
  EXPECT_FALSE(k.in_image(Vec2(319.51, 10)));
  EXPECT_FALSE(k.in_image(Vec2(10, 10), 11));
  EXPECT_FALSE(k.in_image(Vec2(std::nan(""), 10)));
}

TEST(CameraIntrinsics, ValidateNamesTheField) {
  auto field_of = [](CameraIntrinsics k) {
    try {
      k.validate("eye");
    } catch (const Error& e) {
      return e.where().field;
    }
    return std::string();
  };
  CameraIntrinsics k;
  k.fx = 0;
  EXPECT_EQ(field_of(k), "eye.fx");
  k = {};
  k.fy = std::nan("");
  EXPECT_EQ(field_of(k), "eye.fy");
  k = {};
  k.cx = 400;
  EXPECT_EQ(field_of(k), "eye.cx");
  k = {};
  k.cy = -1;
  EXPECT_EQ(field_of(k), "eye.cy");
  k = {};
  k.width = 8;
  EXPECT_EQ(field_of(k), "eye.width");
  k = {};
  k.height = 100000;
  EXPECT_EQ(field_of(k), "eye.height");
  k = {};
  k.k1 = INFINITY;
  EXPECT_EQ(field_of(k), "eye.k1");
  k = {};
  k.p2 = 50;
  EXPECT_EQ(field_of(k), "eye.p2");
}

}  // namespace periskin
