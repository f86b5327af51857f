// The Connect panel and its actions on the fake iCub (tests/net/fake_icub.h), drawn in ImGui
// frames without GL as the window draws them between ticks: connecting, losing the robot
// (the frames go on, the panel and status bar say so), finding it again, disconnecting,
// recording; and the panel on the simulation, before any robot.
#include <gtest/gtest.h>
#include <imgui_internal.h>  // FindWindowByName

#include <cstdio>

#include "app/ui/panels.h"
#include "app/ui/user_actions.h"
#include "app_test_support.h"
#include "fake_icub.h"
#include "support/test_support.h"

namespace periskin::app {
namespace {

constexpr const char* kScene = R"(
[scene]
name = "connect"
[view]
panels = ["connect", "robot"]
)";

std::vector<periskin::testing::RobotPort> joint_ports() {
  std::vector<periskin::testing::RobotPort> ports;
  for (JointPart p : kJointParts)
    ports.push_back({joint_state_port("icub", p), joint_port_layout(p).size(), static_cast<int>(p)});
  return ports;
}

// A frame of the app: ticks, then the panels (as WindowLoop does), bounded in wall time.
template <class Done>
bool frames_until(AppState& s, testing::ImGuiFrames& f, Done done) {
  const auto until = net::Clock::now() + std::chrono::seconds(20);
  while (!done()) {
    if (net::Clock::now() > until) return false;
    s.world->step_for(0.016);
    s.robot->publish(*s.world);
    f.frame([&] { draw_panels(s, 0.0); });
  }
  return true;
}

TEST(ConnectPanel, OnTheSimulationItOffersToConnect) {
  testing::ImGuiFrames frames;
  AppState s = testing::app_state(kScene);
  ASSERT_TRUE(s.ui.connect_panel);
  frames.frame([&] { draw_panels(s, 0.0); });
  EXPECT_NE(ImGui::FindWindowByName("Connect"), nullptr);
  EXPECT_EQ(s.robot, nullptr);
  std::snprintf(s.ui.connect.name_server, sizeof s.ui.connect.name_server, "no-port");
  connect_robot(s, 0.0);  // a bad field changes nothing and says why
  EXPECT_EQ(s.robot, nullptr);
  EXPECT_NE(s.ui.connect.last_error.find("HOST:PORT"), std::string::npos) << s.ui.connect.last_error;
}

TEST(ConnectPanel, LosingTheRobotShowsWhileTheAppTicksAndItsReturnResumesTheFrames) {
  testing::ImGuiFrames frames;
  AppState s = testing::app_state(kScene);
  auto robot = std::make_unique<periskin::testing::FakeRobot>(joint_ports(), 100000000);
  const net::Endpoint names = robot->name_server();
  std::snprintf(s.ui.connect.name_server, sizeof s.ui.connect.name_server, "%s", names.to_string().c_str());
  connect_robot(s, 0.0);
  ASSERT_NE(s.robot, nullptr) << s.ui.connect.last_error;
  EXPECT_EQ(s.world->body().name(), "robot (YARP)");
  const RobotFeed& feed = s.robot->feed();
  // Four of the eleven ports are there (the fake has no skin).
  ASSERT_TRUE(frames_until(s, frames, [&] { return feed.joint_frames() > 0 && feed.summary().find(": 4/11") != std::string::npos; }))
      << feed.summary();

  robot->halt();
  robot.reset();  // the robot goes away
  const double t0 = s.world->time();
  ASSERT_TRUE(frames_until(s, frames, [&] { return feed.summary().find(": 0/11") != std::string::npos; }))
      << feed.summary();
  // The app goes on ticking and drawing while the robot is away (nothing waits for it).
  int drawn = 0;
  ASSERT_TRUE(frames_until(s, frames, [&] { return ++drawn > 10; }));
  EXPECT_GE(s.world->time(), t0 + 10 * 0.016 - 1e-9);
  EXPECT_NE(feed.summary().find(": 0/11 ports, 11 lost or not found"), std::string::npos) << feed.summary();
  const std::uint64_t before = feed.joint_frames();

  periskin::testing::FakeRobot back(joint_ports(), 100000000, periskin::testing::Misbehaviour::None, {}, names.port);
  ASSERT_TRUE(frames_until(s, frames, [&] { return feed.joint_frames() > before && feed.summary().find(": 4/11") != std::string::npos; }))
      << feed.summary();

  // Record, then stop: one dumper log per port.
  periskin::testing::TempDir dir;
  std::snprintf(s.ui.connect.record_directory, sizeof s.ui.connect.record_directory, "%s", (dir / "rec").c_str());
  toggle_robot_recording(s, 0.0);
  EXPECT_TRUE(s.robot->recording());
  const std::uint64_t at = feed.joint_frames();
  ASSERT_TRUE(frames_until(s, frames, [&] { return feed.joint_frames() > at + 20; }));
  toggle_robot_recording(s, 0.0);
  EXPECT_FALSE(s.robot->recording());
  EXPECT_TRUE(std::filesystem::exists(dir / "rec" / port_folder_name("/icub/torso/state:o") / "data.log"));

  disconnect_robot(s, 0.0);
  EXPECT_FALSE(feed.connected());
  EXPECT_EQ(feed.summary(), "robot /icub: disconnected");
  frames.frame([&] { draw_panels(s, 0.0); });
  connect_robot(s, 0.0);  // the same session connects again
  ASSERT_TRUE(frames_until(s, frames, [&] { return feed.summary().find(": 4/11") != std::string::npos; }))
      << feed.summary();
}

}  // namespace
}  // namespace periskin::app
