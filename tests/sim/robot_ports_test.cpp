// The iCub's ports to and from Periskin's model: fixtures written here and the real skin-events log.
#include "sim/robot_ports.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "net/dumper_log.h"
#include "skin/procedural_skin.h"
#include "support/test_support.h"

namespace periskin {
namespace {

TEST(RobotPorts, NamesFollowTheIcubAndTheSimulatorPrefix) {
  EXPECT_EQ(joint_state_port("icub", JointPart::Torso), "/icub/torso/state:o");
  EXPECT_EQ(joint_state_port("icubSim", JointPart::LeftArm), "/icubSim/left_arm/state:o");
  EXPECT_EQ(skin_port("icub", SkinPartId::LeftForearm), "/icub/skin/left_forearm_comp");
  EXPECT_EQ(skin_port("icub", SkinPartId::RightUpperArm), "/icub/skin/right_arm_comp");
  EXPECT_EQ(skin_port("icubSim", SkinPartId::Torso), "/icubSim/skin/torso_comp");
}

TEST(RobotPorts, JointFramesAreDegreesInPortOrder) {
  JointVector q = JointVector::Zero();
  apply_joint_state(JointPart::Torso, std::vector<double>{10, 20, 30}, q, "/icub/torso/state:o");
  EXPECT_NEAR(q[kTorsoYaw], 10 * M_PI / 180, 1e-12);  // the port starts with yaw
  EXPECT_NEAR(q[kTorsoPitch], 30 * M_PI / 180, 1e-12);
  std::vector<double> arm(16, 0.0);
  arm[3] = 45;   // elbow
  arm[10] = 99;  // a finger: not modelled, ignored
  apply_joint_state(JointPart::LeftArm, arm, q, "left_arm");
  EXPECT_NEAR(q[kLeftElbow], M_PI / 4, 1e-12);
  for (JointPart p : kJointParts) {
    JointVector r = JointVector::Random();
    JointVector back = JointVector::Zero();
    apply_joint_state(p, joint_state_frame(p, r), back, "round trip");
    for (int j : joint_port_layout(p)) {
      if (j >= 0) {
        EXPECT_NEAR(back[j], r[j], 1e-12);
      }
    }
  }
  EXPECT_EQ(joint_state_frame(JointPart::RightArm, q).size(), 16u);
}

TEST(RobotPorts, ShortFramesAndNaNsAreErrorsNamingThePortAndValue) {
  JointVector q = JointVector::Zero();
  try {
    apply_joint_state(JointPart::Head, std::vector<double>{1, 2, 3}, q, "/icub/head/state:o");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.where().file, "/icub/head/state:o");
    EXPECT_EQ(e.where().field, "head joints");
  }
  try {
    apply_joint_state(JointPart::Head, std::vector<double>{1, 2, std::nan(""), 4, 5, 6}, q, "head");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.where().column, 3);
  }
  EXPECT_EQ(q[kNeckPitch], 0.0);  // nothing applied from a bad frame
}

TEST(RobotPorts, SkinFramesGivePressurePerTaxelBySlot) {
  const RobotModel robot = RobotModel::icub_v2();
  const SkinPart forearm = make_procedural_part(robot, SkinPartId::LeftForearm);
  std::vector<double> frame(384, 0.0);
  const int slot = forearm.taxels[5].slot;
  frame[static_cast<std::size_t>(slot)] = 120;
  const auto p = taxel_pressures(forearm, frame, "left_forearm_comp");
  ASSERT_EQ(p.size(), forearm.taxels.size());
  EXPECT_EQ(p[5], 120);
  EXPECT_EQ(p[4], 0);
  EXPECT_THROW(taxel_pressures(forearm, std::vector<double>(100, 0.0), "short"), Error);
  // And back out: an activation vector in skinGui's layout.
  std::vector<double> act(forearm.taxels.size(), 0.0);
  act[5] = 0.5;
  const auto gui = skin_gui_frame(forearm, act);
  ASSERT_EQ(gui.size(), 384u);
  EXPECT_EQ(gui[static_cast<std::size_t>(slot)], 127.5);
}

TEST(RobotPorts, SkinEventsParseAndRejectMalformedContacts) {
  const auto b = net::parse_text(
      "((1848 4 2 6) (0.06 -0.029 0.009) (-0.46 0.0 0.0) (0.0 0.0 0.0) (0.06 -0.029 0.009) (0.998 -0.005 0.008) "
      "(47 48) 9.303242)");
  const auto c = parse_skin_events(b, "skin_events");
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].skin_part, SkinPartId::RightUpperArm);
  EXPECT_EQ(c[0].taxels, (std::vector<int>{47, 48}));
  EXPECT_NEAR(c[0].normal.x(), 0.998, 1e-12);
  EXPECT_DOUBLE_EQ(c[0].pressure, 9.303242);
  auto field_of = [](const char* text) {
    try {
      parse_skin_events(net::parse_text(text), "log");
    } catch (const Error& e) {
      return e.where().field;
    }
    return std::string("none");
  };
  EXPECT_EQ(field_of("((1 2 3 9) (0 0 0) (0 0 0) (0 0 0) (0 0 0) (0 0 1) (1) 1.0)"), "skinPart");
  EXPECT_EQ(field_of("((1 2 3 2) (0 0) (0 0 0) (0 0 0) (0 0 0) (0 0 1) (1) 1.0)"), "CoP");
  EXPECT_EQ(field_of("((1 2 3 2) (0 0 0) (0 0 0) (0 0 0) (0 0 0) (0 0 1) (-1) 1.0)"), "taxels");
  EXPECT_EQ(field_of("(1 2 3)"), "contact");
}

TEST(RobotPorts, VisualEventsAsTheWrapperSentThemOrAPlainPoint) {
  const auto e = parse_visual_events(
      net::parse_text("(-0.3 0.1 0.2 0.0 0.0 -0.1 0.03 optFlow 1.0) (-0.4 0.0 0.1 0.0 0.0 0.0 -1 pf3dTracker 0.5)"),
      "events:i");
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0].source, "optFlow");
  EXPECT_DOUBLE_EQ(e[0].velocity.z(), -0.1);
  EXPECT_DOUBLE_EQ(e[1].radius, -1);
  const auto p = parse_visual_events(net::parse_text("-0.3 0.1 0.25"), "point:i");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].source, "point");
  EXPECT_DOUBLE_EQ(p[0].position.z(), 0.25);
  EXPECT_THROW(parse_visual_events(net::parse_text("(1 2 3)"), "events:i"), Error);
  EXPECT_THROW(parse_visual_events(net::parse_text("(1 2 3 4 5 6 nan x 0)"), "events:i"), Error);
}

TEST(RobotPorts, PpsEventsAggregInVisuoTactileRFsFormat) {
  PartActivationEvent e;
  e.part = SkinPartId::LeftForearm;
  e.link_point = Vec3(0.01, 0.02, 0.03);
  e.root_point = Vec3(-0.3, -0.2, 0.05);
  e.magnitude = 0.75;
  EXPECT_EQ(net::to_text(pps_events_aggreg({e})),
            "(2 0.0100000000000000002082 0.0200000000000000004163 0.0299999999999999988898 0.0 0.0 1.0 "
            "-0.299999999999999988898 -0.200000000000000011102 0.0500000000000000027756 0.0 0.0 1.0 0.75 l_forearm)");
  EXPECT_TRUE(pps_events_aggreg({}).empty());
}

TEST(RobotPorts, TheRealSkinEventsLogMapsOntoThePartsSlots) {
  PERISKIN_REQUIRE_SHARED(dir, "skin-events-log");
  const net::DumperLog log = net::read_dumper_log(dir);
  std::map<SkinPartId, int> touched;
  for (const auto& r : log.records) {
    for (const SkinEventContact& c : parse_skin_events(r.bottle, dir.string())) {
      for (int t : c.taxels) {
        EXPECT_LT(t, skin_part_slots(c.skin_part)) << "line " << r.line;
      }
      ++touched[c.skin_part];
    }
  }
  // Both forearms and both hands were touched (../shared/data/README.md).
  for (SkinPartId p : {SkinPartId::LeftHand, SkinPartId::LeftForearm, SkinPartId::RightHand, SkinPartId::RightForearm}) {
    EXPECT_GT(touched[p], 0) << skin_part_name(p);
  }
}

}  // namespace
}  // namespace periskin
