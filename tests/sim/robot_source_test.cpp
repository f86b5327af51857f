// The robot as the tick's sources: a World on the fake iCub (tests/net/fake_icub.h) over loopback
// learns and activates from streamed frames with nothing simulated, loses the robot and finds it
// again without stopping, records what it reads and replays it the same way; a World on the real
// skin-events log lights the listed taxels.
#include "sim/robot_source.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <condition_variable>
#include <mutex>
#include <set>
#include <thread>

#include "fake_icub.h"
#include "net/dumper_log.h"
#include "physics/physics_world.h"
#include "sim/world.h"
#include "skin/procedural_skin.h"
#include "support/test_support.h"

namespace periskin {
namespace {

constexpr int kPointPart = 20;
constexpr int kSkinPart = 10;
const char* kPointPort = "/tracker/point:o";

// Lets the fake robot write frame k of every port only once the test has let it: each frame is
// then seen by the World's ticks exactly as a robot streaming at 100 Hz would be.
class FrameGate {
 public:
  void wait_for(int k) {
    std::unique_lock lock(mutex_);
    cv_.wait(lock, [&] { return open_ || allowed_ >= k; });
  }
  void allow(int k) {
    {
      std::lock_guard lock(mutex_);
      allowed_ = k;
    }
    cv_.notify_all();
  }
  void open() {
    {
      std::lock_guard lock(mutex_);
      open_ = true;
    }
    cv_.notify_all();
  }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  int allowed_ = -1;
  bool open_ = false;
};

// What the robot does, frame by frame: it holds still at `q`, and an object comes down the
// normal of the forearm taxel `target` from 25 cm, touching it (and its three nearest
// neighbours) from frame `touch_from` to `touch_to`.
struct Script {
  JointVector q;
  Vec3 taxel = Vec3::Zero(), normal = Vec3::UnitZ();
  std::vector<int> touched_slots;
  int approach_frames = 150, touch_from = 150, touch_to = 170;

  Vec3 point(int k) const {
    const int phase = k % 200;  // a second approach after the first
    const double d = phase < approach_frames ? 0.25 * (1.0 - phase / double(approach_frames)) : 0.0;
    return taxel + normal * (phase >= touch_to ? 0.5 : d);
  }
  std::vector<double> frame(const testing::RobotPort& port, int k) const {
    if (port.part == kPointPart) {
      const Vec3 p = point(k);
      return {p.x(), p.y(), p.z()};
    }
    if (port.part == kSkinPart) {
      std::vector<double> v(384, 0.0);
      if (k >= touch_from && k < touch_to)
        for (int s : touched_slots) v[static_cast<std::size_t>(s)] = 100;
      return v;
    }
    return joint_state_frame(static_cast<JointPart>(port.part), q);
  }
};

std::vector<testing::RobotPort> fake_ports() {
  std::vector<testing::RobotPort> ports;
  for (JointPart p : kJointParts)
    ports.push_back({joint_state_port("icub", p), joint_port_layout(p).size(), static_cast<int>(p)});
  ports.push_back({skin_port("icub", SkinPartId::LeftForearm), 384, kSkinPart});
  ports.push_back({kPointPort, 3, kPointPart});
  return ports;
}

struct RobotWorld {
  RobotModel robot = RobotModel::icub_v2();
  World world{robot, make_procedural_skin(robot)};
  Script script;
  std::size_t forearm = *world.part_index(SkinPartId::LeftForearm);
  int target = 0;

  RobotWorld() {
    script.q = robot.clamp(robot.postures().at("arms_forward"));
    world.set_joints(script.q, World::Motion::Teleport);
    const SkinPart& part = world.skin().parts()[forearm];
    const Taxel& t = part.taxels[part.taxels.size() / 2];
    target = t.slot;
    script.taxel = world.taxel_position(part, t);
    script.normal = world.taxel_normal(part, t);
    std::vector<std::pair<double, int>> by_distance;
    for (const Taxel& o : part.taxels) by_distance.push_back({(o.position - t.position).norm(), o.slot});
    std::sort(by_distance.begin(), by_distance.end());
    for (int i = 0; i < 4; ++i) script.touched_slots.push_back(by_distance[static_cast<std::size_t>(i)].second);
  }
  testing::FakeRobot::Generator generator(FrameGate& gate) {
    return [this, &gate](const testing::RobotPort& port, int k) {
      gate.wait_for(k);
      return script.frame(port, k);
    };
  }
  RobotLinkOptions options(net::Endpoint name_server) const {
    RobotLinkOptions o;
    o.name_server = name_server;
    o.skin_parts = {SkinPartId::LeftForearm};
    o.point_port = kPointPort;
    o.lossless = true;
    o.first_backoff = net::Duration(10);
    o.max_backoff = net::Duration(50);
    return o;
  }
};

// A fake robot whose frames the test releases; it is stopped before the gate goes.
struct GatedRobot {
  FrameGate gate;
  std::unique_ptr<testing::FakeRobot> robot;
  GatedRobot(RobotWorld& w, int frames, int name_server_port = 0)
      : robot(std::make_unique<testing::FakeRobot>(fake_ports(), frames, testing::Misbehaviour::None,
                                                   w.generator(gate), name_server_port)) {}
  ~GatedRobot() { stop(); }
  void stop() {
    if (robot) robot->halt();
    gate.open();
    robot.reset();
  }
};

// Waits (bounded in wall time, without ticking) until every port's frame k has arrived, then
// takes them all in one tick: however long the frames take to come, each is seen by exactly one
// tick, all ports together, and World time does not run on while the test waits for them.
bool tick_when_frame_arrived(World& world, const RobotFeed& feed, std::uint64_t k) {
  const auto until = net::Clock::now() + std::chrono::seconds(20);
  const RobotLink* link = feed.link();
  if (!link) return false;
  auto arrived = [&] {
    const auto rows = link->ports();
    return std::all_of(rows.begin(), rows.end(), [](const RobotLink::PortRow& r) { return r.waiting >= 1; });
  };
  while (!arrived()) {
    if (net::Clock::now() > until) return false;
    std::this_thread::yield();
  }
  world.step();
  return feed.joint_frames() == 4 * (k + 1) && feed.skin_frames() == k + 1 && feed.object_messages() == k + 1;
}

// Streams frames [from, to) one at a time, 10 ms of ticks each (100 Hz).
void stream(World& world, const RobotFeed& feed, GatedRobot& robot, int from, int to) {
  for (int k = from; k < to; ++k) {
    robot.gate.allow(k);
    const double t0 = world.time();
    ASSERT_TRUE(tick_when_frame_arrived(world, feed, static_cast<std::uint64_t>(k)))
        << "frame " << k << ": " << feed.joint_frames() << " joint frames, " << feed.skin_frames() << " skin, "
        << feed.object_messages() << " points";
    world.step_for(0.009);
    ASSERT_NEAR(world.time() - t0, 0.010, 1e-9) << "frame " << k;
  }
}

TEST(RobotSource, AWorldOnTheFakeICubLearnsAndActivatesFromStreamedFramesWithNothingSimulated) {
  RobotWorld w;
  GatedRobot robot(w, 400);
  auto feed = RobotFeed::live(w.options(robot.robot->name_server()), w.world.skin());
  attach_robot(w.world, feed);
  EXPECT_EQ(w.world.body().physics(), nullptr);
  EXPECT_EQ(w.world.body().name(), "robot (YARP)");
  EXPECT_FALSE(w.world.add_object(ObjectSpec{}).added());  // nothing simulated to add to
  const double before = w.world.skin_state()[w.forearm].activation[static_cast<std::size_t>(w.target)];

  // The first approach, up to the touch: the object is seen, nothing learned yet.
  stream(w.world, *feed, robot, 0, w.script.touch_from);
  ASSERT_EQ(w.world.perceived_objects().size(), 1u);
  EXPECT_NEAR((w.world.perceived_objects()[0].position - w.script.taxel).norm(), 0.25 / 150, 1e-9);
  EXPECT_EQ(w.world.counters().learned_events, 0u);
  for (int j = 0; j < kNumJoints; ++j) EXPECT_NEAR(w.world.joints()[j], w.script.q[j], 1e-9) << j;

  // The touch: the four taxels light and the contact teaches the forearm.
  stream(w.world, *feed, robot, w.script.touch_from, w.script.touch_from + 1);
  const auto& pressure = w.world.skin_state()[w.forearm].pressure;
  int lit = 0;
  for (double p : pressure) lit += p > 0;
  EXPECT_EQ(lit, 4);
  for (int s : w.script.touched_slots) EXPECT_EQ(pressure[static_cast<std::size_t>(s)], 100);
  EXPECT_EQ(w.world.counters().contacts, 1u);
  EXPECT_EQ(w.world.counters().learned_events, 1u);
  const int index = w.world.pps().part(w.forearm).representation_of_slot(w.target);
  ASSERT_GE(index, 0);
  long positives = 0;
  for (auto c : w.world.pps().part(w.forearm).representation(index).positive_counts()) positives += c;
  EXPECT_GT(positives, 0);

  // The second approach: the taxel now expects the object as it comes (it did not before).
  stream(w.world, *feed, robot, w.script.touch_from + 1, 200 + 120);
  const double after = w.world.skin_state()[w.forearm].activation[static_cast<std::size_t>(w.target)];
  EXPECT_EQ(before, 0.0);
  EXPECT_GT(after, 0.1);
  EXPECT_EQ(feed->errors_seen(), 0u) << feed->recent_errors().front();
}

TEST(RobotSource, LosingTheRobotIsShownWhileTheWorldTicksAndItsReturnResumesTheFrames) {
  RobotWorld w;
  auto first = std::make_unique<GatedRobot>(w, 1000000);
  const net::Endpoint names = first->robot->name_server();
  auto feed = RobotFeed::live(w.options(names), w.world.skin());
  attach_robot(w.world, feed);
  stream(w.world, *feed, *first, 0, 20);
  EXPECT_TRUE(feed->all_connected());
  EXPECT_EQ(feed->summary(), "robot /icub: 6/6 ports");

  first.reset();  // the robot goes away
  const double t0 = w.world.time();
  const auto until = net::Clock::now() + std::chrono::seconds(20);
  while (feed->all_connected() && net::Clock::now() < until) w.world.step();
  EXPECT_FALSE(feed->all_connected());
  w.world.step_for(0.5);  // ticks go on without the robot (none waits for it)
  EXPECT_GE(w.world.time(), t0 + 0.5 - 1e-9);
  EXPECT_FALSE(feed->all_connected());
  EXPECT_EQ(feed->summary(), "robot /icub: 0/6 ports, 6 lost or not found (retrying)");
  const std::uint64_t frames_then = feed->joint_frames();

  // It comes back at the same name server: the readers find it, frames resume from its start.
  GatedRobot second(w, 1000000, names.port);
  second.gate.allow(30);
  const auto again = net::Clock::now() + std::chrono::seconds(20);
  while (feed->joint_frames() < frames_then + 4 * 31 && net::Clock::now() < again) w.world.step();
  EXPECT_EQ(feed->joint_frames(), frames_then + 4 * 31);
  for (int j = 0; j < kNumJoints; ++j) EXPECT_NEAR(w.world.joints()[j], w.script.q[j], 1e-9) << j;
  const auto settle = net::Clock::now() + std::chrono::seconds(20);
  while (!feed->all_connected() && net::Clock::now() < settle) w.world.step();
  EXPECT_TRUE(feed->all_connected());
}

TEST(RobotSource, WhatAWorldRecordsReplaysInAnotherWorldTheSameWay) {
  testing::TempDir dir;
  RobotWorld live;
  {
    GatedRobot robot(live, 200);
    auto feed = RobotFeed::live(live.options(robot.robot->name_server()), live.world.skin());
    attach_robot(live.world, feed);
    feed->link()->start_recording(dir / "session", 1000.0);
    stream(live.world, *feed, robot, 0, 160);
    feed->disconnect();  // closes the logs
  }
  RobotWorld replayed;
  auto feed = RobotFeed::replay(dir / "session", replayed.world.skin());
  EXPECT_EQ(feed->replay()->ports().size(), 6u);
  attach_robot(replayed.world, feed);
  EXPECT_EQ(replayed.world.body().name(), "robot (replayed log)");
  // Frame k was written at robot time 1000 + 0.01 k: the replay reaches frame 159 at 1.59 s.
  replayed.world.step_for(1.595);
  EXPECT_EQ(feed->joint_frames(), 4u * 160);
  EXPECT_EQ(feed->skin_frames(), 160u);
  for (int j = 0; j < kNumJoints; ++j) EXPECT_NEAR(replayed.world.joints()[j], live.world.joints()[j], 1e-9) << j;
  EXPECT_EQ(replayed.world.skin_state()[replayed.forearm].pressure, live.world.skin_state()[live.forearm].pressure);
  ASSERT_EQ(replayed.world.perceived_objects().size(), 1u);
  EXPECT_NEAR((replayed.world.perceived_objects()[0].position - live.world.perceived_objects()[0].position).norm(), 0,
              1e-12);
  EXPECT_EQ(replayed.world.counters().learned_events, live.world.counters().learned_events);
  EXPECT_EQ(replayed.world.counters().learned_events, 1u);
}

TEST(RobotSource, TheContactThresholdDecidesWhatTouches) {
  RobotModel robot = RobotModel::icub_v2();
  World world(robot, make_procedural_skin(robot));
  const std::size_t forearm = *world.part_index(SkinPartId::LeftForearm);
  const SkinPart& part = world.skin().parts()[forearm];
  testing::TempDir dir;
  {
    net::DumperLogWriter w(dir / "skin", "/icub/skin/left_forearm_comp", 0.0);
    net::Bottle b;
    for (int s = 0; s < 384; ++s) b.push_back(net::Value::float64(0.0));
    for (int k = 0; k < 3; ++k) b[static_cast<std::size_t>(part.taxels[static_cast<std::size_t>(k)].slot)] = net::Value::float64(20.0);
    b[static_cast<std::size_t>(part.taxels[3].slot)] = net::Value::float64(4.0);  // noise
    w.write(0, 0.0, b);
  }
  auto feed = RobotFeed::replay(dir / "skin", world.skin());
  attach_robot(world, feed);
  world.step();
  int lit = 0;
  for (double p : world.skin_state()[forearm].pressure) lit += p > 0;
  EXPECT_EQ(lit, 3);
  ASSERT_EQ(world.contacts().size(), 1u);
  EXPECT_EQ(world.contacts()[0].object, -1);  // nothing seen: no object to learn about
  EXPECT_EQ(world.contacts()[0].slots.size(), 3u);
  feed->params().contact_threshold = 25;
  world.step();
  EXPECT_TRUE(world.contacts().empty());
  for (double p : world.skin_state()[forearm].pressure) EXPECT_EQ(p, 0.0);
  feed->params().contact_threshold = 2;
  world.step();
  ASSERT_EQ(world.contacts().size(), 1u);
  EXPECT_EQ(world.contacts()[0].slots.size(), 4u);
}

TEST(RobotSource, AWorldOnTheRealSkinEventsLogLightsTheListedTaxels) {
  PERISKIN_REQUIRE_SHARED(dir, "skin-events-log");
  RobotModel robot = RobotModel::icub_v2();
  World world(robot, make_procedural_skin(robot));
  world.set_learning(false);
  const net::DumperLog log = net::read_dumper_log(dir);
  attach_robot(world, RobotFeed::replay(dir, world.skin()));
  const double origin = log.start_time();
  std::size_t checked = 0, lit_lines = 0;
  for (std::size_t i = 0; i < log.records.size(); ++i) {
    const auto& rec = log.records[i];
    const double at = rec.time - origin;
    while (world.time() < at + 0.0005) world.step();
    // The next line is already due (the dumper wrote some lines within a tick): it is the state.
    if (i + 1 < log.records.size() && log.records[i + 1].time - origin <= world.time()) continue;
    std::map<std::size_t, std::set<int>> expected;
    for (const SkinEventContact& c : parse_skin_events(rec.bottle, "log")) {
      const auto p = world.part_index(c.skin_part);
      ASSERT_TRUE(p.has_value());
      for (int slot : c.taxels)
        if (world.skin().parts()[*p].slot_to_taxel[static_cast<std::size_t>(slot)] >= 0) expected[*p].insert(slot);
    }
    for (std::size_t p = 0; p < world.skin_state().size(); ++p) {
      std::set<int> lit;
      const auto& pressure = world.skin_state()[p].pressure;
      for (std::size_t s = 0; s < pressure.size(); ++s)
        if (pressure[s] > 0) lit.insert(static_cast<int>(s));
      ASSERT_EQ(lit, expected[p]) << "line " << rec.line << " " << world.skin().parts()[p].name;
      if (!lit.empty()) ++lit_lines;
    }
    ++checked;
  }
  EXPECT_GT(checked, 3400u);
  EXPECT_GT(lit_lines, 2000u);
}

}  // namespace
}  // namespace periskin
