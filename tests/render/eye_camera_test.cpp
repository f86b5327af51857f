// The eye cameras' GL projection against the pinhole intrinsics (EyeCameraGLTest).
#include "render/eye_camera.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "gl_fixture.h"

namespace periskin {
namespace {

using testing::shared_renderer;

// A camera frame at `centre` looking along the world's -x (the iCub's forward), x right
// (+y world), y down (-z world): an eye at rest.
Iso3 forward_camera(const Vec3& centre) {
  Iso3 pose = Iso3::Identity();
  pose.linear().col(0) = Vec3::UnitY();
  pose.linear().col(1) = -Vec3::UnitZ();
  pose.linear().col(2) = -Vec3::UnitX();
  pose.translation() = centre;
  return pose;
}

SceneView sphere_scene(const Vec3& centre, double radius) {
  SceneView view;
  view.show_floor = false;
  ViewShape s;
  s.kind = ViewShape::Kind::Sphere;
  s.pose = Iso3(Eigen::Translation3d(centre));
  s.size = Vec3::Constant(radius);
  s.color = Vec4f(1.0f, 0.0f, 0.0f, 1.0f);
  view.shapes.push_back(s);
  return view;
}

// The red sphere, lit or in shade, with its whitish highlight, against the blue-grey
// background (whose blue always exceeds its red).
bool is_red(const std::uint8_t* p) {
  return p[0] > p[2] + 25;
}

struct Mask {
  Vec2 centroid = Vec2::Zero();
  int pixels = 0;
};

Mask rendered_mask(const Image& image) {
  Mask m;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if (is_red(image.pixel(x, y))) {
        m.centroid += Vec2(x, y);
        ++m.pixels;
      }
  if (m.pixels) m.centroid /= m.pixels;
  return m;
}

// The exact sphere sampled at the pixel centres, as a rasteriser samples: the ray through
// pixel (u, v) (undistorted through the intrinsics) against the sphere.
Mask ray_cast_mask(const Iso3& pose, const CameraIntrinsics& k, const Vec3& centre,
                   double radius) {
  Mask m;
  const Vec3 c = pose.inverse() * centre;
  for (int v = 0; v < k.height; ++v)
    for (int u = 0; u < k.width; ++u) {
      const Vec2 n = k.undistort(Vec2((u - k.cx) / k.fx, (v - k.cy) / k.fy));
      const Vec3 d = Vec3(n.x(), n.y(), 1).normalized();
      const double along = c.dot(d);
      if (along > 0 && c.squaredNorm() - along * along <= radius * radius) {
        m.centroid += Vec2(u, v);
        ++m.pixels;
      }
    }
  if (m.pixels) m.centroid /= m.pixels;
  return m;
}

TEST(EyeCameraGLTest, ASphereLandsWhereTheIntrinsicsProjectIt) {
  EyeRenderer eyes(shared_renderer());
  CameraIntrinsics k;
  k.fx = 221.3;
  k.fy = 218.6;
  k.cx = 154.7;  // off-centre on purpose: the projection must follow the principal point
  k.cy = 124.2;
  const Iso3 pose = forward_camera(Vec3(-0.05, 0.03, 0.35));
  // A sphere of 15 px radius: its silhouette's centroid is known to a few hundredths of a
  // pixel (0.1 px allowed for the polygonal mesh), so a half-pixel slip of the projection
  // (the classic pixel-centre mistake) shows.
  const double radius = 0.04;
  int cases = 0;
  for (const Vec3& offset : {Vec3(0, 0, 0), Vec3(0.12, 0.08, 0), Vec3(-0.25, -0.1, 0),
                             Vec3(0.2, -0.15, 0.2), Vec3(-0.1, 0.13, -0.05)}) {
    const Vec3 camera_point = Vec3(0, 0, 0.6) + offset;  // in the camera frame
    const Vec3 centre = pose * camera_point;
    const Image image = eyes.render(sphere_scene(centre, radius), pose, k);
    ASSERT_EQ(image.width, 320);
    ASSERT_EQ(image.height, 240);
    const Mask got = rendered_mask(image);
    const Mask want = ray_cast_mask(pose, k, centre, radius);
    ASSERT_GT(want.pixels, 400);
    // The mesh is a polyhedron inside the sphere: a little smaller.
    EXPECT_NEAR(got.pixels, want.pixels, 0.03 * want.pixels) << offset.transpose();
    EXPECT_NEAR(got.centroid.x(), want.centroid.x(), 0.1) << offset.transpose();
    EXPECT_NEAR(got.centroid.y(), want.centroid.y(), 0.1) << offset.transpose();
    if (offset.isZero()) {
      // On the optical axis the silhouette is a circle about the principal point.
      const Vec2 projected = *k.project(camera_point);
      EXPECT_NEAR(got.centroid.x(), projected.x(), 0.05);
      EXPECT_NEAR(got.centroid.y(), projected.y(), 0.05);
      EXPECT_NEAR(projected.x(), k.cx, 1e-9);
    }
    ++cases;
  }
  EXPECT_EQ(cases, 5);
}

TEST(EyeCameraGLTest, ImageAxesAreTheCameraFrames) {
  EyeRenderer eyes(shared_renderer());
  const CameraIntrinsics k;
  const Iso3 pose = forward_camera(Vec3::Zero());
  // To the camera's right (+x) and below it (+y): the right half and the lower half.
  const Image image = eyes.render(sphere_scene(pose * Vec3(0.15, 0.1, 0.5), 0.02), pose, k);
  const Mask m = rendered_mask(image);
  ASSERT_GT(m.pixels, 20);
  EXPECT_GT(m.centroid.x(), k.cx + 50);
  EXPECT_GT(m.centroid.y(), k.cy + 30);
}

TEST(EyeCameraGLTest, DistortionMatchesTheModel) {
  EyeRenderer eyes(shared_renderer());
  CameraIntrinsics k;
  k.k1 = -0.36;
  k.k2 = 0.17;
  k.p1 = 0.0009;
  k.p2 = -0.0011;
  const Iso3 pose = forward_camera(Vec3::Zero());
  for (const Vec3& camera_point : {Vec3(0.2, 0.12, 0.6), Vec3(-0.25, -0.15, 0.6)}) {
    const Vec3 centre = pose * camera_point;
    const Image image = eyes.render(sphere_scene(centre, 0.015), pose, k);
    const Mask got = rendered_mask(image);
    const Mask want = ray_cast_mask(pose, k, centre, 0.015);
    const Vec2 projected = *k.project(camera_point);
    ASSERT_GT(want.pixels, 30);
    // Bilinear resampling blurs the edge by a pixel: the centroid stays.
    EXPECT_NEAR(got.centroid.x(), want.centroid.x(), 0.3);
    EXPECT_NEAR(got.centroid.y(), want.centroid.y(), 0.3);
    EXPECT_NEAR(got.centroid.x(), projected.x(), 0.4);
    EXPECT_NEAR(got.centroid.y(), projected.y(), 0.4);
    // The distortion moved it: a pinhole camera would put it elsewhere.
    CameraIntrinsics pinhole = k;
    pinhole.k1 = pinhole.k2 = pinhole.p1 = pinhole.p2 = 0;
    EXPECT_GT((*pinhole.project(camera_point) - projected).norm(), 3.0);
  }
}

TEST(EyeCameraGLTest, RendersAreReproducibleAndLeaveTheBindingAlone) {
  EyeRenderer eyes(shared_renderer());
  const CameraIntrinsics k;
  const Iso3 pose = forward_camera(Vec3::Zero());
  const SceneView scene = sphere_scene(pose * Vec3(0.05, 0, 0.5), 0.03);
  const Image a = eyes.render(scene, pose, k);
  const Image b = eyes.render(scene, pose, k);
  EXPECT_EQ(a.rgba, b.rgba);
  CameraIntrinsics bad = k;
  bad.fx = std::nan("");
  EXPECT_THROW(eyes.render(scene, pose, bad), Error);
  Iso3 nan_pose = pose;
  nan_pose.translation().x() = std::nan("");
  EXPECT_THROW(eyes.render(scene, nan_pose, k), Error);
}

}  // namespace
}  // namespace periskin
