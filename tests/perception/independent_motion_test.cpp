#include "perception/independent_motion.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "perception/cv_bridge.h"

namespace periskin {
namespace {

// A textured world: smoothed noise, wider than the image so that turning the eye
// shows more of it.
cv::Mat texture(int w, int h, std::uint64_t seed) {
  cv::Mat noise(h, w, CV_8UC1);
  cv::RNG rng(seed);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 255);
  cv::GaussianBlur(noise, noise, cv::Size(0, 0), 2.0);
  cv::normalize(noise, noise, 0, 255, cv::NORM_MINMAX);
  return noise;
}

Mat3 yaw(double rad) {
  return Eigen::AngleAxisd(rad, Vec3::UnitY()).toRotationMatrix();  // about the camera's down axis
}

// What an eye with orientation `r` (start: identity) sees of a static textured far world,
// with a textured disc pasted at `disc` (px) when given.
cv::Mat view(const cv::Mat& world, const CameraIntrinsics& k, const Mat3& r,
             std::optional<cv::Point2f> disc, const cv::Mat& disc_texture) {
  // Static points: pixel = K R^T Kw^-1 world pixel, the world image being the view at
  // r = I of a wider camera (80 and 60 px more on each side), so the border never shows.
  const cv::Matx33d kk = camera_matrix(k);
  CameraIntrinsics wide = k;
  wide.width += 160;
  wide.height += 120;
  wide.cx += 80;
  wide.cy += 60;
  cv::Matx33d rt;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) rt(i, j) = r(j, i);
  const cv::Matx33d h = kk * rt * camera_matrix(wide).inv();
  cv::Mat out;
  cv::warpPerspective(world, out, h, cv::Size(k.width, k.height), cv::INTER_LINEAR,
                      cv::BORDER_REFLECT);
  if (disc) {
    cv::Mat mask = cv::Mat::zeros(out.size(), CV_8UC1);
    cv::circle(mask, *disc, 14, 255, -1, cv::LINE_8);
    // The disc carries its own texture with it (an object, not a window on the world).
    cv::Mat shifted;
    const cv::Matx23d t(1, 0, disc->x - 40, 0, 1, disc->y - 40);
    cv::warpAffine(disc_texture, shifted, t, out.size());
    shifted.copyTo(out, mask);
  }
  return out;
}

struct Motion : ::testing::Test {
  CameraIntrinsics k;
  cv::Mat world = texture(480, 360, 7);
  cv::Mat object = texture(80, 80, 11);
};

TEST_F(Motion, AMovingObjectIsFoundWhileTheEyeStaysStill) {
  IndependentMotion m;
  for (int i = 0; i < 6; ++i) {
    const cv::Point2f disc(120.0f + 2.0f * float(i), 100.0f + 1.0f * float(i));
    m.process(view(world, k, Mat3::Identity(), disc, object), k, Mat3::Identity());
    if (i < m.params().lag) {
      EXPECT_TRUE(m.blobs().empty());  // nothing to compare with yet
      continue;
    }
    ASSERT_FALSE(m.blobs().empty()) << "image " << i;
    EXPECT_NEAR(m.blobs().front().centre.x(), disc.x, 8);
    EXPECT_NEAR(m.blobs().front().centre.y(), disc.y, 8);
    EXPECT_EQ(m.blobs().size(), 1u);
  }
}

TEST_F(Motion, TheEyesOwnRotationIsDiscounted) {
  IndependentMotion m;
  int fast = 0;
  for (int i = 0; i < 8; ++i) {
    const Mat3 r = yaw(deg2rad(0.8) * i);  // 0.8 deg per image: ~3 px of flow
    m.process(view(world, k, r, std::nullopt, object), k, r);
    if (i < m.params().lag) continue;
    for (const FlowVector& f : m.flow()) fast += (f.to - f.from).norm() > 6;
    EXPECT_TRUE(m.blobs().empty()) << "image " << i << ": " << m.blobs().size() << " blobs";
  }
  // The flow itself is large: without the prediction every point would move.
  EXPECT_GT(fast, 500);
}

TEST_F(Motion, TheWrongRotationLeavesTheWorldMoving) {
  // The same images with the eye believed still: the whole world "moves".
  IndependentMotion m;
  int independent = 0, total = 0;
  for (int i = 0; i < 6; ++i) {
    const Mat3 r = yaw(deg2rad(0.8) * i);
    m.process(view(world, k, r, std::nullopt, object), k, Mat3::Identity());
    for (const FlowVector& f : m.flow()) {
      independent += f.independent;
      ++total;
    }
  }
  EXPECT_GT(total, 0);
  EXPECT_GT(independent, total * 9 / 10);
}

TEST_F(Motion, AMovingObjectIsFoundWhileTheEyeTurns) {
  IndependentMotion m;
  for (int i = 0; i < 8; ++i) {
    const Mat3 r = yaw(deg2rad(0.8) * i);
    const cv::Point2f disc(200.0f - 2.5f * float(i), 130.0f);
    m.process(view(world, k, r, disc, object), k, r);
    if (i < m.params().lag) continue;
    ASSERT_FALSE(m.blobs().empty()) << "image " << i;
    EXPECT_NEAR(m.blobs().front().centre.x(), disc.x, 8);
    EXPECT_NEAR(m.blobs().front().centre.y(), disc.y, 8);
  }
}

TEST(MotionParams, ValidateNamesTheField) {
  MotionParams p;
  p.window = 4;
  try {
    p.validate();
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.where().field, "perception.stereo.motion.window");
  }
  p = {};
  p.lag = 0;
  EXPECT_THROW(p.validate(), Error);
  p = {};
  p.residual = std::nan("");
  EXPECT_THROW(p.validate(), Error);
  EXPECT_THROW(IndependentMotion{p}, Error);
}

}  // namespace
}  // namespace periskin
