// The stereo pipeline with real OpenCV on real rendered eye images (StereoGLTest):
// the robot's body and an orange ball rendered from the true eye poses.
#include "perception/stereo_pipeline.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "eye_rig.h"

namespace periskin {
namespace {

using testing::EyeRig;

constexpr double kFrame = 1.0 / 30.0;  // the eye cameras' rate

// The pixels of the orange ball in an image (what a colour filter sees of it).
int orange_pixels(const Image& image) {
  int n = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      n += p[0] > 60 && p[0] > p[1] + 30 && p[1] > p[2] + 20;
    }
  return n;
}

// The area (px) of a sphere's disc in one eye.
double expected_area(const EyeRig& rig, Side side, const Vec3& centre, double radius) {
  const double z = (rig.eye_pose(side).inverse() * centre).norm();
  const double r = rig.intrinsics.fx * radius / std::sqrt(z * z - radius * radius);
  return kPi * r * r;
}

TEST(StereoGLTest, TriangulationErrorUnderOneCentimetreAtHalfAMetre) {
  EyeRig rig;
  // Half a metre from the eyes, 30 degrees down, sweeping sideways at 5 cm/s.
  const Vec3 eyes = 0.5 * (rig.eye_pose(Side::Left).translation() +
                           rig.eye_pose(Side::Right).translation());
  const Vec3 centre = eyes + 0.5 * Vec3(-std::cos(deg2rad(30)), 0, -std::sin(deg2rad(30)));
  rig.fixate(centre);
  rig.spheres.push_back({centre - Vec3(0, 0.08, 0)});
  StereoPipeline eyes_pipeline({}, 1);
  double worst = 0, sum = 0;
  int n = 0;
  for (int i = 0; i < 70; ++i) {
    const double t = i * kFrame;
    rig.spheres[0].centre = centre + Vec3(0, -0.08 + 0.05 * t, 0);
    rig.observe(eyes_pipeline, t);
    if (eyes_pipeline.last_measurement() && eyes_pipeline.last_measurement_time() == t) {
      const double distance = (rig.spheres[0].centre - eyes).norm();
      ASSERT_NEAR(distance, 0.5, 0.01);
      const double e = (*eyes_pipeline.last_measurement() - rig.spheres[0].centre).norm();
      worst = std::max(worst, e);
      sum += e;
      ++n;
    }
  }
  std::printf("triangulation at 0.5 m: %d measurements, mean error %.2f mm, worst %.2f mm\n", n,
              1000 * sum / std::max(n, 1), 1000 * worst);
  EXPECT_GT(n, 60);  // a track within the first few images, then every pair
  EXPECT_LT(worst, 0.01);
  EXPECT_EQ(eyes_pipeline.counters().tracks_started, 1u);
  EXPECT_EQ(eyes_pipeline.counters().rejected(), 0u);
  // The radius from the blobs' size.
  ASSERT_EQ(eyes_pipeline.objects().size(), 1u);
  EXPECT_NEAR(eyes_pipeline.objects()[0].radius, 0.03, 0.004);
}

TEST(StereoGLTest, VelocityErrorUnderThreeCentimetresPerSecondOnceSettled) {
  EyeRig rig;
  // An approach of the left forearm at 10 cm/s, the eyes fixating a point on the way.
  const Vec3 start(-0.55, -0.20, 0.24), end(-0.22, -0.19, 0.07);
  const Vec3 velocity = (end - start).normalized() * 0.10;
  rig.fixate(0.5 * (start + end));
  rig.spheres.push_back({start});
  StereoPipeline eyes_pipeline({}, 1);
  double worst = 0;
  int settled = 0;
  double first_track = -1;
  for (int i = 0; i < 70; ++i) {  // 2.7 s
    const double t = i * kFrame;
    rig.spheres[0].centre = start + velocity * t;
    rig.observe(eyes_pipeline, t);
    if (eyes_pipeline.objects().empty()) continue;
    if (first_track < 0) first_track = t;
    if (t < first_track + 1.0) continue;  // the filter settles
    const TrackedObject& o = eyes_pipeline.objects()[0];
    worst = std::max(worst, (o.velocity - velocity).norm());
    EXPECT_LT((o.position - rig.spheres[0].centre).norm(), 0.015) << "t = " << t;
    ++settled;
  }
  std::printf("velocity at 10 cm/s: track from %.2f s, worst error %.1f mm/s over %d images\n",
              first_track, 1000 * worst, settled);
  EXPECT_GE(first_track, 0);
  EXPECT_LT(first_track, 0.5);
  EXPECT_GT(settled, 30);
  EXPECT_LT(worst, 0.03);
}

TEST(StereoGLTest, TrackRegainedWithinHalfASecondBehindTheOtherArm) {
  EyeRig rig;
  // The ball crosses behind the right forearm (seen from the eyes), from its inner side
  // to its outer side, at 15 cm/s.
  const Vec3 start(-0.24, 0.14, -0.13), velocity(0, 0.15, 0);
  rig.fixate(Vec3(-0.22, 0.24, -0.02));
  rig.spheres.push_back({start});
  StereoPipeline eyes_pipeline({}, 1);
  bool hidden = false, tracked_before = false;
  double reappeared = -1, regained = -1, worst = 0;
  for (int i = 0; i < 70; ++i) {
    const double t = i * kFrame;
    const Vec3 c = start + velocity * t;
    rig.spheres[0].centre = c;
    const EyeRig::Pair pair = rig.observe(eyes_pipeline, t);
    const double share_left = orange_pixels(pair.left) / expected_area(rig, Side::Left, c, 0.03);
    const double share_right =
        orange_pixels(pair.right) / expected_area(rig, Side::Right, c, 0.03);
    if (!hidden && !eyes_pipeline.objects().empty()) tracked_before = true;
    if (share_left < 0.2 && share_right < 0.2) hidden = true;
    if (hidden && reappeared < 0 && share_left > 0.9 && share_right > 0.9) reappeared = t;
    const bool measured_now = eyes_pipeline.last_measurement_time() == t &&
                              eyes_pipeline.last_measurement() &&
                              (*eyes_pipeline.last_measurement() - c).norm() < 0.02;
    if (reappeared >= 0 && regained < 0 && measured_now) regained = t;
    // Partly hidden, the blob's area centroid is off (a pixel of disparity is 1.7 cm of
    // depth at half a metre): while more than half of the ball shows, the centre of its
    // outline is measured instead; when less shows, nothing is. Either way no measurement
    // is off by more than 2 cm.
    if (eyes_pipeline.last_measurement_time() == t && eyes_pipeline.last_measurement())
      worst = std::max(worst, (*eyes_pipeline.last_measurement() - c).norm());
  }
  std::printf("occlusion: reappeared at %.3f s, regained at %.3f s; partly hidden: %llu measured "
              "by the outline, %llu rejected; worst accepted error %.1f mm\n",
              reappeared, regained,
              static_cast<unsigned long long>(eyes_pipeline.counters().partial_measurements),
              static_cast<unsigned long long>(eyes_pipeline.counters().rejected_occluded),
              1000 * worst);
  ASSERT_TRUE(tracked_before) << "no track before the ball went behind the arm";
  ASSERT_TRUE(hidden) << "the arm never hid the ball: the test's geometry is off";
  ASSERT_GE(reappeared, 0) << "the ball never came out";
  ASSERT_GE(regained, 0) << "the track was never regained";
  EXPECT_LE(regained - reappeared, 0.5);
  EXPECT_GT(eyes_pipeline.counters().unseen, 0u);  // the trackers searched while it was hidden
  EXPECT_GT(eyes_pipeline.counters().partial_measurements, 0u);
  EXPECT_LT(worst, 0.02) << "a measurement of the half-hidden ball got through";
}

TEST(StereoGLTest, BadMeasurementsAreRejectedAndCounted) {
  EyeRig rig;
  const Vec3 start(-0.50, 0.05, 0.15), velocity(0, -0.10, 0);
  rig.fixate(start);
  rig.spheres.push_back({start});
  StereoPipeline eyes_pipeline({}, 1);
  const Iso3 left = rig.eye_pose(Side::Left), right = rig.eye_pose(Side::Right);
  double t = 0;
  for (int i = 0; i < 20; ++i, t += kFrame) {
    rig.spheres[0].centre = start + velocity * t;
    rig.observe(eyes_pipeline, t);
  }
  ASSERT_EQ(eyes_pipeline.objects().size(), 1u);
  const StereoCounters before = eyes_pipeline.counters();
  EXPECT_EQ(before.rejected(), 0u);

  // A NaN in the believed kinematics: the pair is dropped, counted, never passed on.
  Iso3 nan_pose = left;
  nan_pose.translation().y() = std::nan("");
  rig.spheres[0].centre = start + velocity * t;
  rig.observe(eyes_pipeline, t, nan_pose, right);
  t += kFrame;
  EXPECT_EQ(eyes_pipeline.counters().rejected_non_finite, before.rejected_non_finite + 1);
  for (const TrackedObject& o : eyes_pipeline.objects()) EXPECT_TRUE(o.position.allFinite());

  // The right camera believed 4 degrees off about its optical x axis: the blobs no longer
  // sit on one epipolar line.
  Iso3 tilted = right;
  tilted.linear() = right.linear() * Eigen::AngleAxisd(deg2rad(4), Vec3::UnitX()).matrix();
  const std::uint64_t reprojection = eyes_pipeline.counters().rejected_reprojection;
  const std::uint64_t measurements = eyes_pipeline.counters().measurements;
  for (int i = 0; i < 5; ++i, t += kFrame) {
    rig.spheres[0].centre = start + velocity * t;
    rig.observe(eyes_pipeline, t, left, tilted);
  }
  EXPECT_EQ(eyes_pipeline.counters().rejected_reprojection, reprojection + 5);
  EXPECT_EQ(eyes_pipeline.counters().measurements, measurements);

  // The right camera believed turned 20 degrees outward: the rays diverge and meet behind
  // the eyes.
  Iso3 outward = right;
  outward.linear() = right.linear() * Eigen::AngleAxisd(deg2rad(20), Vec3::UnitY()).matrix();
  const std::uint64_t behind = eyes_pipeline.counters().rejected_behind;
  for (int i = 0; i < 3; ++i, t += kFrame) {
    rig.spheres[0].centre = start + velocity * t;
    rig.observe(eyes_pipeline, t, left, outward);
  }
  EXPECT_EQ(eyes_pipeline.counters().rejected_behind, behind + 3);
  EXPECT_EQ(eyes_pipeline.counters().measurements, measurements);

  // Back to the truth; then the ball leaves the images at their edge.
  for (int i = 0; i < 40; ++i, t += kFrame) {
    rig.spheres[0].centre = start + Vec3(0, -0.10, 0) * t + Vec3(0, -0.15, 0) * std::max(0.0, t - 1);
    rig.observe(eyes_pipeline, t);
  }
  EXPECT_GT(eyes_pipeline.counters().rejected_out_of_view, 0u);
  std::printf("rejected: non-finite %llu, reprojection %llu, behind %llu, out of view %llu\n",
              static_cast<unsigned long long>(eyes_pipeline.counters().rejected_non_finite),
              static_cast<unsigned long long>(eyes_pipeline.counters().rejected_reprojection),
              static_cast<unsigned long long>(eyes_pipeline.counters().rejected_behind),
              static_cast<unsigned long long>(eyes_pipeline.counters().rejected_out_of_view));
}

TEST(StereoGLTest, SameSeedSameTrack) {
  auto run = [](std::uint64_t seed) {
    EyeRig rig;
    const Vec3 start(-0.5, -0.1, 0.2), velocity(0.05, 0.08, -0.05);
    rig.fixate(start);
    rig.spheres.push_back({start});
    StereoPipeline eyes_pipeline({}, seed);
    std::vector<double> trace;
    for (int i = 0; i < 30; ++i) {
      const double t = i * kFrame;
      rig.spheres[0].centre = start + velocity * t;
      rig.observe(eyes_pipeline, t);
      for (const TrackedObject& o : eyes_pipeline.objects())
        trace.insert(trace.end(), {o.position.x(), o.position.y(), o.position.z(), o.velocity.x(),
                                   o.velocity.y(), o.velocity.z(), o.radius});
      for (const Vec3& p : eyes_pipeline.overlay(Eye::Left).particles)
        trace.insert(trace.end(), {p.x(), p.y()});
    }
    return trace;
  };
  const std::vector<double> a = run(3);
  EXPECT_GT(a.size(), 100u);
  EXPECT_EQ(a, run(3));
  EXPECT_NE(a, run(4));  // the particles follow the seed
}

// ---- A cube that turns a face into shade -------------------------------------------------
// The demos' red cube (3.5 cm) 35 cm from the eyes, drifting sideways at 5 cm/s while it
// rolls: its lit top face turns away and faces in shade come to face the eyes, lit by the
// bluish ambient only (their hue across 0/180 from the lit faces', their saturation bins
// higher). Compared as raw hue-saturation histograms (tracker.shading_tolerant = false, the
// tracker before 2026-12-25) no window resembled the reference and each eye lost the cube
// in a third of the pairs; the shading-tolerant profile keeps it in every pair.
struct CubeRun {
  int pairs = 0;         // pairs since both trackers started
  int seen[2] = {0, 0};  // of them, where each eye's tracker saw the cube
  double worst_px = 0;   // a blob's centroid against the projection of the cube's centre
  int measured = 0;      // pairs triangulated
  double worst_m = 0;    // a measurement against the cube's centre
};

CubeRun roll_a_cube(bool shading_tolerant, const Vec3& axis) {
  EyeRig rig;
  const Vec3 eyes = 0.5 * (rig.eye_pose(Side::Left).translation() +
                           rig.eye_pose(Side::Right).translation());
  const Vec3 centre = eyes + 0.35 * Vec3(-std::cos(deg2rad(35)), 0, -std::sin(deg2rad(35)));
  rig.fixate(centre);
  StereoParams params;
  params.tracker.shading_tolerant = shading_tolerant;
  StereoPipeline pipeline(params, 1);
  rig.cubes.push_back({});
  CubeRun r;
  for (int i = 0; i < 90; ++i) {  // 3 s, 180 degrees of roll
    const double t = i * kFrame;
    const Vec3 c = centre + Vec3(0, -0.06 + 0.05 * t, 0);
    rig.cubes[0].pose = Iso3(Eigen::Translation3d(c)) *
                        Eigen::AngleAxisd(deg2rad(60 * t), axis.normalized());
    rig.observe(pipeline, t);
    const EyeOverlay* o[2] = {&pipeline.overlay(Eye::Left), &pipeline.overlay(Eye::Right)};
    if (r.pairs == 0 && !(o[0]->tracking && o[1]->tracking)) continue;
    ++r.pairs;
    for (int e = 0; e < 2; ++e) {
      const Side side = e == 0 ? Side::Left : Side::Right;
      const auto px = rig.intrinsics.project(rig.eye_pose(side).inverse() * c);
      if (!o[e]->seen || !px) continue;
      ++r.seen[e];
      r.worst_px = std::max(r.worst_px, (o[e]->blob - *px).norm());
    }
    if (pipeline.last_measurement_time() == t && pipeline.last_measurement()) {
      ++r.measured;
      r.worst_m = std::max(r.worst_m, (*pipeline.last_measurement() - c).norm());
    }
  }
  std::printf("cube rolling about (%.0f, %.0f, %.0f), %s: %d pairs tracked, seen left %d, right "
              "%d, worst centroid %.2f px; %d measured, worst %.1f mm\n",
              axis.x(), axis.y(), axis.z(), shading_tolerant ? "shading-tolerant" : "raw histograms",
              r.pairs, r.seen[0], r.seen[1], r.worst_px, r.measured, 1000 * r.worst_m);
  return r;
}

TEST(StereoGLTest, ACubeThatTurnsAFaceIntoShadeStaysTracked) {
  // Across the view (its top face turns toward the eyes, then its bottom face), and about a
  // diagonal (three faces change their shade at once).
  for (const Vec3& axis : {Vec3(0, 1, 0), Vec3(1, 1, 0)}) {
    SCOPED_TRACE("axis " + std::to_string(axis.x()) + " " + std::to_string(axis.y()));
    const CubeRun r = roll_a_cube(true, axis);
    ASSERT_GE(r.pairs, 80);  // seeded within a third of a second
    EXPECT_EQ(r.seen[0], r.pairs);
    EXPECT_EQ(r.seen[1], r.pairs);
    // The centroid of a cube's outline is not quite its centre's projection.
    EXPECT_LE(r.worst_px, 2.0);
    EXPECT_GE(r.measured, r.pairs - 2);
    EXPECT_LE(r.worst_m, 0.015);
    // The raw histograms lose it (the check above could fail): 58 and 56 of 86 pairs seen
    // about the first axis, 57 and 50 of 85 about the second, when measured.
    const CubeRun raw = roll_a_cube(false, axis);
    EXPECT_LT(std::min(raw.seen[0], raw.seen[1]), 0.8 * raw.pairs);
  }
}

}  // namespace
}  // namespace periskin
