#include "control/avoid_reach_controller.h"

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

double angle_deg(const Vec3& a, const Vec3& b) {
  return rad2deg(std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)));
}

// Hand-made skin on a part: taxels in the part's frame, brought into the root frame
// at the current joints every tick, as the simulation does.
struct Skin {
  ControlPart part;
  std::vector<Vec3> local_position, local_normal;
  std::vector<double> activation;

  void refresh(const RobotModel& robot, const JointVector& q) {
    const Iso3 f = chain_frame(robot, q, part.chain, part.frame);
    part.taxels.clear();
    for (std::size_t i = 0; i < local_position.size(); ++i)
      part.taxels.push_back({f * local_position[i], f.linear() * local_normal[i], activation[i],
                             static_cast<int>(100 + i)});
  }
  // Taxels whose normal is within `degrees` of `dir` (part frame) get `high`, the others `low`.
  void activate_around(const Vec3& dir, double degrees, double high, double low = 0.05) {
    for (std::size_t i = 0; i < local_normal.size(); ++i)
      activation[i] = angle_deg(local_normal[i], dir) <= degrees ? high : low;
  }
  void quiet() { std::fill(activation.begin(), activation.end(), 0.0); }
};

// A forearm (frame 7: the bone along y, wrist at 0, elbow at -0.141): rings of
// taxels on a 4 cm cylinder.
Skin forearm(const char* link) {
  Skin s{make_control_part(icub(), link, link), {}, {}, {}};
  for (double y : {-0.03, -0.07, -0.11})
    for (int k = 0; k < 12; ++k) {
      const double t = deg2rad(30.0 * k);
      s.local_position.push_back(Vec3(0.04 * std::cos(t), y, 0.04 * std::sin(t)));
      s.local_normal.push_back(Vec3(std::cos(t), 0, std::sin(t)));
    }
  s.activation.assign(s.local_position.size(), 0.0);
  return s;
}

// A flat patch (palm or chest): a grid on the plane z = `z` of the part's frame, normal `n`.
Skin patch(const char* link, const Vec3& centre, const Vec3& n) {
  Skin s{make_control_part(icub(), link, link), {}, {}, {}};
  const Mat3 r = frame_from_z(n);
  for (int i = -1; i <= 1; ++i)
    for (int k = -1; k <= 1; ++k) {
      s.local_position.push_back(centre + r * Vec3(0.015 * i, 0.015 * k, 0));
      s.local_normal.push_back(n.normalized());
    }
  s.activation.assign(s.local_position.size(), 0.0);
  return s;
}

// Runs the controller with the skins refreshed every tick; q integrated and clamped
// like the simulation. `each` is called after every tick.
struct Loop {
  const RobotModel& robot = icub();
  AvoidReachController controller;
  JointVector q = icub().home();
  double dt = 1e-3;
  double threshold = 0.4;  // the peripersonal space's (the paper's)
  std::vector<ControlPart> parts;

  const JointVector& tick(std::vector<Skin*> skins) {
    parts.clear();
    for (Skin* s : skins) {
      s->refresh(robot, q);
      parts.push_back(s->part);
    }
    const JointVector& qdot = controller.update(robot, q, parts, threshold, dt);
    q = robot.clamp(q + qdot * dt);
    return qdot;
  }
};

TEST(AvoidReachController, AvoidMovesTheVotedPointAwayAlongN) {
  Loop loop;
  loop.controller.set_mode(ControlMode::Avoid);
  Skin arm = forearm("l_forearm");
  arm.activate_around(Vec3(1, 0, 0), 35, 0.8);
  loop.tick({&arm});
  const AvoidReachStatus s0 = loop.controller.status();
  ASSERT_TRUE(s0.triggered);
  EXPECT_EQ(s0.phase, ControlPhase::Moving);
  EXPECT_EQ(s0.active_part_name, "l_forearm");
  EXPECT_EQ(s0.voters, 9);  // 3 taxels in each of the 3 rings
  const Vec3 local = chain_frame(icub(), icub().home(), ChainId::LeftArm, 7).inverse() * s0.point;
  const Vec3 p0 = chain_point(icub(), icub().home(), ChainId::LeftArm, 7, local);
  EXPECT_TRUE(s0.point.isApprox(p0, 1e-9));
  EXPECT_LT(angle_deg(s0.cartesian_velocity, -s0.normal), 1e-6);
  EXPECT_NEAR(s0.cartesian_velocity.norm(), 0.10, 1e-12);
  for (int i = 1; i < 100; ++i) loop.tick({&arm});
  const Vec3 moved = chain_point(icub(), loop.q, ChainId::LeftArm, 7, local) - p0;
  EXPECT_LT(angle_deg(moved, -s0.normal), 8.0);
  EXPECT_NEAR(moved.norm(), 0.10 * 0.1, 0.001);
  // Ids of the voters are the caller's.
  for (int id : loop.controller.status().voting_ids) EXPECT_GE(id, 100);
  EXPECT_EQ(loop.controller.status().voting_ids.size(), 9u);
}

TEST(AvoidReachController, ReachMovesTowardTheObjectAlongPlusN) {
  Loop loop;
  loop.controller.set_mode(ControlMode::Reach);
  Skin hand = patch("r_hand", Vec3(-0.03, 0, 0.011), Vec3(0, 0, 1));
  hand.activate_around(Vec3(0, 0, 1), 1, 0.9);
  loop.tick({&hand});
  const AvoidReachStatus s0 = loop.controller.status();
  ASSERT_TRUE(s0.triggered);
  EXPECT_LT(angle_deg(s0.cartesian_velocity, s0.normal), 1e-6);
  const Vec3 local = chain_frame(icub(), icub().home(), ChainId::RightArm, 9).inverse() * s0.point;
  for (int i = 1; i < 100; ++i) loop.tick({&hand});
  const Vec3 moved = chain_point(icub(), loop.q, ChainId::RightArm, 9, local) - s0.point;
  EXPECT_LT(angle_deg(moved, s0.normal), 8.0);
  EXPECT_NEAR(moved.norm(), 0.01, 0.001);
  // The right arm moved, the left arm and the torso did not.
  EXPECT_GT((loop.q - icub().home()).segment(kRightShoulderPitch, 7).norm(), 1e-3);
  EXPECT_EQ((loop.q - icub().home()).segment(kTorsoPitch, kRightShoulderPitch).norm(), 0.0);
}

TEST(AvoidReachController, OffVotesButDoesNotMove) {
  Loop loop;
  Skin arm = forearm("l_forearm");
  arm.activate_around(Vec3(0, 0, 1), 35, 0.8);
  const JointVector qdot = loop.tick({&arm});
  EXPECT_EQ(qdot, JointVector::Zero());
  const AvoidReachStatus& s = loop.controller.status();
  EXPECT_EQ(s.mode, ControlMode::Off);
  EXPECT_EQ(s.phase, ControlPhase::Idle);
  ASSERT_EQ(s.votes.size(), 1u);
  EXPECT_EQ(s.votes[0].voters, 9);
  EXPECT_EQ(s.active_part, 0);
  EXPECT_FALSE(loop.controller.home().has_value());
}

TEST(AvoidReachController, TheMostActivatedPartMovesAndOnlyIt) {
  Loop loop;
  loop.controller.set_mode(ControlMode::Avoid);
  Skin left = forearm("l_forearm");
  Skin right = patch("r_hand", Vec3(-0.03, 0, 0.011), Vec3(0, 0, 1));
  left.activate_around(Vec3(1, 0, 0), 35, 0.6);
  right.activate_around(Vec3(0, 0, 1), 1, 0.9);
  for (int i = 0; i < 50; ++i) loop.tick({&left, &right});
  const AvoidReachStatus& s = loop.controller.status();
  EXPECT_EQ(s.active_part, 1);
  EXPECT_EQ(s.active_part_name, "r_hand");
  EXPECT_EQ(s.votes.size(), 2u);
  EXPECT_GT(s.votes[0].voters, 0);  // the forearm voted too, but lost
  EXPECT_EQ((loop.q - icub().home()).segment(kLeftShoulderPitch, 7).norm(), 0.0);
  EXPECT_GT((loop.q - icub().home()).segment(kRightShoulderPitch, 7).norm(), 1e-3);

  // The forearm becomes the most activated: it leads now.
  left.activate_around(Vec3(1, 0, 0), 35, 0.95);
  loop.tick({&left, &right});
  EXPECT_EQ(loop.controller.status().active_part, 0);
  EXPECT_EQ(loop.controller.status().active_part_name, "l_forearm");
}

TEST(AvoidReachController, ChestSkinMovesTheTorsoAndArmSkinOnlyWithTheSwitch) {
  Loop loop;
  loop.controller.set_mode(ControlMode::Avoid);
  Skin chest = patch("chest", Vec3(0.06, -0.1, 0.0), Vec3(1, 0, 0));  // the front
  chest.activate_around(Vec3(1, 0, 0), 1, 0.9);
  for (int i = 0; i < 50; ++i) loop.tick({&chest});
  const JointVector d = loop.q - icub().home();
  EXPECT_GT(d.segment(kTorsoPitch, 3).norm(), 1e-3);
  EXPECT_EQ(d.segment(kLeftShoulderPitch, kNumJoints - kLeftShoulderPitch).norm(), 0.0);

  Loop arm_loop;
  AvoidReachParams p;
  p.use_torso = true;
  arm_loop.controller.set_params(p);
  arm_loop.controller.set_mode(ControlMode::Avoid);
  Skin arm = forearm("r_forearm");
  arm.activate_around(Vec3(0, 0, 1), 35, 0.8);
  for (int i = 0; i < 50; ++i) arm_loop.tick({&arm});
  EXPECT_GT((arm_loop.q - icub().home()).segment(kTorsoPitch, 3).norm(), 1e-4);
}

// Trigger for 0.2 s, then nothing: the motion persists hold_time, the arm stays still
// return_delay, then it returns home smoothly within the speed limits.
TEST(AvoidReachController, HoldsThenReturnsHomeSmoothly) {
  Loop loop;
  const AvoidReachParams p;  // defaults: hold 0.3 s, delay 1 s, return 1 s
  loop.controller.set_mode(ControlMode::Avoid);
  Skin arm = forearm("l_forearm");
  arm.activate_around(Vec3(1, 0, 0), 35, 0.8);
  const JointVector home = loop.q;
  const int trigger_ticks = 200;
  for (int i = 0; i < trigger_ticks; ++i) loop.tick({&arm});
  ASSERT_TRUE(loop.controller.home().has_value());
  EXPECT_TRUE(loop.controller.home()->isApprox(home));
  arm.quiet();

  double t = 0;  // since the last trigger
  bool saw_persisting = false, saw_holding = false, saw_returning = false;
  double return_started = -1, idle_at = -1;
  double max_jump = 0, first_return_speed = -1;
  JointVector last = JointVector::Zero();
  for (int i = 0; i < 4000 && idle_at < 0; ++i) {
    const JointVector qdot = loop.tick({&arm});
    t += loop.dt;
    const AvoidReachStatus& s = loop.controller.status();
    EXPECT_FALSE(s.triggered);
    for (int j = 0; j < kNumJoints; ++j)
      ASSERT_LE(std::abs(qdot[j]),
                icub().joints()[static_cast<std::size_t>(j)].max_velocity + 1e-12);
    if (s.phase == ControlPhase::Moving) {
      saw_persisting = true;
      EXPECT_LE(t, p.hold_time + 1.5 * loop.dt);
      EXPECT_GT(qdot.norm(), 0.0);  // the motion goes on between triggers
    } else if (s.phase == ControlPhase::Holding) {
      saw_holding = true;
      EXPECT_EQ(qdot, JointVector::Zero());
      EXPECT_GE(t, p.hold_time);
    } else if (s.phase == ControlPhase::Returning) {
      if (!saw_returning) {
        return_started = t;
        first_return_speed = qdot.norm();
      } else {
        max_jump = std::max(max_jump, (qdot - last).norm());
      }
      saw_returning = true;
    } else if (s.phase == ControlPhase::Idle) {
      idle_at = t;
    }
    last = qdot;
  }
  EXPECT_TRUE(saw_persisting && saw_holding && saw_returning);
  EXPECT_NEAR(return_started, p.hold_time + p.return_delay, 2.5 * loop.dt);
  ASSERT_GT(idle_at, 0) << "never got home";
  EXPECT_GE(idle_at - return_started, p.return_time - 0.01);
  EXPECT_LE(idle_at - return_started, p.return_time + 0.3);
  EXPECT_LT(first_return_speed, 1e-3);  // smooth start
  EXPECT_LT(max_jump, 0.01);            // no velocity jumps (rad/s per 1 ms tick)
  EXPECT_LT((loop.q - home).cwiseAbs().maxCoeff(), 1e-3);
}

TEST(AvoidReachController, ANewTriggerInterruptsTheReturn) {
  Loop loop;
  AvoidReachParams p;
  p.return_delay = 0;
  loop.controller.set_params(p);
  loop.controller.set_mode(ControlMode::Avoid);
  Skin arm = forearm("l_forearm");
  arm.activate_around(Vec3(1, 0, 0), 35, 0.8);
  for (int i = 0; i < 200; ++i) loop.tick({&arm});
  arm.quiet();
  for (int i = 0; i < 500; ++i) loop.tick({&arm});
  ASSERT_EQ(loop.controller.status().phase, ControlPhase::Returning);
  arm.activate_around(Vec3(0, 0, 1), 35, 0.8);
  loop.tick({&arm});
  EXPECT_EQ(loop.controller.status().phase, ControlPhase::Moving);
  EXPECT_TRUE(loop.controller.status().triggered);
}

TEST(AvoidReachController, StopsPastTheMaximumDistanceFromHome) {
  Loop loop;
  AvoidReachParams p;
  p.max_distance = 0.05;
  loop.controller.set_params(p);
  loop.controller.set_mode(ControlMode::Avoid);
  Skin arm = forearm("l_forearm");
  arm.activate_around(Vec3(1, 0, 0), 35, 0.8);
  double farthest = 0;
  bool stopped = false;
  for (int i = 0; i < 3000; ++i) {  // 3 s at 10 cm/s would carry P 30 cm
    const JointVector qdot = loop.tick({&arm});
    const AvoidReachStatus& s = loop.controller.status();
    farthest = std::max(farthest, s.distance_from_home);
    if (s.at_max_distance) {
      stopped = true;
      EXPECT_EQ(qdot, JointVector::Zero());
      EXPECT_EQ(s.cartesian_velocity, Vec3::Zero());
    }
  }
  EXPECT_TRUE(stopped);
  EXPECT_GT(farthest, p.max_distance - 1e-3);
  EXPECT_LT(farthest, p.max_distance + 2 * p.speed * loop.dt + 1e-4);
}

TEST(AvoidReachController, NoJointIsEverDrivenPastItsLimit) {
  const AvoidReachParams defaults;
  for (ControlMode mode : {ControlMode::Avoid, ControlMode::Reach}) {
    for (const Vec3& dir : {Vec3(1, 0, 0), Vec3(0, 0, 1), Vec3(-1, 0, 0), Vec3(0, 0, -1)}) {
      Loop loop;
      AvoidReachParams p;
      p.max_distance = 1.0;  // never stop: drive into the limits
      p.speed = 0.3;
      loop.controller.set_params(p);
      loop.controller.set_mode(mode);
      Skin arm = forearm("l_forearm");
      arm.activate_around(dir, 35, 0.8);
      int frozen = 0;
      for (int i = 0; i < 5000; ++i) {
        const JointVector qdot = loop.tick({&arm});
        ASSERT_TRUE(all_finite(qdot));
        frozen += loop.controller.status().frozen_joints > 0;
        for (int j = 0; j < kNeckPitch; ++j) {  // the torso and arm joints
          const JointInfo& info = icub().joints()[static_cast<std::size_t>(j)];
          ASSERT_GE(loop.q[j], info.min + defaults.dls.limit_margin - 1e-9) << info.name;
          ASSERT_LE(loop.q[j], info.max - defaults.dls.limit_margin + 1e-9) << info.name;
        }
      }
      EXPECT_GT(frozen, 0) << to_string(mode);
    }
  }
}

TEST(AvoidReachController, JointSpeedLimitsHoldAtAnyCartesianSpeed) {
  Loop loop;
  AvoidReachParams p;
  p.speed = 1.0;  // beyond what the arm can do at some postures
  loop.controller.set_params(p);
  loop.controller.set_mode(ControlMode::Reach);
  Skin hand = patch("l_hand", Vec3(-0.03, 0, -0.011), Vec3(0, 0, -1));
  hand.activate_around(Vec3(0, 0, -1), 1, 0.9);
  bool scaled = false;
  for (int i = 0; i < 400; ++i) {
    const JointVector qdot = loop.tick({&hand});
    scaled |= loop.controller.status().speed_scale < 1;
    for (int j = 0; j < kNumJoints; ++j)
      ASSERT_LE(std::abs(qdot[j]),
                icub().joints()[static_cast<std::size_t>(j)].max_velocity + 1e-12);
  }
  EXPECT_TRUE(scaled);
}

TEST(AvoidReachController, HomeIsTakenWhenSwitchedOnOrWhenSet) {
  Loop loop;
  Skin arm = forearm("l_forearm");
  loop.q = icub().posture("arms_forward");
  loop.controller.set_mode(ControlMode::Avoid);
  loop.tick({&arm});
  ASSERT_TRUE(loop.controller.home().has_value());
  EXPECT_TRUE(loop.controller.home()->isApprox(icub().posture("arms_forward")));
  loop.controller.set_mode(ControlMode::Reach);  // Avoid <-> Reach keeps home
  loop.q = icub().home();
  loop.tick({&arm});
  EXPECT_TRUE(loop.controller.home()->isApprox(icub().posture("arms_forward")));
  loop.controller.set_mode(ControlMode::Off);
  loop.controller.set_mode(ControlMode::Avoid);
  loop.tick({&arm});
  EXPECT_TRUE(loop.controller.home()->isApprox(icub().home()));

  AvoidReachController c;
  c.set_home(icub().posture("hands_up"));
  c.set_mode(ControlMode::Avoid);
  std::vector<ControlPart> none;
  c.update(icub(), icub().home(), none, 0.4, 1e-3);
  EXPECT_TRUE(c.home()->isApprox(icub().posture("hands_up")));
}

TEST(AvoidReachController, BadTaxelsAreCountedAndABadStateGivesAZeroCommand) {
  Loop loop;
  loop.controller.set_mode(ControlMode::Avoid);
  Skin arm = forearm("l_forearm");
  arm.activate_around(Vec3(1, 0, 0), 35, 0.8);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  arm.activation[0] = nan;
  arm.local_normal[1] = Vec3(nan, 0, 0);
  arm.local_position[2] = Vec3(std::numeric_limits<double>::infinity(), 0, 0);
  const JointVector qdot = loop.tick({&arm});
  const AvoidReachStatus& s = loop.controller.status();
  EXPECT_EQ(s.ignored_taxels, 3);
  EXPECT_EQ(s.ignored_total, 3u);
  EXPECT_TRUE(s.triggered);
  EXPECT_TRUE(all_finite(qdot));
  EXPECT_GT(qdot.norm(), 0.0);

  JointVector bad = loop.q;
  bad[kLeftElbow] = nan;
  const JointVector& zero = loop.controller.update(icub(), bad, loop.parts, loop.threshold, loop.dt);
  EXPECT_EQ(zero, JointVector::Zero());
  EXPECT_TRUE(loop.controller.status().state_rejected);
}

std::string rejected_field(const std::function<void(AvoidReachParams&)>& change) {
  AvoidReachParams p;
  change(p);
  AvoidReachController c;
  try {
    c.set_params(p);
  } catch (const Error& e) {
    EXPECT_EQ(c.params().speed, AvoidReachParams{}.speed);  // the old parameters are kept
    return e.where().field;
  }
  return "(accepted)";
}

TEST(AvoidReachController, AbsurdParametersAreRejectedNamingTheField) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(rejected_field([](auto& p) { p.speed = -0.1; }), "control.speed");
  EXPECT_EQ(rejected_field([&](auto& p) { p.speed = nan; }), "control.speed");
  EXPECT_EQ(rejected_field([](auto& p) { p.speed = 50; }), "control.speed");
  EXPECT_EQ(rejected_field([](auto& p) { p.hold_time = -1; }), "control.hold_time");
  EXPECT_EQ(rejected_field([](auto& p) { p.return_delay = 1e9; }), "control.return_delay");
  EXPECT_EQ(rejected_field([](auto& p) { p.return_time = 0; }), "control.return_time");
  EXPECT_EQ(rejected_field([](auto& p) { p.max_distance = 0; }), "control.max_distance");
  EXPECT_EQ(rejected_field([&](auto& p) { p.dls.damping = nan; }), "control.damping");
  EXPECT_EQ(rejected_field([](auto& p) { p.weighting = static_cast<VoteWeighting>(7); }),
            "control.weighting");
  EXPECT_EQ(rejected_field([](auto& p) { p.orientation = static_cast<ControlOrientation>(7); }),
            "control.orientation");
  EXPECT_EQ(rejected_field([](auto& p) { p.speed = 0.2; }), "(accepted)");
  auto rejected_threshold = [](double t) {
    try {
      validate_vote_threshold(t);
    } catch (const Error& e) {
      return e.where().field;
    }
    return std::string("(accepted)");
  };
  EXPECT_EQ(rejected_threshold(1.5), "control.threshold");
  EXPECT_EQ(rejected_threshold(nan), "control.threshold");
  EXPECT_EQ(rejected_threshold(0.2), "(accepted)");

  AvoidReachController c;
  std::vector<ControlPart> none;
  try {
    c.update(icub(), icub().home(), none, 0.4, 0.0);
    ADD_FAILURE() << "dt 0 accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.where().field, "control.dt");
  }
}

TEST(AvoidReachController, WeightingAndThresholdAreLive) {
  Loop loop;
  loop.controller.set_mode(ControlMode::Avoid);
  Skin arm = forearm("l_forearm");
  arm.activate_around(Vec3(1, 0, 0), 35, 0.6);
  arm.activation[0] = 0.9;  // one stronger taxel
  loop.tick({&arm});
  const PartVote mean =
      vote_part(loop.parts[0].taxels, loop.threshold, VoteWeighting::WeightedMean);
  EXPECT_TRUE(loop.controller.status().point.isApprox(mean.point, 1e-12));
  EXPECT_EQ(loop.controller.status().voters, 9);

  AvoidReachParams p;
  p.weighting = VoteWeighting::Paper;
  loop.threshold = 0.7;  // only the strong taxel votes now
  loop.controller.set_params(p);
  loop.tick({&arm});
  const AvoidReachStatus& s = loop.controller.status();
  const PartVote paper = vote_part(loop.parts[0].taxels, 0.7, VoteWeighting::Paper);
  EXPECT_EQ(s.voters, 1);
  EXPECT_EQ(s.voting_taxels, std::vector<int>{0});
  EXPECT_TRUE(s.point.isApprox(paper.point, 1e-12));
  // The paper's P with a = 0.9 lies 10% of the way from the taxel to the root origin.
  EXPECT_TRUE(s.point.isApprox(0.9 * loop.parts[0].taxels[0].position, 1e-12));
}

TEST(AvoidReachController, ModeAndPhaseNames) {
  for (ControlMode m : {ControlMode::Off, ControlMode::Avoid, ControlMode::Reach})
    EXPECT_EQ(control_mode_from(to_string(m)), m);
  EXPECT_FALSE(control_mode_from("catch").has_value());
  for (ControlOrientation o : {ControlOrientation::Hold, ControlOrientation::Free})
    EXPECT_EQ(control_orientation_from(to_string(o)), o);
  EXPECT_FALSE(control_orientation_from("fixed").has_value());
  EXPECT_EQ(AvoidReachParams{}.orientation, ControlOrientation::Hold);
  EXPECT_EQ(to_string(ControlPhase::Returning), "returning");
  EXPECT_EQ(to_string(ControlPhase::Holding), "holding");
}

}  // namespace
}  // namespace periskin
