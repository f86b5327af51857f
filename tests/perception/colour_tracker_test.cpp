#include "perception/colour_tracker.h"

#include <gtest/gtest.h>

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "core/error.h"

namespace periskin {
namespace {

// An RGBA image: a grey-blue gradient (the renderer's background), an orange disc, and
// optionally a grey bar in front of it (an arm).
cv::Mat picture(const cv::Point2d& disc, double radius, std::optional<cv::Rect> bar = {}) {
  cv::Mat img(240, 320, CV_8UC4);
  for (int y = 0; y < img.rows; ++y)
    img.row(y).setTo(cv::Scalar(40 + y / 8, 44 + y / 8, 52 + y / 8, 255));
  // Shaded: brighter on the upper left, as the key light does.
  for (int y = int(disc.y - radius) - 1; y <= int(disc.y + radius) + 1; ++y)
    for (int x = int(disc.x - radius) - 1; x <= int(disc.x + radius) + 1; ++x) {
      if (x < 0 || y < 0 || x >= img.cols || y >= img.rows) continue;
      const double dx = x - disc.x, dy = y - disc.y;
      if (dx * dx + dy * dy > radius * radius) continue;
      const double light = 0.6 + 0.4 * std::clamp(-(dx + dy) / (2 * radius), -1.0, 1.0);
      img.at<cv::Vec4b>(y, x) =
          cv::Vec4b(cv::saturate_cast<uchar>(242 * light), cv::saturate_cast<uchar>(140 * light),
                    cv::saturate_cast<uchar>(25 * light), 255);
    }
  if (bar) cv::rectangle(img, *bar, cv::Scalar(180, 182, 185, 255), -1);
  return img;
}

struct Tracker : ::testing::Test {
  ColourTrackerParams params;
  cv::Mat bins;

  void start(ColourTracker& t, const cv::Point2d& at, double radius) {
    t.bin_image(picture(at, radius), bins);
    const auto ref = t.reference_histogram(bins, Vec2(at.x, at.y), 0.6 * radius);
    ASSERT_TRUE(ref);
    t.start(*ref, Vec2(at.x, at.y), radius);
  }
};

TEST_F(Tracker, FollowsAMovingDiscWithSubPixelCentroids) {
  ColourTracker t(params, 3);
  start(t, {100, 120}, 12);
  for (int i = 1; i <= 40; ++i) {
    const cv::Point2d at(100 + 3.0 * i, 120 - 1.0 * i);
    t.bin_image(picture(at, 12), bins);
    const auto m = t.update(bins);
    ASSERT_TRUE(m) << "image " << i;
    EXPECT_NEAR(m->centre.x(), at.x, 0.3) << "image " << i;
    EXPECT_NEAR(m->centre.y(), at.y, 0.3) << "image " << i;
    EXPECT_NEAR(m->radius, 12, 0.6);
    EXPECT_GT(m->similarity, 0.8);
    EXPECT_FALSE(m->touches_border);
  }
}

TEST_F(Tracker, GreyRegionsMakeNoReference) {
  ColourTracker t(params, 3);
  t.bin_image(picture({100, 120}, 12), bins);
  EXPECT_FALSE(t.reference_histogram(bins, Vec2(250, 60), 10));  // background only
  EXPECT_TRUE(t.reference_histogram(bins, Vec2(100, 120), 8));
  EXPECT_FALSE(t.reference_histogram(bins, Vec2(std::nan(""), 120), 8));
}

TEST_F(Tracker, RecoversAfterAShortOcclusion) {
  ColourTracker t(params, 5);
  start(t, {60, 120}, 12);
  const cv::Rect bar(140, 0, 50, 240);  // the disc passes behind it
  int unseen = 0, regained_after = -1;
  bool was_hidden = false;
  for (int i = 1; i <= 60; ++i) {
    const cv::Point2d at(60 + 4.0 * i, 120);
    t.bin_image(picture(at, 12, bar), bins);
    const auto m = t.update(bins);
    const bool hidden = at.x + 12 > bar.x && at.x - 12 < bar.x + bar.width;
    if (hidden && at.x - 12 > bar.x && at.x + 12 < bar.x + bar.width) {
      EXPECT_FALSE(m) << "seen through the bar at image " << i;
      was_hidden = true;
    }
    if (!m) ++unseen;
    if (was_hidden && !hidden && m && regained_after < 0) regained_after = i;
    if (was_hidden && !hidden && m) {
      EXPECT_NEAR(m->centre.x(), at.x, 1.0);
      EXPECT_NEAR(m->centre.y(), at.y, 1.0);
    }
  }
  EXPECT_TRUE(was_hidden);
  EXPECT_TRUE(t.tracking());
  ASSERT_GE(regained_after, 0);
  // Out from behind the bar at image 48 (x - 12 >= 190): seen again at once, or nearly.
  EXPECT_LE(regained_after, 50);
  EXPECT_GT(unseen, 0);
}

TEST_F(Tracker, DropsTheTrackAfterMaxUnseen) {
  params.max_unseen = 5;
  ColourTracker t(params, 5);
  start(t, {60, 120}, 12);
  cv::Mat empty = picture({-100, -100}, 12);
  t.bin_image(empty, bins);
  for (int i = 0; i < 5; ++i) {
    EXPECT_FALSE(t.update(bins));
    EXPECT_TRUE(t.tracking());
  }
  EXPECT_FALSE(t.update(bins));
  EXPECT_FALSE(t.tracking());
}

TEST_F(Tracker, SameSeedSameParticles) {
  auto run = [&](std::uint64_t seed) {
    ColourTracker t(params, seed);
    start(t, {100, 120}, 12);
    std::vector<float> trace;
    for (int i = 1; i <= 10; ++i) {
      t.bin_image(picture({100 + 2.0 * i, 120}, 12, cv::Rect(110, 0, 20, 240)), bins);
      t.update(bins);
      for (const Particle& p : t.particles()) trace.insert(trace.end(), {p.x, p.y, p.weight});
    }
    return trace;
  };
  EXPECT_EQ(run(9), run(9));
  EXPECT_NE(run(9), run(10));
}

TEST_F(Tracker, TouchingTheImageEdgeIsFlagged) {
  ColourTracker t(params, 3);
  start(t, {30, 120}, 12);
  t.bin_image(picture({5, 120}, 12), bins);
  for (int i = 0; i < 3; ++i) {
    const auto m = t.update(bins);
    if (m) {
      EXPECT_TRUE(m->touches_border);
    }
  }
}

// An arm in front of the disc's right part: the area centroid moves left, toward what
// shows; the enclosing circle of the outline stays the disc's while more than half of it
// shows, and the blob fills less of that circle the more is hidden.
TEST_F(Tracker, APartlyHiddenDiscKeepsItsOutlineCentre) {
  const cv::Point2d at(150, 120);
  const double radius = 14;
  double last_fill = 2;
  for (double hidden : {0.2, 0.35, 0.45}) {  // share of the diameter behind the bar
    ColourTracker t(params, 3);
    start(t, at, radius);
    const int edge = int(std::lround(at.x + radius - 2 * radius * hidden));
    t.bin_image(picture(at, radius, cv::Rect(edge, 60, 30, 120)), bins);
    const auto m = t.update(bins);
    ASSERT_TRUE(m) << hidden;
    EXPECT_TRUE(m->partial) << hidden;
    EXPECT_LT(m->centre.x(), at.x - 1.5) << "the centroid moves toward the visible part";
    EXPECT_NEAR(m->circle_centre.x(), at.x, 0.7) << hidden;
    EXPECT_NEAR(m->circle_centre.y(), at.y, 0.7) << hidden;
    EXPECT_NEAR(m->circle_radius, radius, 1.0) << hidden;
    EXPECT_LT(m->fill, last_fill) << hidden;
    last_fill = m->fill;
  }
  // The whole disc fills nearly all of its circle and is not partial.
  ColourTracker t(params, 3);
  start(t, at, radius);
  t.bin_image(picture(at, radius), bins);
  const auto whole = t.update(bins);
  ASSERT_TRUE(whole);
  EXPECT_FALSE(whole->partial);
  EXPECT_GT(whole->fill, 0.85);
}

// A histogram (1 x bins(), CV_32F) with `share` of its pixels in (hue bin, saturation bin)
// and the rest grey.
cv::Mat histogram_at(const ColourTrackerParams& p, int hue, int saturation, float share = 1) {
  cv::Mat h = cv::Mat::zeros(1, p.bins(), CV_32F);
  h.at<float>(0, hue * p.saturation_bins + saturation) = share;
  h.at<float>(0, p.bins() - 1) = 1 - share;
  return h;
}

// A lit red face (hue bin 0, saturation bin 5) and the same face in shade (hue bin 15 across
// 0/180, saturation bin 6) share no bin of the raw histogram; their profiles are alike, a grey
// window is not, nor another hue.
TEST(ColourTrackerProfile, ShadeMovesNoColourOutOfTheProfile) {
  ColourTrackerParams p;
  const ColourTracker tolerant(p, 1);
  p.shading_tolerant = false;
  const ColourTracker raw(p, 1);
  const cv::Mat lit = histogram_at(p, 0, 5), shaded = histogram_at(p, 15, 6, 0.7f);
  EXPECT_LT(raw.similarity(lit, shaded), 0.1);
  EXPECT_GT(tolerant.similarity(lit, shaded), 0.55);  // min_similarity
  EXPECT_NEAR(tolerant.similarity(lit, lit), 1.0, 1e-6);
  EXPECT_LT(tolerant.similarity(lit, histogram_at(p, 0, 0, 0)), 0.1);  // all grey
  EXPECT_LT(tolerant.similarity(lit, histogram_at(p, 8, 5)), 0.1);     // cyan, not red
  const cv::Mat profile = tolerant.profile(lit);
  ASSERT_EQ(profile.cols, p.hue_bins + 1);
  EXPECT_FLOAT_EQ(profile.at<float>(0, 0), 0.5f);
  EXPECT_FLOAT_EQ(profile.at<float>(0, 1), 0.25f);
  EXPECT_FLOAT_EQ(profile.at<float>(0, p.hue_bins - 1), 0.25f);  // round the circle
  EXPECT_EQ(raw.profile(lit).cols, p.bins());
}

// Empty and NaN histograms resemble nothing; a histogram of another size is an error.
TEST(ColourTrackerProfile, EmptyOrNotFiniteHistogramsResembleNothing) {
  const ColourTrackerParams p;
  const ColourTracker t(p, 1);
  const cv::Mat lit = histogram_at(p, 0, 5);
  const cv::Mat empty = cv::Mat::zeros(1, p.bins(), CV_32F);
  EXPECT_EQ(t.similarity(lit, empty), 0.0);
  EXPECT_EQ(t.similarity(empty, empty), 0.0);
  cv::Mat nan = lit.clone();
  nan.at<float>(0, 3) = std::nanf("");
  EXPECT_EQ(t.similarity(lit, nan), 0.0);
  EXPECT_THROW(t.similarity(lit, cv::Mat::zeros(1, 5, CV_32F)), Error);
}

TEST(ColourTrackerParams, ValidateNamesTheField) {
  ColourTrackerParams p;
  p.particles = 1;
  try {
    p.validate();
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.where().field, "perception.stereo.tracker.particles");
  }
  p = {};
  p.min_similarity = 2;
  EXPECT_THROW(ColourTracker(p, 1), Error);
}

}  // namespace
}  // namespace periskin
