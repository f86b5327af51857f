#include "render/camera.h"

#include <gtest/gtest.h>

#include <cmath>

namespace periskin {
namespace {

// Pixel of a world point through view() and projection() (py = 0 at the top).
Eigen::Vector2d project(const Camera& c, const Vec3& p, int w, int h) {
  const Vec4 clip = c.projection(double(w) / h) * c.view() * Vec4(p.x(), p.y(), p.z(), 1);
  const Vec3 ndc = clip.head<3>() / clip.w();
  return {(ndc.x() + 1) * 0.5 * w, (1 - ndc.y()) * 0.5 * h};
}

double distance_to_ray(const Ray& r, const Vec3& p) {
  const Vec3 v = p - r.origin;
  return (v - v.dot(r.direction) * r.direction).norm();
}

TEST(Camera, DefaultLooksAtTheRobotsFaceFromTheFront) {
  const Camera c;
  // The robot faces -x, so its face is seen from the -x side.
  EXPECT_LT(c.eye().x(), c.target.x() - 1.0);
  EXPECT_NEAR(c.eye().y(), c.target.y(), 1e-12);
  EXPECT_GT(c.eye().z(), c.target.z());
  EXPECT_NEAR((c.eye() - c.target).norm(), c.distance, 1e-12);
}

TEST(Camera, ViewMapsTheEyeToTheOriginAndTheTargetStraightAhead) {
  Camera c;
  c.azimuth = 0.7;
  c.elevation = -0.3;
  const Mat4 v = c.view();
  const Vec4 eye = v * c.eye().homogeneous();
  EXPECT_LT(eye.head<3>().norm(), 1e-12);
  const Vec4 target = v * c.target.homogeneous();
  EXPECT_NEAR(target.x(), 0, 1e-12);
  EXPECT_NEAR(target.y(), 0, 1e-12);
  EXPECT_NEAR(target.z(), -c.distance, 1e-12);
  // A rigid transform: the rotation part is orthonormal.
  const Mat3 r = v.block<3, 3>(0, 0);
  EXPECT_LT((r * r.transpose() - Mat3::Identity()).norm(), 1e-12);
  EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
}

TEST(Camera, WorldUpIsUpOnScreenAndRobotsLeftIsOnTheViewersRightFromTheFront) {
  Camera c;
  c.azimuth = 0;
  c.elevation = 0;
  c.target = Vec3::Zero();
  const auto above = project(c, Vec3(0, 0, 0.1), 640, 480);
  const auto robots_left = project(c, Vec3(0, -0.1, 0), 640, 480);  // y points to the robot's right
  EXPECT_LT(above.y(), 240);
  EXPECT_GT(robots_left.x(), 320);
}

TEST(Camera, RayThroughTheCentrePixelHitsTheTarget) {
  for (double az : {0.0, 1.0, -2.5}) {
    Camera c;
    c.azimuth = az;
    c.elevation = 0.4;
    const Ray r = c.ray(320, 240, 640, 480);
    EXPECT_NEAR(r.direction.norm(), 1.0, 1e-12);
    EXPECT_LT(distance_to_ray(r, c.target), 1e-9);
    EXPECT_GT((c.target - r.origin).dot(r.direction), 0);
  }
}

TEST(Camera, RayAndProjectionAgreeOffCentre) {
  Camera c;
  c.azimuth = 0.3;
  c.elevation = 0.5;
  const Vec3 p(-0.2, 0.15, 0.3);
  const auto px = project(c, p, 800, 600);
  const Ray r = c.ray(px.x(), px.y(), 800, 600);
  EXPECT_LT(distance_to_ray(r, p), 1e-9);
}

TEST(Camera, RotateKeepsTargetAndDistanceAndIsReversible) {
  Camera c;
  const Camera start = c;
  c.rotate(37, -12);
  EXPECT_NE(c.azimuth, start.azimuth);
  EXPECT_NE(c.elevation, start.elevation);
  EXPECT_NEAR((c.eye() - c.target).norm(), start.distance, 1e-12);
  EXPECT_EQ(c.target, start.target);
  c.rotate(-37, 12);
  EXPECT_NEAR(c.azimuth, start.azimuth, 1e-12);
  EXPECT_NEAR(c.elevation, start.elevation, 1e-12);
}

TEST(Camera, DraggingRightMovesTheEyeToTheViewersLeft) {
  Camera c;  // from the front: the viewer's left is the robot's right (+y)
  c.rotate(20, 0);
  EXPECT_GT(c.eye().y(), c.target.y());
}

TEST(Camera, ElevationIsClampedBelowTheVertical) {
  Camera c;
  c.rotate(0, 1e6);
  EXPECT_LT(c.elevation, kPi / 2);
  EXPECT_GT(c.elevation, kPi / 2 - 0.01);
  // Still a usable view straight from above: finite, and the target in the centre.
  EXPECT_TRUE(c.view().allFinite());
  EXPECT_LT(distance_to_ray(c.ray(50, 50, 100, 100), c.target), 1e-9);
  c.rotate(0, -2e6);
  EXPECT_GT(c.elevation, -kPi / 2);
}

TEST(Camera, ZoomMovesCloserAndIsClamped) {
  Camera c;
  const double d0 = c.distance;
  c.zoom(1);
  EXPECT_LT(c.distance, d0);
  c.zoom(-1);
  EXPECT_NEAR(c.distance, d0, 1e-12);
  c.zoom(1000);
  EXPECT_GT(c.distance, 0);
  const double nearest = c.distance;
  c.zoom(1);
  EXPECT_EQ(c.distance, nearest);
  c.zoom(-1000);
  EXPECT_TRUE(std::isfinite(c.distance));
  EXPECT_LT(c.distance, 100);
}

TEST(Camera, PanMovesTheTargetWithTheCursor) {
  Camera c;
  const int w = 640, h = 480;
  const Vec3 old_target = c.target;
  c.pan(40, -25, h);
  // The old target now sits where the cursor moved to: 40 px right, 25 px up of the centre.
  const auto px = project(c, old_target, w, h);
  EXPECT_NEAR(px.x(), w / 2 + 40, 1e-6);
  EXPECT_NEAR(px.y(), h / 2 - 25, 1e-6);
  EXPECT_NEAR((c.eye() - c.target).norm(), c.distance, 1e-12);
}

TEST(Camera, ProjectionMapsNearAndFarPlanesToTheDepthRange) {
  Camera c;
  const Mat4 p = c.projection(1.5);
  const Vec4 n = p * Vec4(0, 0, -c.near_clip, 1);
  const Vec4 f = p * Vec4(0, 0, -c.far_clip, 1);
  EXPECT_NEAR(n.z() / n.w(), -1, 1e-9);
  EXPECT_NEAR(f.z() / f.w(), 1, 1e-9);
}

TEST(CameraPresets, AllNamedPresetsExistAndUnknownOnesDoNot) {
  ASSERT_EQ(camera_preset_names().size(), 9u);
  for (const char* name :
       {"front", "left", "right", "back", "top", "three_quarter", "left_arm", "right_arm", "torso"})
    EXPECT_TRUE(camera_preset(name).has_value()) << name;
  EXPECT_FALSE(camera_preset("sideways").has_value());
  EXPECT_FALSE(camera_preset("").has_value());
}

TEST(CameraPresets, WholeBodyPresetsFrameTheUpperBody) {
  // The upper body's corners (arms y in [-0.35, 0.35], z in [-0.1, 0.45], hands
  // out to x = -0.3) all project inside a 4:3 image with a margin.
  const int w = 640, h = 480;
  for (const char* name : {"front", "left", "right", "back", "top", "three_quarter"}) {
    const Camera c = *camera_preset(name);
    for (double x : {-0.32, 0.1})
      for (double y : {-0.35, 0.35})
        for (double z : {-0.1, 0.45}) {
          const auto px = project(c, Vec3(x, y, z), w, h);
          EXPECT_GT(px.x(), 0.03 * w) << name;
          EXPECT_LT(px.x(), 0.97 * w) << name;
          EXPECT_GT(px.y(), 0.03 * h) << name;
          EXPECT_LT(px.y(), 0.97 * h) << name;
        }
  }
}

TEST(CameraPresets, SidePresetsLookFromTheNamedSide) {
  EXPECT_LT(camera_preset("left")->eye().y(), -1.0);  // the robot's left is -y
  EXPECT_GT(camera_preset("right")->eye().y(), 1.0);
  EXPECT_GT(camera_preset("back")->eye().x(), 1.0);
  EXPECT_LT(camera_preset("front")->eye().x(), -1.0);
  const Camera top = *camera_preset("top");
  EXPECT_GT(top.eye().z() - top.target.z(), 0.95 * top.distance);
  EXPECT_LT(camera_preset("left_arm")->target.y(), 0);
  EXPECT_GT(camera_preset("right_arm")->target.y(), 0);
}

TEST(CameraPresets, ArmPresetsFrameTheForearmAtHome) {
  // Home: elbow (-0.104, -+0.171, 0.056), hand (-0.304, -+0.202, 0.026).
  const int w = 640, h = 480;
  for (const char* name : {"left_arm", "right_arm"}) {
    const Camera c = *camera_preset(name);
    const double s = std::string(name) == "left_arm" ? -1 : 1;
    for (const Vec3& p : {Vec3(-0.104, s * 0.171, 0.056), Vec3(-0.304, s * 0.202, 0.026)}) {
      const auto px = project(c, p, w, h);
      EXPECT_GT(px.x(), 0.1 * w) << name;
      EXPECT_LT(px.x(), 0.9 * w) << name;
      EXPECT_GT(px.y(), 0.1 * h) << name;
      EXPECT_LT(px.y(), 0.9 * h) << name;
    }
  }
}

}  // namespace
}  // namespace periskin
