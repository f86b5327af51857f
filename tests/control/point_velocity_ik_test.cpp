#include "control/point_velocity_ik.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>

#include "core/error.h"
#include "core/rng.h"
#include "support/test_support.h"

namespace periskin {
namespace {

const RobotModel& icub() {
  static const RobotModel m = RobotModel::icub_v2();
  return m;
}

double angle_deg(const Vec3& a, const Vec3& b) {
  return rad2deg(std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)));
}

struct Mount {
  const char* name;
  ChainId chain;
  int frame;
  Vec3 local;  // a point on the part's surface, in its frame
};

// A point on each part's skin: the forearm 4 cm off the bone (frame 7: the bone runs
// along y, wrist at 0, elbow at y = -0.141), the palm, the upper arm 3 cm off its bone
// (frame 5: the bone along y, elbow at 0), the chest's front (torso frame 2: x forward,
// y down).
const Mount kMounts[] = {
    {"l_forearm", ChainId::LeftArm, 7, Vec3(0.04, -0.07, 0.0)},
    {"r_forearm", ChainId::RightArm, 7, Vec3(0.0, -0.07, 0.035)},
    {"l_hand", ChainId::LeftArm, 9, Vec3(-0.03, 0.0, -0.011)},
    {"r_hand", ChainId::RightArm, 9, Vec3(-0.03, 0.0, 0.011)},
    {"l_upper_arm", ChainId::LeftArm, 5, Vec3(0.0, 0.07, 0.03)},
    {"chest", ChainId::Torso, 2, Vec3(0.06, -0.1, 0.0)},
};

// Finite difference: apply qdot over dt, recompute the point from forward kinematics.
// Where the arm is well conditioned (no singular value under damping_region, no joint
// at a limit) the displacement is the command; elsewhere it still makes progress along
// it and is what J qdot predicts.
TEST(PointVelocityIk, StepMovesThePointAlongTheCommand) {
  const RobotModel& robot = icub();
  const DlsParams params;
  Rng rng(5);
  const double dt = 1e-3, speed = 0.10;
  int exact = 0, total = 0;
  for (const Mount& m : kMounts) {
    for (const char* posture : {"home", "arms_forward", "hands_up", "look_at_hand"}) {
      const JointVector q = robot.posture(posture);
      const Vec3 p = chain_point(robot, q, m.chain, m.frame, m.local);
      for (int trial = 0; trial < 8; ++trial) {
        const Vec3 dir = Vec3(rng.gaussian(), rng.gaussian(), rng.gaussian()).normalized();
        PointVelocityTask task{m.chain, m.frame, p, speed * dir, false};
        const PointVelocitySolution s = solve_point_velocity(robot, q, task, params, dt);
        const JointVector q1 = q + s.qdot * dt;
        const Vec3 moved = chain_point(robot, q1, m.chain, m.frame, m.local) - p;
        const std::string what =
            std::string(m.name) + " " + posture + " trial " + std::to_string(trial);
        ++total;
        EXPECT_GT(moved.dot(dir), 0.0) << what;
        EXPECT_LT((moved - s.predicted_velocity * dt).norm(), 0.01 * speed * dt) << what;
        if (s.frozen_joints > 0 || s.smallest_singular_value < params.damping_region) continue;
        ++exact;
        EXPECT_LT(angle_deg(moved, dir), 3.0) << what;
        EXPECT_NEAR(moved.norm(), speed * dt * s.speed_scale, 0.03 * speed * dt) << what;
      }
    }
  }
  EXPECT_GT(exact, total / 3) << "too few well-conditioned cases for the test to mean much";
}

// Holding the orientation (the Cartesian controller given a zero angular velocity): the
// hand translates. P's motion is the same as without the hold (the orientation task lives
// in the position task's null space), the hand's angular velocity drops from what the
// minimum-norm motion gives (the palm turns) to about zero with the 7 arm joints, and the
// forearm (5 joints up to frame 7: 2 left over) turns less than without the hold.
TEST(PointVelocityIk, HoldingTheOrientationTranslatesThePart) {
  const RobotModel& robot = icub();
  Rng rng(11);
  const double dt = 1e-3, speed = 0.10;
  int hands = 0;
  for (const Mount& m : kMounts) {
    if (m.chain == ChainId::Torso || m.frame == 5) continue;  // the chest, the upper arm
    for (const char* posture : {"home", "arms_forward", "look_at_hand"}) {
      const JointVector q = robot.posture(posture);
      const Vec3 p = chain_point(robot, q, m.chain, m.frame, m.local);
      for (int trial = 0; trial < 8; ++trial) {
        const Vec3 dir = Vec3(rng.gaussian(), rng.gaussian(), rng.gaussian()).normalized();
        PointVelocityTask task{m.chain, m.frame, p, speed * dir, false};
        const PointVelocitySolution free = solve_point_velocity(robot, q, task, DlsParams{}, dt);
        task.hold_orientation = true;
        const PointVelocitySolution held = solve_point_velocity(robot, q, task, DlsParams{}, dt);
        const std::string what =
            std::string(m.name) + " " + posture + " trial " + std::to_string(trial);
        if (free.frozen_joints > 0 || held.frozen_joints > 0 || free.speed_scale < 1 ||
            held.speed_scale < 1 || free.smallest_singular_value < DlsParams{}.damping_region)
          continue;
        // P: the same velocity, checked by forward kinematics.
        const JointVector q1 = q + held.qdot * dt;
        const Vec3 moved = chain_point(robot, q1, m.chain, m.frame, m.local) - p;
        EXPECT_LT((moved - free.predicted_velocity * dt).norm(), 0.01 * speed * dt) << what;
        // The frame's rotation over the step, by forward kinematics.
        const Eigen::AngleAxisd turn(chain_frame(robot, q, m.chain, m.frame).linear().transpose() *
                                     chain_frame(robot, q1, m.chain, m.frame).linear());
        EXPECT_NEAR(turn.angle() / dt, held.predicted_angular_velocity.norm(), 0.01) << what;
        const double w_free = free.predicted_angular_velocity.norm();
        const double w_held = held.predicted_angular_velocity.norm();
        if (m.frame == 9) {
          ++hands;
          EXPECT_GT(w_free, 0.1) << what;  // rad/s: the palm turns without the hold
          EXPECT_LT(w_held, 0.02) << what;
        } else {
          EXPECT_LT(w_held, w_free + 1e-9) << what;
        }
      }
    }
  }
  EXPECT_GT(hands, 10) << "too few well-conditioned hand cases for the test to mean much";
}

// The three shoulder joints turn about axes through one point (the origin of arm frame
// 3): an upper-arm point cannot move away from it (rank 2). Selective damping slows only
// that direction: every motion at right angles to it is exact. (Not at "hands_up": with
// the shoulder roll at 80 deg the pitch and yaw axes nearly align, a second singularity.)
TEST(PointVelocityIk, RankTwoPointsMoveExactlyInTheirPlane) {
  const RobotModel& robot = icub();
  Rng rng(9);
  const double dt = 1e-3;
  for (const char* posture : {"home", "arms_forward", "look_at_hand"}) {
    const JointVector q = robot.posture(posture);
    const Vec3 local(0.0, 0.07, 0.03);
    const Vec3 p = chain_point(robot, q, ChainId::LeftArm, 5, local);
    const Vec3 radial = (p - chain_frame(robot, q, ChainId::LeftArm, 3).translation()).normalized();
    for (int trial = 0; trial < 8; ++trial) {
      Vec3 dir = Vec3(rng.gaussian(), rng.gaussian(), rng.gaussian());
      dir = (dir - dir.dot(radial) * radial).normalized();
      const PointVelocitySolution s = solve_point_velocity(
          robot, q, {ChainId::LeftArm, 5, p, 0.1 * dir, false}, DlsParams{}, dt);
      EXPECT_LT(s.smallest_singular_value, 1e-9) << posture;  // rank 2 indeed
      EXPECT_EQ(s.singular_values[0], s.smallest_singular_value);
      // The plane test means something only where the other two directions are undamped.
      if (s.frozen_joints > 0 || s.singular_values[1] < DlsParams{}.damping_region) {
        ADD_FAILURE() << posture << ": the shoulder is near a second singularity ("
                      << s.singular_values.transpose() << ")";
        continue;
      }
      const Vec3 moved = chain_point(robot, q + s.qdot * dt, ChainId::LeftArm, 5, local) - p;
      EXPECT_LT(angle_deg(moved, dir), 3.0) << posture << " " << trial;
      EXPECT_NEAR(moved.norm(), 0.1 * dt * s.speed_scale, 0.01 * 0.1 * dt) << posture;
    }
  }
}

TEST(PointVelocityIk, OnlyTheChainsJointsMoveAndTheTorsoOnlyWhenAsked) {
  const RobotModel& robot = icub();
  const JointVector q = robot.home();
  const Vec3 p = chain_point(robot, q, ChainId::LeftArm, 7, Vec3(0.04, -0.07, 0));
  PointVelocityTask task{ChainId::LeftArm, 7, p, Vec3(0.05, -0.05, 0.05), false};
  PointVelocitySolution s = solve_point_velocity(robot, q, task, DlsParams{}, 1e-3);
  for (int j = 0; j < kNumJoints; ++j) {
    // Forearm frame 7: shoulder (3), elbow, prosup; never the wrist, the torso, the other arm, the
    // head.
    const bool may_move = j >= kLeftShoulderPitch && j <= kLeftWristProsup;
    if (!may_move) {
      EXPECT_EQ(s.qdot[j], 0.0) << robot.joints()[static_cast<std::size_t>(j)].name;
    }
  }
  EXPECT_GT(s.qdot.segment(kLeftShoulderPitch, 5).norm(), 0.0);

  task.use_torso = true;
  s = solve_point_velocity(robot, q, task, DlsParams{}, 1e-3);
  EXPECT_GT(s.qdot.segment(kTorsoPitch, 3).norm(), 0.0);
  EXPECT_EQ(s.qdot.segment(kRightShoulderPitch, 7).norm(), 0.0);

  const Vec3 chest = chain_point(robot, q, ChainId::Torso, 2, Vec3(0.06, 0, 0.1));
  s = solve_point_velocity(robot, q, {ChainId::Torso, 2, chest, Vec3(0.05, 0, 0), false},
                           DlsParams{}, 1e-3);
  EXPECT_GT(s.qdot.segment(kTorsoPitch, 3).norm(), 0.0);
  EXPECT_EQ(s.qdot.segment(kLeftShoulderPitch, kNumJoints - kLeftShoulderPitch).norm(), 0.0);
}

// Drive each part far in one direction, step after step: no joint ever passes its limit
// (less the margin), and the limits are actually met (the test would fail without them).
TEST(PointVelocityIk, JointLimitsAreNeverCrossed) {
  const RobotModel& robot = icub();
  const DlsParams params;
  const double dt = 0.005;
  const Vec3 directions[] = {Vec3(0, 0, 1),  Vec3(0, 0, -1), Vec3(1, 0, 0),
                             Vec3(-1, 0, 0), Vec3(0, 1, 0),  Vec3(0, -1, 0)};
  int limit_hits = 0;
  for (const Mount& m : kMounts) {
    for (const Vec3& dir : directions) {
      JointVector q = robot.home();
      for (int step = 0; step < 2000; ++step) {  // 10 s at 0.3 m/s: far past any reach
        const Vec3 p = chain_point(robot, q, m.chain, m.frame, m.local);
        const PointVelocitySolution s =
            solve_point_velocity(robot, q, {m.chain, m.frame, p, 0.3 * dir, false}, params, dt);
        ASSERT_TRUE(all_finite(s.qdot));
        q += s.qdot * dt;
        limit_hits += s.frozen_joints > 0;
        ASSERT_EQ(q.segment(kNeckPitch, 6), robot.home().segment(kNeckPitch, 6));
        for (int j = 0; j < kNeckPitch; ++j) {  // the torso and arm joints
          const JointInfo& info = robot.joints()[static_cast<std::size_t>(j)];
          ASSERT_GE(q[j], info.min + params.limit_margin - 1e-9) << m.name << " " << info.name;
          ASSERT_LE(q[j], info.max - params.limit_margin + 1e-9) << m.name << " " << info.name;
        }
      }
    }
  }
  EXPECT_GT(limit_hits, 100);
}

TEST(PointVelocityIk, JointSpeedLimitsScaleTheWholeMotion) {
  const RobotModel& robot = icub();
  for (const Mount& m : kMounts) {
    const JointVector q = robot.posture("arms_forward");
    const Vec3 p = chain_point(robot, q, m.chain, m.frame, m.local);
    const Vec3 dir = Vec3(0.3, -0.5, 0.8).normalized();
    const PointVelocitySolution slow =
        solve_point_velocity(robot, q, {m.chain, m.frame, p, 0.01 * dir, false}, DlsParams{}, 1e-3);
    ASSERT_GT(slow.max_speed, 0.01) << m.name;
    const PointVelocitySolution fast =
        solve_point_velocity(robot, q, {m.chain, m.frame, p, 5.0 * dir, false}, DlsParams{}, 1e-3);
    EXPECT_LT(fast.speed_scale, 1.0) << m.name;
    for (int j = 0; j < kNumJoints; ++j)
      EXPECT_LE(std::abs(fast.qdot[j]),
                robot.joints()[static_cast<std::size_t>(j)].max_velocity * (1 + 1e-12))
          << m.name << " " << j;
    // Same direction in joint space as the slow solution (one factor), so P keeps its direction.
    if (slow.frozen_joints == 0 && fast.frozen_joints == 0) {
      EXPECT_TRUE(fast.qdot.normalized().isApprox(slow.qdot.normalized(), 1e-9)) << m.name;
      EXPECT_NEAR(fast.predicted_velocity.norm(), slow.max_speed, 1e-6 * slow.max_speed) << m.name;
    }
    // max_speed is the headroom: just under it nothing is scaled, just over it is
    // (where J qdot = v, i.e. no damping and no joint at a limit).
    if (slow.lambda > 1e-5 || slow.frozen_joints > 0) continue;
    const PointVelocitySolution under = solve_point_velocity(
        robot, q, {m.chain, m.frame, p, 0.99 * slow.max_speed * dir, false}, DlsParams{}, 1e-3);
    const PointVelocitySolution over = solve_point_velocity(
        robot, q, {m.chain, m.frame, p, 1.01 * slow.max_speed * dir, false}, DlsParams{}, 1e-3);
    EXPECT_EQ(under.speed_scale, 1.0) << m.name;
    EXPECT_LT(over.speed_scale, 1.0) << m.name;
  }
}

TEST(PointVelocityIk, DampingKeepsAStretchedArmBounded) {
  const RobotModel& robot = icub();
  // Arm hanging straight (elbow at its 5.5 deg minimum): the hand cannot move along the arm.
  const JointVector q = robot.posture("zero");
  const Vec3 p = chain_point(robot, q, ChainId::LeftArm, 9, Vec3::Zero());
  const Vec3 shoulder = chain_frame(robot, q, ChainId::LeftArm, 3).translation();
  const Vec3 along = (p - shoulder).normalized();
  const PointVelocitySolution s = solve_point_velocity(
      robot, q, {ChainId::LeftArm, 9, p, -0.1 * along, false}, DlsParams{}, 1e-3);
  EXPECT_TRUE(all_finite(s.qdot));
  EXPECT_GT(s.lambda, 1e-3);
  for (int j = 0; j < kNumJoints; ++j)
    EXPECT_LE(std::abs(s.qdot[j]),
              robot.joints()[static_cast<std::size_t>(j)].max_velocity + 1e-12);
}

TEST(PointVelocityIk, ZeroVelocityGivesZeroCommand) {
  const RobotModel& robot = icub();
  const JointVector q = robot.home();
  const PointVelocitySolution s = solve_point_velocity(
      robot, q,
      {ChainId::RightArm, 9, chain_point(robot, q, ChainId::RightArm, 9, Vec3::Zero()),
       Vec3::Zero(), true},
      DlsParams{}, 1e-3);
  EXPECT_EQ(s.qdot, JointVector::Zero());
}

std::string field_of(const std::function<void()>& call) {
  return testing::error_field(call);
}

TEST(PointVelocityIk, BadInputIsAnErrorNamingTheField) {
  const RobotModel& robot = icub();
  const JointVector q = robot.home();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Vec3 p = chain_point(robot, q, ChainId::LeftArm, 9, Vec3::Zero());
  auto solve = [&](PointVelocityTask t, double dt, JointVector qq) {
    return [&robot, t, dt, qq] { solve_point_velocity(robot, qq, t, DlsParams{}, dt); };
  };
  EXPECT_EQ(field_of(solve({ChainId::LeftArm, 9, p, Vec3(0, 0, 0.1), false}, 0.0, q)),
            "control.dt");
  EXPECT_EQ(field_of(solve({ChainId::LeftArm, 9, p, Vec3(0, 0, 0.1), false}, nan, q)),
            "control.dt");
  EXPECT_EQ(
      field_of(solve({ChainId::LeftArm, 9, Vec3(nan, 0, 0), Vec3(0, 0, 0.1), false}, 1e-3, q)),
      "control.point");
  EXPECT_EQ(field_of(solve({ChainId::LeftArm, 9, p, Vec3(0, nan, 0.1), false}, 1e-3, q)),
            "control.velocity");
  EXPECT_EQ(field_of(solve({ChainId::LeftEye, 7, p, Vec3(0, 0, 0.1), false}, 1e-3, q)),
            "control.chain");
  EXPECT_EQ(field_of(solve({ChainId::LeftArm, 10, p, Vec3(0, 0, 0.1), false}, 1e-3, q)),
            "control.frame");
  JointVector bad = q;
  bad[kLeftElbow] = nan;
  EXPECT_EQ(field_of(solve({ChainId::LeftArm, 9, p, Vec3(0, 0, 0.1), false}, 1e-3, bad)),
            "control.q");

  DlsParams d;
  d.damping = nan;
  EXPECT_EQ(field_of([&] { d.validate(); }), "control.damping");
  d = DlsParams{};
  d.damping_region = 0;
  EXPECT_EQ(field_of([&] { d.validate(); }), "control.damping_region");
  d = DlsParams{};
  d.limit_margin = -0.1;
  EXPECT_EQ(field_of([&] { d.validate(); }), "control.limit_margin");
  EXPECT_EQ(field_of([] { DlsParams{}.validate(); }), "(no error)");
}

}  // namespace
}  // namespace periskin
