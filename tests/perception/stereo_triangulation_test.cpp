#include "perception/stereo_triangulation.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "core/error.h"

namespace periskin {
namespace {

// Two eyes 6.8 cm apart looking along the root's -x (the iCub's forward), camera frames
// x right (+y root), y down (-z root), z ahead (-x root), verged on `fixation`.
Iso3 eye_pose(double y, const Vec3& fixation) {
  const Vec3 centre(-0.056, y, 0.347);
  const Vec3 z = (fixation - centre).normalized();
  Mat3 r;
  r.col(2) = z;
  r.col(0) = (Vec3::UnitY() - z * z.y()).normalized();
  r.col(1) = z.cross(r.col(0));
  Iso3 pose = Iso3::Identity();
  pose.linear() = r;
  pose.translation() = centre;
  return pose;
}

struct Stereo : ::testing::Test {
  CameraIntrinsics k;
  StereoCheckParams params;
  Vec3 fixation = Vec3(-0.5, 0.0, 0.25);
  StereoView left, right;

  void SetUp() override {
    left.pose = eye_pose(-0.034, fixation);
    right.pose = eye_pose(0.034, fixation);
    left.intrinsics = right.intrinsics = k;
  }
  void see(const Vec3& p) {
    left.pixel = *k.project(left.pose.inverse() * p);
    right.pixel = *k.project(right.pose.inverse() * p);
  }
};

TEST_F(Stereo, TheFramesAreCameraFrames) {
  // x right: a point to the robot's right (+y) lands right of the centre; y down.
  see(fixation + Vec3(0, 0.05, 0));
  EXPECT_GT(left.pixel.x(), k.cx + 10);
  see(fixation + Vec3(0, 0, 0.05));
  EXPECT_LT(left.pixel.y(), k.cy - 10);
}

TEST_F(Stereo, ExactPixelsGiveTheExactPoint) {
  for (const Vec3& p : {fixation, Vec3(-0.45, 0.1, 0.2), Vec3(-0.4, -0.08, 0.15),
                        Vec3(-0.7, 0.05, 0.35)}) {
    see(p);
    const StereoPoint s = triangulate(left, right, params);
    ASSERT_EQ(s.reject, StereoReject::None) << to_string(s.reject) << " " << p.transpose();
    EXPECT_LT((s.position - p).norm(), 1e-6);
    EXPECT_LT(s.reprojection, 1e-4);
    EXPECT_GT(s.disparity, 10);
    EXPECT_GT(s.depth_left, 0.1);
  }
}

TEST_F(Stereo, DistortedPixelsAreUndistortedFirst) {
  k.k1 = -0.35;
  k.k2 = 0.15;
  k.p1 = 0.001;
  left.intrinsics = right.intrinsics = k;
  const Vec3 p(-0.4, 0.12, 0.15);
  see(p);
  const StereoPoint s = triangulate(left, right, params);
  ASSERT_EQ(s.reject, StereoReject::None);
  EXPECT_LT((s.position - p).norm(), 1e-5);
}

TEST_F(Stereo, CovarianceIsLongestAlongTheLineOfSight) {
  see(fixation);
  const StereoPoint s = triangulate(left, right, params);
  Eigen::SelfAdjointEigenSolver<Mat3> eig(s.covariance);
  const Vec3 along = eig.eigenvectors().col(2);
  const Vec3 sight = (fixation - Vec3(-0.056, 0, 0.347)).normalized();
  EXPECT_GT(std::abs(along.dot(sight)), 0.99);
  // Depth from a 0.5 px centroid error at half a metre: about a centimetre.
  EXPECT_NEAR(std::sqrt(eig.eigenvalues()(2)), 0.0118, 0.003);
  EXPECT_LT(std::sqrt(eig.eigenvalues()(0)), 0.0015);
}

TEST_F(Stereo, BadMeasurementsAreRejected) {
  see(fixation);
  StereoView l = left, r = right;
  l.pixel.x() = std::nan("");
  EXPECT_EQ(triangulate(l, r, params).reject, StereoReject::NonFinite);
  l = left;
  l.pose.translation().x() = INFINITY;
  EXPECT_EQ(triangulate(l, r, params).reject, StereoReject::NonFinite);
  l = left;
  l.pixel = Vec2(-3, 100);
  EXPECT_EQ(triangulate(l, r, params).reject, StereoReject::OutOfView);
  l = left;
  l.touches_border = true;
  EXPECT_EQ(triangulate(l, r, params).reject, StereoReject::OutOfView);
  // Rays that cross behind the eyes: the left blob far to the left, the right one far right.
  l = left;
  r = right;
  l.pixel.x() -= 60;
  r.pixel.x() += 60;
  EXPECT_EQ(triangulate(l, r, params).reject, StereoReject::BehindCamera);
  // Parallel rays: the same direction in both eyes (verged cameras: nearly so far away).
  const Vec3 far = Vec3(-0.056, 0, 0.347) + 200.0 * (fixation - Vec3(-0.056, 0, 0.347));
  see(far);
  EXPECT_EQ(triangulate(left, right, params).reject, StereoReject::SmallDisparity);
  // Blobs on different rows: no 3D point projects on both.
  see(fixation);
  l = left;
  l.pixel.y() += 12;
  EXPECT_EQ(triangulate(l, right, params).reject, StereoReject::Reprojection);
  // Far but still with disparity: beyond the range.
  params.max_range = 0.4;
  see(fixation);
  EXPECT_EQ(triangulate(left, right, params).reject, StereoReject::OutOfRange);
}

TEST(StereoCheckParams, ValidateNamesTheField) {
  StereoCheckParams p;
  p.min_depth = 0;
  try {
    p.validate();
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.where().field, "perception.stereo.stereo.min_depth");
  }
}

}  // namespace
}  // namespace periskin
