#include "perception/object_filter.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "core/rng.h"

namespace periskin {
namespace {

// Stereo-like noise, as measured on rendered images at half a metre (StereoGLTest):
// 0.5 mm sideways, 3 mm along the line of sight (x).
Mat3 covariance() {
  return Vec3(0.003 * 0.003, 0.0005 * 0.0005, 0.0005 * 0.0005).asDiagonal();
}

Vec3 noisy(const Vec3& p, Rng& rng) {
  return p + Vec3(rng.gaussian(0, 0.003), rng.gaussian(0, 0.0005), rng.gaussian(0, 0.0005));
}

TEST(ObjectFilter, ConstantVelocitySettles) {
  for (MotionModel model : {MotionModel::ConstantVelocity, MotionModel::ConstantAcceleration}) {
    FilterParams p;
    p.model = model;
    ObjectFilter f(p);
    Rng rng(4);
    const Vec3 start(-0.6, 0.1, 0.2), v(0.10, -0.03, -0.02);
    double worst = 0;
    for (int i = 0; i < 90; ++i) {  // 3 s at 30 Hz
      const double t = i / 30.0;
      f.update(t, noisy(start + v * t, rng), covariance());
      if (t > 1.5) worst = std::max(worst, (f.velocity() - v).norm());
    }
    EXPECT_LT(worst, 0.03)
        << (model == MotionModel::ConstantVelocity ? "constant velocity" : "acceleration");
    EXPECT_LT((f.position() - (start + v * (89 / 30.0))).norm(), 0.01);
  }
}

TEST(ObjectFilter, PredictsBetweenMeasurements) {
  ObjectFilter f;
  const Vec3 v(0, 0.1, 0);
  for (int i = 0; i < 60; ++i) f.update(i / 30.0, Vec3(-0.5, 0, 0) + v * (i / 30.0), covariance());
  const double t = 59 / 30.0;
  EXPECT_NEAR(f.position(t + 0.2).y(), f.position(t).y() + 0.1 * 0.2, 2e-3);
  EXPECT_NEAR(f.velocity(t + 0.2).y(), 0.1, 5e-3);
}

TEST(ObjectFilter, GatesOutliersAndRestartsAfterSeveral) {
  FilterParams p;
  p.max_outliers = 3;
  ObjectFilter f(p);
  EXPECT_EQ(f.update(0, Vec3(-0.5, 0, 0), covariance()), ObjectFilter::Update::Started);
  for (int i = 1; i < 30; ++i)
    EXPECT_EQ(f.update(i / 30.0, Vec3(-0.5, 0, 0), covariance()), ObjectFilter::Update::Accepted);
  // A jump of 20 cm is not the same object moving.
  const Vec3 jump(-0.3, 0, 0);
  EXPECT_EQ(f.update(1.0, jump, covariance()), ObjectFilter::Update::Gated);
  EXPECT_NEAR(f.position().x(), -0.5, 0.01);  // the state ignored it
  EXPECT_EQ(f.update(1.04, jump, covariance()), ObjectFilter::Update::Gated);
  EXPECT_EQ(f.update(1.07, jump, covariance()), ObjectFilter::Update::Gated);
  EXPECT_EQ(f.update(1.10, jump, covariance()), ObjectFilter::Update::Restarted);
  EXPECT_NEAR(f.position().x(), -0.3, 1e-9);
  EXPECT_THROW(f.update(1.2, Vec3(std::nan(""), 0, 0), covariance()), Error);
}

TEST(FilterParams, ValidateNamesTheField) {
  FilterParams p;
  p.process_noise = -1;
  try {
    p.validate();
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.where().field, "perception.stereo.filter.process_noise");
  }
}

}  // namespace
}  // namespace periskin
