// The live link against the fake iCub (tests/net/fake_icub.h) over loopback: joints and skin
// streamed as fast as loopback allows, taken by a tick loop, recorded and replayed.
#include "sim/robot_link.h"

#include <gtest/gtest.h>

#include <thread>

#include "fake_icub.h"
#include "net/name_server.h"
#include "sim/log_replay.h"
#include "skin/procedural_skin.h"
#include "support/test_support.h"

namespace periskin {
namespace {

constexpr int kFrames = 600;  // 6 s of robot time at 100 Hz
constexpr int kSkinPart = 10;

JointVector pose_at(int k) {
  JointVector q;
  for (int j = 0; j < kNumJoints; ++j) q[j] = 0.5 * std::sin(0.01 * k + j);
  return q;
}

std::vector<testing::RobotPort> icub_ports() {
  std::vector<testing::RobotPort> ports;
  for (JointPart p : kJointParts) {
    ports.push_back({joint_state_port("icub", p), joint_port_layout(p).size(), static_cast<int>(p)});
  }
  ports.push_back({skin_port("icub", SkinPartId::LeftForearm), 384, kSkinPart});
  return ports;
}

struct Fixture {
  RobotModel robot = RobotModel::icub_v2();
  SkinModel skin = make_procedural_skin(robot);
  int touched_slot = skin.find(SkinPartId::LeftForearm)->taxels[5].slot;

  testing::FakeRobot::Generator generator() {
    return [slot = touched_slot](const testing::RobotPort& port, int k) {
      if (port.part == kSkinPart) {
        std::vector<double> v(384, 0.0);
        if (k >= kFrames / 2) v[static_cast<std::size_t>(slot)] = 200;
        return v;
      }
      return joint_state_frame(static_cast<JointPart>(port.part), pose_at(k));
    };
  }
};

RobotLinkOptions link_to(const testing::FakeRobot& robot) {
  RobotLinkOptions o;
  o.name_server = robot.name_server();
  o.skin_parts = {SkinPartId::LeftForearm};
  o.lossless = true;
  o.first_backoff = net::Duration(10);
  return o;
}

// Ticks until every frame of every port was taken (bounded).
RobotSample tick_until_done(RobotLink& link, JointVector& q, int joint_frames, int skin_frames, RobotSample& last_skin) {
  RobotSample total;
  const auto until = net::Clock::now() + std::chrono::seconds(30);
  while ((total.joint_frames < joint_frames || total.skin_frames < skin_frames) && net::Clock::now() < until) {
    RobotSample s = link.take(q);
    total.joint_frames += s.joint_frames;
    total.skin_frames += s.skin_frames;
    for (auto& e : s.errors) total.errors.push_back(e);
    if (!s.pressures.empty()) last_skin = s;
    std::this_thread::yield();
  }
  return total;
}

TEST(RobotLink, JointsAndSkinStreamIntoTheModelAndTheDisplayedJointsMatch) {
  Fixture f;
  testing::FakeRobot robot(icub_ports(), kFrames, testing::Misbehaviour::None, f.generator());
  RobotLink link(link_to(robot), f.skin);
  JointVector q = JointVector::Zero();
  RobotSample skin;
  const RobotSample total = tick_until_done(link, q, 4 * kFrames, kFrames, skin);
  EXPECT_EQ(total.joint_frames, 4 * kFrames);  // nothing lost
  EXPECT_EQ(total.skin_frames, kFrames);
  EXPECT_TRUE(total.errors.empty()) << total.errors.front();
  const JointVector last = pose_at(kFrames - 1);
  for (int j = 0; j < kNumJoints; ++j) EXPECT_NEAR(q[j], last[j], 1e-9) << j;
  ASSERT_EQ(skin.pressures.size(), 1u);
  EXPECT_EQ(skin.pressures[0].second[5], 200);
  EXPECT_EQ(skin.pressures[0].second[4], 0);
  EXPECT_TRUE(link.all_connected());
  for (const auto& row : link.ports()) EXPECT_EQ(row.status.messages, static_cast<std::uint64_t>(kFrames)) << row.port;
}

TEST(RobotLink, WhatIsRecordedReplaysToTheSameState) {
  Fixture f;
  testing::TempDir dir;
  JointVector live = JointVector::Zero();
  {
    testing::FakeRobot robot(icub_ports(), kFrames, testing::Misbehaviour::None, f.generator());
    RobotLink link(link_to(robot), f.skin);
    link.start_recording(dir / "session", 1000.0);
    RobotSample skin;
    tick_until_done(link, live, 4 * kFrames, kFrames, skin);
    link.stop_recording(1006.0);
  }
  LogReplay replay(dir / "session", f.skin);
  EXPECT_EQ(replay.ports().size(), 5u);
  EXPECT_NEAR(replay.duration(), 0.01 * (kFrames - 1), 1e-6);
  replay.set_speed(10);
  JointVector q = JointVector::Zero();
  int joint_frames = 0;
  std::vector<double> forearm;
  while (!replay.finished()) {
    const RobotSample s = replay.advance(0.01, q);
    joint_frames += s.joint_frames;
    for (const auto& [part, p] : s.pressures) forearm = p;
  }
  EXPECT_EQ(joint_frames, 4 * kFrames);
  for (int j = 0; j < kNumJoints; ++j) EXPECT_NEAR(q[j], live[j], 1e-9) << j;
  ASSERT_FALSE(forearm.empty());
  EXPECT_EQ(forearm[5], 200);
}

TEST(RobotLink, ARobotThatIsNotThereIsShownNotWaitedFor) {
  Fixture f;
  net::NameServer ns;
  RobotLinkOptions o;
  o.name_server = ns.endpoint();
  o.robot = "icubSim";
  RobotLink link(o, f.skin);
  JointVector q = JointVector::Zero();
  const RobotSample s = link.take(q);  // returns at once
  EXPECT_EQ(s.joint_frames, 0);
  const auto rows = link.ports();
  ASSERT_EQ(rows.size(), 4u + 7u);
  EXPECT_EQ(rows[0].port, "/icubSim/torso/state:o");
  EXPECT_FALSE(link.all_connected());
}

}  // namespace
}  // namespace periskin
