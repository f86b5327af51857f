#include "control/gaze_controller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "core/error.h"

namespace periskin {
namespace {

const RobotModel& icub() {
  static const RobotModel m = RobotModel::icub_v2();
  return m;
}

// Reachable targets around the hands' workspace, in the root frame (x backward, y right).
const Vec3 kTargets[] = {Vec3(-0.35, 0.0, 0.30),  Vec3(-0.30, -0.15, 0.10),
                         Vec3(-0.30, 0.20, 0.03), Vec3(-0.25, 0.10, 0.45),
                         Vec3(-0.45, -0.05, 0.0), Vec3(-0.20, -0.25, 0.15)};

Vec3 eye_position(const JointVector& q, Side side) {
  const ChainId c = side == Side::Left ? ChainId::LeftEye : ChainId::RightEye;
  return icub().chain(c).frames(icub().chain_angles(c, q)).back().translation();
}

Vec3 optical_axis(const JointVector& q, Side side) {
  const ChainId c = side == Side::Left ? ChainId::LeftEye : ChainId::RightEye;
  return icub().chain(c).frames(icub().chain_angles(c, q)).back().linear().col(2);
}

bool head_within_limits(const JointVector& q) {
  for (int j = kNeckPitch; j <= kEyesVergence; ++j) {
    const JointInfo& info = icub().joints()[static_cast<std::size_t>(j)];
    if (q[j] < info.min - 1e-9 || q[j] > info.max + 1e-9) return false;
  }
  return true;
}

TEST(Gaze, OpticalAxisIsTheEyeFramesZ) {
  const JointVector q = JointVector::Zero();
  for (Side side : {Side::Left, Side::Right}) {
    // At the zero pose the optical axis points forward, along -x of the root frame.
    EXPECT_LT((optical_axis(q, side) - Vec3(-1, 0, 0)).norm(), 1e-9);
    const Vec3 ahead = eye_position(q, side) + 0.4 * Vec3(-1, 0, 0);
    EXPECT_LT(optical_axis_distance(icub(), q, side, ahead), 1e-9);
    const Vec3 aside = ahead + Vec3(0, 0, 0.05);
    EXPECT_NEAR(optical_axis_distance(icub(), q, side, aside), 0.05, 1e-9);
    const Vec3 behind = eye_position(q, side) + Vec3(0.1, 0, 0);
    EXPECT_NEAR(optical_axis_distance(icub(), q, side, behind), 0.1, 1e-9);
  }
}

TEST(Gaze, FixationPutsBothOpticalAxesThroughTheTarget) {
  for (const Vec3& t : kTargets) {
    const Fixation f = solve_fixation(icub(), icub().home(), t);
    EXPECT_LT(f.left_error, 1e-4) << t.transpose();
    EXPECT_LT(f.right_error, 1e-4) << t.transpose();
    EXPECT_TRUE(head_within_limits(f.q));
    EXPECT_EQ(f.q[kNeckRoll], 0.0);
    EXPECT_GT(f.q[kEyesVergence], 0.0);  // converging on a near target
    // Torso and arms are untouched.
    EXPECT_EQ(f.q.head(kNeckPitch), icub().home().head(kNeckPitch));
    // Independent check: the axes, from the eye chains' forward kinematics.
    for (Side side : {Side::Left, Side::Right}) {
      const Vec3 d = t - eye_position(f.q, side);
      const Vec3 z = optical_axis(f.q, side);
      EXPECT_GT(d.dot(z), 0) << "target behind the eye";
      EXPECT_LT((d - d.dot(z) * z).norm(), 1e-4);
    }
  }
}

TEST(Gaze, FixationDependsOnTheTorsoAndTheTargetOnly) {
  const Vec3 t = kTargets[1];
  JointVector a = icub().home(), b = icub().posture("look_at_hand");
  b.head(kNeckPitch) = a.head(kNeckPitch);  // same torso and arms, another head pose
  const Fixation fa = solve_fixation(icub(), a, t), fb = solve_fixation(icub(), b, t);
  EXPECT_LT((fa.q - fb.q).cwiseAbs().maxCoeff(), 1e-6);
}

// Follow a target from the straight-ahead pose, integrating the commands like the simulation.
TEST(Gaze, ConvergesSmoothlyWithinSpeedLimits) {
  const GazeParams p;
  const double dt = 1e-3;
  for (const Vec3& t : kTargets) {
    GazeController gaze;
    JointVector q = icub().home();
    const std::vector<GazeObject> seen = {{3, t}};
    JointVector last = JointVector::Zero();
    double in_view = -1;  // first time both axes pass within 1 cm
    for (int i = 0; i < 3000; ++i) {
      const JointVector qdot = gaze.update(icub(), q, seen, dt);
      if (in_view < 0 && gaze.status().fixation_error < 0.01) in_view = i * dt;
      for (int j = 0; j < kNumJoints; ++j) {
        const JointInfo& info = icub().joints()[static_cast<std::size_t>(j)];
        if (j < kNeckPitch) {
          ASSERT_EQ(qdot[j], 0.0);  // head and eyes only
        }
        ASSERT_LE(std::abs(qdot[j]), p.speed_fraction * info.max_velocity + 1e-12) << info.name;
        const double accel = j >= kEyesTilt ? p.eye_acceleration : p.neck_acceleration;
        ASSERT_LE(std::abs(qdot[j] - last[j]), accel * dt + 1e-12) << info.name << " jumps";
      }
      last = qdot;
      q = icub().clamp(q + qdot * dt);
    }
    const GazeStatus& s = gaze.status();
    EXPECT_TRUE(s.tracking);
    EXPECT_EQ(s.target_id, 3);
    EXPECT_TRUE(s.goal_exact);
    // The acceptance figure: both optical axes pass within 1 cm of the target.
    EXPECT_LT(optical_axis_distance(icub(), q, Side::Left, t), 0.01) << t.transpose();
    EXPECT_LT(optical_axis_distance(icub(), q, Side::Right, t), 0.01) << t.transpose();
    EXPECT_LT(s.fixation_error, 0.01);
    EXPECT_TRUE(head_within_limits(q));
    // The eyes fixate from the moving head: the target is in view well before the neck
    // arrives (the neck alone, at 60 deg/s, needs over a second for these targets).
    EXPECT_GE(in_view, 0.0);
    EXPECT_LT(in_view, 0.6) << t.transpose();
  }
}

TEST(Gaze, LooksStraightAheadWhenNothingIsInReach) {
  GazeController gaze;
  JointVector q = icub().posture("look_at_hand");
  const std::vector<GazeObject> far = {{1, Vec3(-1.5, 0, 0.3)}};
  for (int i = 0; i < 4000; ++i) q = icub().clamp(q + gaze.update(icub(), q, far, 1e-3) * 1e-3);
  EXPECT_FALSE(gaze.status().tracking);
  EXPECT_EQ(gaze.status().target_id, -1);
  for (int j = kNeckPitch; j <= kEyesVergence; ++j) EXPECT_NEAR(q[j], 0.0, 1e-3) << j;
}

TEST(Gaze, TheNearestObjectInReachWinsAndKeepsTheGaze) {
  GazeController gaze;
  const JointVector q = icub().home();
  std::vector<GazeObject> seen = {
      {7, Vec3(-0.5, 0, 0.3)}, {9, Vec3(-0.3, 0.1, 0.2)}, {11, Vec3(-0.9, 0, 0)}};
  gaze.update(icub(), q, seen, 1e-3);
  EXPECT_EQ(gaze.status().target_id, 9);
  EXPECT_TRUE(gaze.status().target.isApprox(seen[1].position));
  // Object 7 comes a little nearer than 9, by less than the switch margin: the gaze stays.
  const double d9 = seen[1].position.norm();
  seen[0].position = seen[0].position.normalized() * (d9 - 0.5 * GazeParams{}.switch_margin);
  gaze.update(icub(), q, seen, 1e-3);
  EXPECT_EQ(gaze.status().target_id, 9);
  // Clearly nearer: it takes the gaze.
  seen[0].position = seen[0].position.normalized() * (d9 - 2 * GazeParams{}.switch_margin);
  gaze.update(icub(), q, seen, 1e-3);
  EXPECT_EQ(gaze.status().target_id, 7);
}

TEST(Gaze, UnreachableDirectionsStayWithinTheLimits) {
  // Straight up over the head and far to the side: beyond the neck and eye limits.
  for (const Vec3& t : {Vec3(-0.05, 0.0, 0.69), Vec3(0.25, -0.5, 0.3), Vec3(-0.02, 0.0, -0.6)}) {
    GazeController gaze;
    JointVector q = icub().home();
    const std::vector<GazeObject> seen = {{1, t}};
    for (int i = 0; i < 3000; ++i) {
      const JointVector qdot = gaze.update(icub(), q, seen, 1e-3);
      ASSERT_TRUE(all_finite(qdot));
      q += qdot * 1e-3;  // unclamped: the command alone keeps the joints inside
      ASSERT_TRUE(head_within_limits(q)) << t.transpose();
    }
    EXPECT_TRUE(gaze.status().tracking);
    EXPECT_FALSE(gaze.status().goal_exact) << t.transpose();
  }
}

TEST(Gaze, BadObjectsAreIgnoredAndCounted) {
  GazeController gaze;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<GazeObject> seen = {{1, Vec3(nan, 0, 0)},
                                        {2, Vec3(std::numeric_limits<double>::infinity(), 0, 0)},
                                        {3, Vec3(-0.3, 0, 0.2)}};
  const JointVector qdot = gaze.update(icub(), icub().home(), seen, 1e-3);
  EXPECT_TRUE(all_finite(qdot));
  EXPECT_EQ(gaze.status().ignored_objects, 2);
  EXPECT_EQ(gaze.status().target_id, 3);
  JointVector bad = icub().home();
  bad[kNeckYaw] = nan;
  EXPECT_EQ(gaze.update(icub(), bad, seen, 1e-3), JointVector::Zero());
}

std::string rejected_field(const std::function<void(GazeParams&)>& change) {
  GazeParams p;
  change(p);
  try {
    GazeController g(p);
  } catch (const Error& e) {
    return e.where().field;
  }
  return "(accepted)";
}

TEST(Gaze, AbsurdParametersAreRejectedNamingTheField) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(rejected_field([](auto& p) { p.reach_radius = -1; }), "control.gaze.reach_radius");
  EXPECT_EQ(rejected_field([&](auto& p) { p.reach_radius = nan; }), "control.gaze.reach_radius");
  EXPECT_EQ(rejected_field([](auto& p) { p.neck_time = 0; }), "control.gaze.neck_time");
  EXPECT_EQ(rejected_field([](auto& p) { p.eye_time = 100; }), "control.gaze.eye_time");
  EXPECT_EQ(rejected_field([](auto& p) { p.speed_fraction = 2; }), "control.gaze.speed_fraction");
  EXPECT_EQ(rejected_field([](auto& p) { p.switch_margin = -0.1; }), "control.gaze.switch_margin");
  EXPECT_EQ(rejected_field([](auto& p) { p.neck_acceleration = 0; }),
            "control.gaze.neck_acceleration");
  EXPECT_EQ(rejected_field([](auto& p) { p.reach_radius = 0.8; }), "(accepted)");
  GazeController g;
  std::vector<GazeObject> none;
  try {
    g.update(icub(), icub().home(), none, -1e-3);
    ADD_FAILURE() << "negative dt accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.where().field, "control.dt");
  }
}

TEST(Gaze, DisabledGivesNoCommand) {
  GazeParams p;
  p.enabled = false;
  GazeController g(p);
  const std::vector<GazeObject> seen = {{3, Vec3(-0.3, 0, 0.2)}};
  EXPECT_EQ(g.update(icub(), icub().home(), seen, 1e-3), JointVector::Zero());
  EXPECT_FALSE(g.status().tracking);
}

}  // namespace
}  // namespace periskin
