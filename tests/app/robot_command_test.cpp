// periskin replay and periskin connect, headless (--out): a fixture log and the real skin-events
// log light the taxels they list; connecting to the fake iCub (tests/net/fake_icub.h) reads its
// ports, shows the ones it does not have, and serves Periskin's outputs; bad input is refused.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <sstream>

#include "core/file_io.h"
#include "fake_icub.h"
#include "net/dumper_log.h"
#include "net/name_server.h"
#include "robot/robot_model.h"
#include "sim/robot_link.h"
#include "sim/robot_ports.h"
#include "skin/procedural_skin.h"
#include "support/test_support.h"

namespace periskin {
namespace {

testing::CommandResult periskin(const std::string& args) {
  return testing::run_command(std::string("env -u DISPLAY HOME=/nonexistent ") + PERISKIN_BIN + " " + args);
}

// part -> touched slots, from touches.csv.
std::map<std::string, std::set<int>> touched(const std::filesystem::path& csv) {
  std::map<std::string, std::set<int>> out;
  std::istringstream in(read_text_file(csv));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "part,slot,ticks,highest");
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string part, slot;
    std::getline(row, part, ',');
    std::getline(row, slot, ',');
    out[part].insert(std::stoi(slot));
  }
  return out;
}

// The state column of a port's row in summary.md.
std::string port_state(const std::string& summary, const std::string& port) {
  const auto at = summary.find("| " + port + " | ");
  if (at == std::string::npos) return "(no row)";
  std::istringstream row(summary.substr(at, summary.find('\n', at) - at));
  std::string cell;
  for (int i = 0; i < 4; ++i) std::getline(row, cell, '|');  // "", port, kind, state
  return cell.substr(1, cell.size() - 2);
}

TEST(ReplayCommand, AFixtureLogTouchesTheTaxelsItListsAndNothingElse) {
  const RobotModel robot = RobotModel::icub_v2();
  const SkinModel skin = make_procedural_skin(robot);
  const SkinPart& forearm = *skin.find(SkinPartId::LeftForearm);
  const int a = forearm.taxels[0].slot, b = forearm.taxels[7].slot;
  testing::TempDir dir;
  {
    net::DumperLogWriter w(dir / "log", "/skinManager/skin_events:o", 10.0);
    w.write(1, 10.00, {});
    w.write(2, 10.50, net::parse_text("((5 3 4 2) (0 0 0) (0 0 0) (0 0 0) (0 0 0) (0 0 1) (" + std::to_string(a) +
                                      " " + std::to_string(b) + ") 40.5)"));
    w.write(3, 11.00, {});
  }
  const auto r = periskin("replay " + (dir / "log").string() + " --speed 2 --out " + (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto t = touched(dir / "out" / "touches.csv");
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t.at("l_forearm"), (std::set<int>{a, b}));
  const std::string summary = read_text_file(dir / "out" / "summary.md");
  EXPECT_NE(summary.find("3 skin"), std::string::npos) << summary;
  EXPECT_NE(summary.find("Run completed"), std::string::npos);
  // The line was touched for 0.25 World seconds at 2x: 250 ticks.
  EXPECT_NE(read_text_file(dir / "out" / "touches.csv").find("l_forearm," + std::to_string(a) + ",250,40.5"),
            std::string::npos);
}

TEST(ReplayCommand, TheRealSkinEventsLogTouchesWhereTheLogSays) {
  PERISKIN_REQUIRE_SHARED(log_dir, "skin-events-log");
  const RobotModel robot = RobotModel::icub_v2();
  const SkinModel skin = make_procedural_skin(robot);
  std::map<std::string, std::set<int>> expected;
  for (const auto& rec : net::read_dumper_log(log_dir).records)
    for (const SkinEventContact& c : parse_skin_events(rec.bottle, "log")) {
      const SkinPart& part = *skin.find(c.skin_part);
      for (int slot : c.taxels)
        if (part.slot_to_taxel[static_cast<std::size_t>(slot)] >= 0) expected[part.name].insert(slot);
    }
  testing::TempDir dir;
  const auto r = periskin("replay " + log_dir.string() + " --speed 20 --out " + (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(touched(dir / "out" / "touches.csv"), expected);
}

TEST(ReplayCommand, BadInputIsRefusedWithTheReason) {
  testing::TempDir dir;
  auto r = periskin("replay");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("LOG_DIR is required"), std::string::npos) << r.output;
  r = periskin("replay " + (dir / "nothing").string() + " --out " + (dir / "o").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("no dataDumper log here"), std::string::npos) << r.output;
  r = periskin("replay " + (dir / "nothing").string() + " --speed 0");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--speed"), std::string::npos) << r.output;
}

TEST(ConnectCommand, HeadlessItReadsTheFakeICubShowsThePortsItLacksAndServesItsOutputs) {
  std::vector<testing::RobotPort> ports;
  for (JointPart p : kJointParts)
    ports.push_back({joint_state_port("icub", p), joint_port_layout(p).size(), static_cast<int>(p)});
  // Streams for as long as it is read: the 1 s run takes what it can (newest frames first).
  testing::FakeRobot robot(ports, 100000000);
  testing::TempDir dir;
  const auto r = periskin("connect --name-server " + robot.name_server().to_string() +
                          " --duration 1 --out " + (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string summary = read_text_file(dir / "out" / "summary.md");
  EXPECT_NE(summary.find("robot /icub: 4/11 ports, 7 lost or not found (retrying)"), std::string::npos) << summary;
  for (JointPart p : kJointParts) EXPECT_EQ(port_state(summary, joint_state_port("icub", p)), "connected") << summary;
  EXPECT_NE(port_state(summary, "/icub/skin/torso_comp"), "connected") << summary;
  EXPECT_NE(port_state(summary, "/icub/skin/torso_comp"), "(no row)") << summary;
  // Outputs are served only where a name server takes registrations (the fake answers queries).
  EXPECT_NE(summary.find("outputs not served"), std::string::npos) << summary;
  EXPECT_NE(summary.find("Run completed"), std::string::npos);
}

// The number in summary.md's "frames taken: N joints" line.
long joint_frames(const std::string& summary) {
  const auto at = summary.find("frames taken: ");
  return at == std::string::npos ? -1 : std::stol(summary.substr(at + 14));
}

TEST(ConnectCommand, WhatItRecordsReplaysTheSameWay) {
  std::vector<testing::RobotPort> ports;
  for (JointPart p : kJointParts)
    ports.push_back({joint_state_port("icub", p), joint_port_layout(p).size(), static_cast<int>(p)});
  testing::FakeRobot robot(ports, 300);  // 3 s of robot time, sent at once
  testing::TempDir dir;
  auto r = periskin("connect --name-server " + robot.name_server().to_string() + " --record " +
                    (dir / "log").string() + " --duration 0.5 --out " + (dir / "live").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // Every joint frame taken was recorded, one line each, in one log per port.
  long lines = 0;
  for (JointPart p : kJointParts) {
    const auto log = net::read_dumper_log(dir / "log" / port_folder_name(joint_state_port("icub", p)));
    EXPECT_EQ(log.port(), joint_state_port("icub", p));
    lines += static_cast<long>(log.records.size());
  }
  EXPECT_EQ(joint_frames(read_text_file(dir / "live" / "summary.md")), lines);
  EXPECT_GT(lines, 0);
  r = periskin("replay " + (dir / "log").string() + " --out " + (dir / "replayed").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(joint_frames(read_text_file(dir / "replayed" / "summary.md")), lines);
}

TEST(ConnectCommand, AtARealNameServerItsOutputsAreServed) {
  net::NameServer names;
  testing::TempDir dir;
  const auto r = periskin("connect --name-server " + names.endpoint().to_string() + " --robot icubSim" +
                          " --duration 0.2 --out " + (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string summary = read_text_file(dir / "out" / "summary.md");
  EXPECT_NE(summary.find("served: /periskin/pps_events_aggreg:o"), std::string::npos) << summary;
  EXPECT_NE(port_state(summary, "/icubSim/head/state:o"), "connected") << summary;
  EXPECT_NE(port_state(summary, "/icubSim/head/state:o"), "(no row)") << summary;
}

TEST(ConnectCommand, BadInputIsRefusedWithTheReason) {
  testing::TempDir dir;
  auto r = periskin("connect --name-server nowhere --duration 1 --out " + (dir / "o").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("name-server"), std::string::npos) << r.output;
  r = periskin("connect --name-server 127.0.0.1:1 --duration 1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("both --duration and --out"), std::string::npos) << r.output;
  r = periskin("connect --name-server 127.0.0.1:1 --robot 'a b' --duration 1 --out " + (dir / "o").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("robot prefix"), std::string::npos) << r.output;
  // No flag and no yarp.conf (HOME points nowhere): where it looked.
  r = periskin("connect --duration 1 --out " + (dir / "o").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("yarp.conf"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace periskin
