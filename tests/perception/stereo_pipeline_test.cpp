// The stereo pipeline's contract without GL (the rendered-image tests are StereoGLTest).
#include "perception/stereo_pipeline.h"
#include "perception/stereo_perception.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"

namespace periskin {
namespace {

TEST(StereoPipeline, ImagesMustMatchTheirIntrinsics) {
  StereoPipeline p;
  const Image small(160, 120);
  const Image ok(320, 240);
  const CameraIntrinsics k;
  EXPECT_THROW(p.process(0, {&small, Iso3::Identity(), k}, {&ok, Iso3::Identity(), k}), Error);
  EXPECT_THROW(p.process(0, {nullptr, Iso3::Identity(), k}, {&ok, Iso3::Identity(), k}), Error);
  CameraIntrinsics bad = k;
  bad.fx = -1;
  EXPECT_THROW(p.process(0, {&ok, Iso3::Identity(), bad}, {&ok, Iso3::Identity(), k}), Error);
  EXPECT_EQ(p.counters().pairs, 0u);
}

TEST(StereoPipeline, NothingMovingNothingSeen) {
  StereoPipeline p;
  const Image grey(320, 240, 0x808080ff);
  const CameraIntrinsics k;
  Iso3 right = Iso3::Identity();
  right.translation().x() = 0.068;
  for (int i = 0; i < 10; ++i) p.process(i / 30.0, {&grey, Iso3::Identity(), k}, {&grey, right, k});
  EXPECT_EQ(p.counters().pairs, 10u);
  EXPECT_TRUE(p.objects().empty());
  EXPECT_EQ(p.counters().tracks_started, 0u);
  EXPECT_TRUE(p.overlay(Eye::Left).flow.empty());  // a flat image has nothing to follow
}

TEST(StereoPipeline, NonFinitePosesAreCounted) {
  StereoPipeline p;
  const Image grey(320, 240, 0x808080ff);
  const CameraIntrinsics k;
  Iso3 nan = Iso3::Identity();
  nan.translation().z() = std::nan("");
  p.process(0, {&grey, nan, k}, {&grey, Iso3::Identity(), k});
  EXPECT_EQ(p.counters().rejected_non_finite, 1u);
  EXPECT_EQ(p.counters().rejected(), 1u);
}

TEST(StereoParams, ValidateReachesEveryStage) {
  auto field_of = [](const StereoParams& s) {
    try {
      s.validate();
    } catch (const Error& e) {
      return e.where().field;
    }
    return std::string();
  };
  StereoParams s;
  EXPECT_EQ(field_of(s), "");
  s.motion.grid_step = 0;
  EXPECT_EQ(field_of(s), "perception.stereo.motion.grid_step");
  s = {};
  s.tracker.particles = 0;
  EXPECT_EQ(field_of(s), "perception.stereo.tracker.particles");
  s = {};
  s.stereo.max_range = -1;
  EXPECT_EQ(field_of(s), "perception.stereo.stereo.max_range");
  s = {};
  s.stereo.min_partial_fill = 1.5;
  EXPECT_EQ(field_of(s), "perception.stereo.stereo.min_partial_fill");
  s = {};
  s.stereo.partial_pixel_noise = 0;
  EXPECT_EQ(field_of(s), "perception.stereo.stereo.partial_pixel_noise");
  s = {};
  s.stereo.partial_size_tolerance = -0.1;
  EXPECT_EQ(field_of(s), "perception.stereo.stereo.partial_size_tolerance");
  s = {};
  s.filter.max_coast = std::nan("");
  EXPECT_EQ(field_of(s), "perception.stereo.filter.max_coast");
  s = {};
  s.seed_similarity = 3;
  EXPECT_EQ(field_of(s), "perception.stereo.seed_similarity");
  EXPECT_THROW(StereoPipeline(s, 1), Error);
}

TEST(StereoPerception, AsksForPairsOnAFixedClockAndCountsTheMissing) {
  StereoPerception eyes;
  Rng rng(1);
  ASSERT_TRUE(eyes.images_due());
  EXPECT_DOUBLE_EQ(*eyes.images_due(), 0.0);
  const Image grey(320, 240, 0x808080ff);
  Iso3 right = Iso3::Identity();
  right.translation().x() = 0.068;
  EyeImages pair{0.0, &grey, &grey, Iso3::Identity(), right, {}, {}};
  eyes.take_images(pair);
  EXPECT_NEAR(*eyes.images_due(), 1.0 / 30, 1e-12);
  pair.stamp = 1.0 / 30;
  eyes.take_images(pair);
  EXPECT_NEAR(*eyes.images_due(), 2.0 / 30, 1e-12);
  EXPECT_EQ(eyes.pairs(), 2u);
  EXPECT_EQ(eyes.pipeline().counters().pairs, 2u);
  // Nobody renders: after a second, about 30 pairs were missed and the clock went on.
  for (int tick = 67; tick <= 1067; ++tick) eyes.update(tick * 0.001, {}, rng);
  EXPECT_GE(eyes.missed_pairs(), 28u);
  EXPECT_LE(eyes.missed_pairs(), 30u);
  EXPECT_GT(*eyes.images_due(), 1.0);
  EXPECT_LE(*eyes.images_due(), 1.067 + 1.0 / 30);
  EXPECT_TRUE(eyes.objects().empty());
  EXPECT_EQ(eyes.name(), "stereo");
  EXPECT_THROW(eyes.take_images({0.0, nullptr, &grey, {}, {}, {}, {}}), Error);
}

TEST(StereoPerceptionParams, ValidateNamesTheField) {
  StereoPerceptionParams p;
  p.rate = 0;
  try {
    p.validate();
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.where().field, "perception.rate");
  }
  p = {};
  p.pipeline.tracker.particles = 0;
  EXPECT_THROW(StereoPerception(p, 1), Error);
}

}  // namespace
}  // namespace periskin
