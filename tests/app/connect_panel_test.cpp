// The Connect panel and its actions on the fake iCub (tests/net/fake_icub.h), drawn in ImGui
// frames without GL as the window draws them between ticks: connecting, losing the robot
// (the frames go on, the panel and status bar say so), finding it again, disconnecting,
// recording; a name server that accepts and never answers stalls neither connecting nor
// disconnecting nor closing; and the panel on the simulation, before any robot.
#include <gtest/gtest.h>
#include <imgui_internal.h>  // FindWindowByName

#include <atomic>
#include <cstdio>
#include <mutex>
#include <thread>
#include <vector>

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

// A name server on the network that is there but never answers (a hung host, a full link): it
// accepts every connection and holds it open without a byte, so every request to it runs into
// its timeout rather than being refused. Between hang_up() and hold() it drops every connection
// (those held and every new one), so the requests fail at once.
class SilentNameServer {
 public:
  SilentNameServer() : listener_(net::Listener::listen()), thread_([this] { run(); }) {}
  ~SilentNameServer() {
    stop_ = true;
    listener_.interrupt();
    thread_.join();
  }
  net::Endpoint endpoint() const { return {"127.0.0.1", listener_.port()}; }
  std::size_t accepted() {
    std::lock_guard lock(mutex_);
    return held_.size() + hung_up_;
  }
  void hang_up() {
    std::lock_guard lock(mutex_);
    hanging_up_ = true;
    hung_up_ += held_.size();
    held_.clear();
  }
  void hold() {
    std::lock_guard lock(mutex_);
    hanging_up_ = false;
  }

 private:
  void run() {
    while (!stop_) {
      if (auto socket = listener_.accept(net::Duration(100))) {
        std::lock_guard lock(mutex_);
        if (hanging_up_) {
          ++hung_up_;  // the socket closes here
        } else {
          held_.push_back(std::move(*socket));
        }
      }
    }
  }
  net::Listener listener_;
  std::atomic<bool> stop_{false};
  std::mutex mutex_;
  std::vector<net::Socket> held_;
  std::size_t hung_up_ = 0;
  bool hanging_up_ = false;
  std::thread thread_;
};

double seconds_since(net::Clock::time_point t0) {
  return std::chrono::duration<double>(net::Clock::now() - t0).count();
}

TEST(ConnectPanel, ANameServerThatNeverAnswersStallsNeitherConnectNorDisconnectNorClosing) {
  SilentNameServer names;
  testing::ImGuiFrames frames;
  AppState s = testing::app_state(kScene);
  std::snprintf(s.ui.connect.name_server, sizeof s.ui.connect.name_server, "%s",
                names.endpoint().to_string().c_str());
  // Every request to it waits this long before it fails: far longer than any frame, connect or
  // disconnect takes on a loaded machine, so one that waited on it cannot pass for slow.
  s.ui.connect.session.outputs.timeout = net::Duration(30000);
  const double timeout = std::chrono::duration<double>(s.ui.connect.session.outputs.timeout).count();

  auto t0 = net::Clock::now();
  connect_robot(s, 0.0);
  const double connect_s = seconds_since(t0);
  ASSERT_NE(s.robot, nullptr) << s.ui.connect.last_error;
  EXPECT_LT(connect_s, 0.25 * timeout);
  EXPECT_EQ(s.robot->outputs_state(), OutputsState::Registering);
  EXPECT_EQ(s.robot->outputs(), nullptr);

  // The app ticks and draws while the registration waits on the silent server, which did take
  // the connection (it is not a refusal): frames go on with the request in flight.
  double longest_frame = 0;
  auto frame = [&] {
    const auto f0 = net::Clock::now();
    s.world->step_for(0.016);
    s.robot->publish(*s.world);
    frames.frame([&] { draw_panels(s, 0.0); });
    longest_frame = std::max(longest_frame, seconds_since(f0));
  };
  const auto until = net::Clock::now() + std::chrono::seconds(20);
  while (names.accepted() == 0 && net::Clock::now() < until) frame();
  ASSERT_GT(names.accepted(), 0u);
  int frames_in_flight = 0;
  for (int i = 0; i < 10 && s.robot->outputs_state() == OutputsState::Registering; ++i) {
    frame();
    frames_in_flight += s.robot->outputs_state() == OutputsState::Registering;
  }
  EXPECT_EQ(frames_in_flight, 10);
  EXPECT_LT(longest_frame, 0.25 * timeout);

  // The server drops the connection: the panel shows how the registration ended.
  names.hang_up();
  while (s.robot->outputs_state() == OutputsState::Registering && net::Clock::now() < until) frame();
  EXPECT_EQ(s.robot->outputs_state(), OutputsState::Failed);
  EXPECT_NE(s.robot->outputs_error().find("outputs not served"), std::string::npos) << s.robot->outputs_error();
  EXPECT_LT(longest_frame, 0.25 * timeout);
  names.hold();

  t0 = net::Clock::now();
  disconnect_robot(s, 0.0);
  const double disconnect_s = seconds_since(t0);
  EXPECT_LT(disconnect_s, 0.25 * timeout);
  EXPECT_FALSE(s.robot->feed().connected());
  EXPECT_EQ(s.robot->outputs_state(), OutputsState::Off);
  frame();

  // Connecting again, then disconnecting while the registration is still in flight.
  t0 = net::Clock::now();
  connect_robot(s, 0.0);
  const double reconnect_s = seconds_since(t0);
  EXPECT_EQ(s.robot->outputs_state(), OutputsState::Registering);
  frame();
  t0 = net::Clock::now();
  disconnect_robot(s, 0.0);
  const double disconnect_pending_s = seconds_since(t0);
  EXPECT_LT(reconnect_s, 0.25 * timeout);
  EXPECT_LT(disconnect_pending_s, 0.25 * timeout);

  // Quitting waits for the worker at most RobotSession::kExitWait in total.
  connect_robot(s, 0.0);
  t0 = net::Clock::now();
  s.robot.reset();
  const double close_s = seconds_since(t0);
  const double exit_wait = std::chrono::duration<double>(RobotSession::kExitWait).count();
  EXPECT_LT(close_s, exit_wait + 0.25 * timeout);
  std::printf("silent name server (timeout %.1f s): connect %.4f s, longest frame %.4f s (%d with the request in "
              "flight), disconnect %.4f s, reconnect %.4f s, disconnect while registering %.4f s, close %.3f s\n",
              timeout, connect_s, longest_frame, frames_in_flight, disconnect_s, reconnect_s, disconnect_pending_s,
              close_s);
}

}  // namespace
}  // namespace periskin::app
