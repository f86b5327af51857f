// The eye cameras' matrices (no GL): a point's normalised device coordinates map to the
// pixel CameraIntrinsics::project() gives it, in OpenCV's pixel convention.
#include <gtest/gtest.h>

#include "render/eye_camera.h"

namespace periskin {
namespace {

Iso3 forward_camera(const Vec3& centre) {
  Iso3 pose = Iso3::Identity();
  pose.linear().col(0) = Vec3::UnitY();
  pose.linear().col(1) = -Vec3::UnitZ();
  pose.linear().col(2) = -Vec3::UnitX();
  pose.translation() = centre;
  return pose;
}

TEST(PinholeCameraFrame, NdcMapsToTheOpenCvPixel) {
  CameraIntrinsics k;
  k.cx = 150.25;
  k.cy = 130.5;
  k.fx = 230;
  const Iso3 pose = forward_camera(Vec3(0.1, -0.2, 0.3));
  const CameraFrame f = pinhole_camera_frame(pose, k);
  const Vec3 camera_point(0.07, -0.04, 0.8);
  const Vec4 clip = f.projection * f.view * (pose * camera_point).homogeneous();
  const Vec2 ndc = clip.head<2>() / clip.w();
  const double u = (ndc.x() + 1) / 2 * k.width - 0.5;
  const double v = (1 - ndc.y()) / 2 * k.height - 0.5;
  const Vec2 want = *k.project(camera_point);
  EXPECT_NEAR(u, want.x(), 1e-9);
  EXPECT_NEAR(v, want.y(), 1e-9);
  EXPECT_GT(clip.w(), 0);
  EXPECT_NEAR(f.forward.dot(pose.linear().col(2)), 1.0, 1e-12);
}

TEST(PinholeCameraFrame, CentredPrincipalPointHasNoShift) {
  CameraIntrinsics k;
  k.cx = (k.width - 1) / 2.0;
  k.cy = (k.height - 1) / 2.0;
  const CameraFrame f = pinhole_camera_frame(Iso3::Identity(), k);
  EXPECT_NEAR(f.projection(0, 2), 0, 1e-12);
  EXPECT_NEAR(f.projection(1, 2), 0, 1e-12);
  EXPECT_NEAR(f.projection(0, 0), 2 * 220.0 / 320, 1e-12);
}

}  // namespace
}  // namespace periskin
