#include "sim/world.h"

#include <gtest/gtest.h>

#include <numeric>
#include <set>

#include "core/resources.h"

#include "sim/scripted_sources.h"
#include "skin/position_file.h"
#include "skin/procedural_skin.h"
#include "support/test_support.h"

namespace periskin {
namespace {

const RobotModel& robot() {
  static const RobotModel r = RobotModel::icub_v2();
  return r;
}

// The contacts rule switched live, through a real World (Bullet physics, the procedural
// skin, the 2015 code's palm template of scenes/train-right-palm.toml, where the fingertips
// have no representation): three approaches at the index fingertip's centre (slot 9), each
// pressing only fingertip taxels after passing through the palm modules' fields. Under
// "represented" (the scene's, the 2015 code's) such a touch teaches nothing; switched to
// "part" it teaches the four palm modules negatives; switched back, nothing again.
TEST(World, AFingertipTouchTeachesThePalmOnlyUnderThePartContactsRule) {
  SceneDescription d = load_scene(resource_file("scenes", "train-right-palm.toml"), robot());
  ASSERT_EQ(d.pps_contacts, ContactRule::Represented);
  d.showers.resize(1);
  ShowerSpec& shower = d.showers[0];
  shower.start = 0.1;
  shower.request.count = 3;
  ApproachRequest& a = shower.request.approach;
  a.part = SkinPartId::RightHand;
  a.slot = 9;
  a.slots.clear();
  a.landing_sigma = 0;
  a.start_spread = 0;
  a.speed_min = a.speed_max = 0.1;
  World w(d);
  const std::size_t p = *w.part_index(SkinPartId::RightHand);
  const PartRepresentation& palm = w.pps().part(p);
  ASSERT_EQ(palm.ids(), (std::vector<int>{101, 103, 118, 137}));
  const auto counts = [&](bool positive) {
    std::vector<double> out;
    for (int k = 0; k < palm.size(); ++k) {
      const auto& c = positive ? palm.representation(k).positive_counts()
                               : palm.representation(k).negative_counts();
      out.push_back(std::accumulate(c.begin(), c.end(), 0.0));
    }
    return out;
  };
  // Runs the next approach to its end; the r_hand slots it pressed.
  const auto next_approach = [&] {
    std::set<int> pressed;
    const std::size_t ended = w.approach_outcomes().size();
    for (int i = 0; i < 3000 && w.approach_outcomes().size() == ended; ++i) {
      w.step_for(0.01);
      const std::vector<double>& pressure = w.skin_state()[p].pressure;
      for (std::size_t k = 0; k < pressure.size(); ++k)
        if (pressure[k] > 0) pressed.insert(static_cast<int>(k));
    }
    EXPECT_EQ(w.approach_outcomes().size(), ended + 1) << "the approach did not end";
    return pressed;
  };
  const auto only_fingertips = [](const std::set<int>& pressed) {
    return !pressed.empty() && *pressed.rbegin() < 96;  // the palm's slots are 96-143
  };
  const std::vector<double> none(4, 0.0);

  const std::set<int> first = next_approach();  // under "represented"
  ASSERT_TRUE(only_fingertips(first)) << first.size() << " slots pressed";
  EXPECT_EQ(w.counters().part_contacts.at(SkinPartId::RightHand), 1u);
  EXPECT_EQ(w.counters().learned_events, 0u);
  EXPECT_EQ(counts(false), none);

  w.set_contact_rule(ContactRule::AnyOnPart);
  EXPECT_EQ(next_approach(), first);  // the same touch
  EXPECT_EQ(w.counters().learned_events, 1u);
  const std::vector<double> taught = counts(false);
  for (std::size_t k = 0; k < taught.size(); ++k)
    EXPECT_GT(taught[k], 0.0) << "palm module " << palm.ids()[k] << " learned no negative";
  EXPECT_EQ(counts(true), none);  // no palm module was touched

  w.set_contact_rule(ContactRule::Represented);
  EXPECT_EQ(next_approach(), first);
  EXPECT_EQ(w.counters().part_contacts.at(SkinPartId::RightHand), 3u);
  EXPECT_EQ(w.counters().learned_events, 1u);
  EXPECT_EQ(counts(false), taught);
  EXPECT_EQ(counts(true), none);
}

TEST(World, StartsInTheScenePostureWithOverrides) {
  const SceneDescription d =
      parse_scene("[robot]\nposture = \"home\"\n[robot.joints]\nl_elbow = 80\n", "w.toml", robot());
  World w(d);
  JointVector expected = robot().home();
  expected[kLeftElbow] = deg2rad(80);
  EXPECT_TRUE(w.joints().isApprox(expected, 1e-12));
  EXPECT_EQ(w.skin().parts().size(), std::size(kAllSkinParts));
  EXPECT_EQ(w.time(), 0.0);
}

TEST(World, SetJointsClampsAndMovesTheTaxels) {
  World w(parse_scene("", "w.toml", robot()));
  const SkinPart& forearm = *w.skin().find(SkinPartId::LeftForearm);
  const Taxel& t = forearm.taxels.front();
  const Vec3 before = w.taxel_position(forearm, t);
  JointVector q = w.joints();
  q[kLeftShoulderPitch] = deg2rad(-60);
  q[kLeftElbow] = deg2rad(1000);  // far beyond the limit
  w.set_joints(q);
  EXPECT_NEAR(w.joints()[kLeftElbow], robot().joints()[kLeftElbow].max, 1e-12);
  const Vec3 after = w.taxel_position(forearm, t);
  EXPECT_GT((after - before).norm(), 0.01);
  // The world position is the link pose applied to the link-frame position.
  const int link = *robot().link_index(forearm.link);
  EXPECT_TRUE(after.isApprox(w.link_pose(link) * t.position, 1e-12));
  EXPECT_NEAR(w.taxel_normal(forearm, t).norm(), 1.0, 1e-12);
}

TEST(World, SkinStateHasOneValuePerSlot) {
  World w(parse_scene("", "w.toml", robot()));
  ASSERT_EQ(w.skin_state().size(), w.skin().parts().size());
  for (std::size_t i = 0; i < w.skin().parts().size(); ++i) {
    EXPECT_EQ(w.skin_state()[i].pressure.size(),
              static_cast<std::size_t>(w.skin().parts()[i].num_slots));
    EXPECT_EQ(w.skin_state()[i].activation.size(), w.skin_state()[i].pressure.size());
  }
}

TEST(World, SceneCalibrationReplacesAPart) {
  testing::TempDir dir;
  // A calibration written by the project itself: the procedural left forearm moved by 1 cm.
  SkinPart part = make_procedural_part(robot(), SkinPartId::LeftForearm);
  for (auto& t : part.taxels) t.position.z() += 0.01;
  write_skin_position_file(dir / "calib/lf.txt", part);
  const std::string scene = "[skin.calibration]\nl_forearm = \"calib/lf.txt\"\n";
  World w(parse_scene(scene, (dir / "scene.toml").string(), robot()));
  const SkinPart& got = *w.skin().find(SkinPartId::LeftForearm);
  EXPECT_NE(got.source, "procedural");
  ASSERT_EQ(got.taxels.size(), part.taxels.size());
  EXPECT_NEAR(got.taxels[0].position.z(), part.taxels[0].position.z(), 1e-6);
}

TEST(World, MissingCalibrationFileIsAnErrorNamingIt) {
  const std::string scene = "[skin.calibration]\nl_forearm = \"nowhere/lf.txt\"\n";
  try {
    World w(parse_scene(scene, "/tmp/s.toml", robot()));
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("nowhere/lf.txt"), std::string::npos) << e.what();
  }
}

TEST(World, StepsAtAFixedTick) {
  World w(parse_scene("", "w.toml", robot()));
  for (int i = 0; i < 250; ++i) w.step();
  EXPECT_EQ(w.ticks(), 250u);
  EXPECT_NEAR(w.time(), 0.25, 1e-12);
}

}  // namespace
}  // namespace periskin

namespace periskin {
namespace {

TEST(World, TheBelievedBodyCarriesTheCalibrationErrors) {
  const SceneDescription d =
      parse_scene("[belief.joints]\nl_elbow = 10\n[belief.parts]\nr_hand = [0.0, 0.0, 0.05]\n",
                  "b.toml", RobotModel::icub_v2());
  World w(d);
  const SkinPart& forearm = *w.skin().find(SkinPartId::LeftForearm);
  const SkinPart& hand = *w.skin().find(SkinPartId::RightHand);
  // The true body is where the joints are; the believed one is off by the errors.
  const int link = *w.robot().link_index(forearm.link);
  EXPECT_TRUE(
      w.link_pose(link).isApprox(w.robot().link_poses(w.joints())[static_cast<std::size_t>(link)]));
  EXPECT_GT(
      (w.believed_part_pose(forearm).translation() - w.part_pose(forearm).translation()).norm(),
      0.005);
  EXPECT_NEAR((w.believed_part_pose(hand).translation() - w.part_pose(hand).translation()).norm(),
              0.05, 1e-9);
  // The peripersonal space sits on the believed body.
  const std::size_t p = *w.part_index(SkinPartId::RightHand);
  const Taxel* t = hand.taxel_at_slot(w.pps().virtual_ids(p)[0]);
  ASSERT_NE(t, nullptr);
  EXPECT_TRUE(w.pps().virtual_poses(p)[0].position.isApprox(
      w.believed_part_pose(hand) * t->position, 1e-9));
}

TEST(World, PerceptionReportsAtTheCameraRate) {
  World w(parse_scene("[perception]\nrate = 20\nposition_noise = 0.0\n[gaze]\nenabled = false\n",
                      "p.toml", RobotModel::icub_v2()));
  ObjectSpec o;
  o.gravity = false;
  o.pose = Iso3(Eigen::Translation3d(Vec3(-0.8, 0.0, 0.3)));
  o.linear_velocity = Vec3(0.5, 0, 0);
  ASSERT_TRUE(w.add_object(o).added());
  int updates = 0;
  double last_stamp = -1;
  for (int i = 0; i < 1000; ++i) {
    w.step();
    ASSERT_EQ(w.perceived_objects().size(), 1u);
    if (w.perceived_objects()[0].stamp != last_stamp) {
      ++updates;
      last_stamp = w.perceived_objects()[0].stamp;
    }
  }
  EXPECT_NEAR(updates, 20, 1);
  // Between two measurements the belief lags the truth.
  EXPECT_LE((w.perceived_objects()[0].position - w.object(0)->pose.translation()).norm(),
            0.5 * 0.05 + 1e-9);
}

}  // namespace
}  // namespace periskin

namespace periskin {
namespace {

TEST(World, TheEyesFollowTheNearestObjectInReach) {
  World w(parse_scene("", "g.toml", RobotModel::icub_v2()));
  ObjectSpec o;
  o.gravity = false;
  o.size = 0.02;
  const Vec3 target(-0.35, -0.15, 0.25);  // in front, to the robot's left, at eye level
  o.pose = Iso3(Eigen::Translation3d(target));
  ASSERT_TRUE(w.add_object(o).added());
  const JointVector before = w.joints();
  w.step_for(1.5);
  EXPECT_GT(std::abs(w.joints()[kNeckYaw] - before[kNeckYaw]) + std::abs(w.joints()[kEyesVersion]),
            0.1);
  for (Side eye : {Side::Left, Side::Right})
    EXPECT_LT(optical_axis_distance(w.robot(), w.joints(), eye, target), 0.01);
  // Gone from reach: back to straight ahead.
  w.clear_objects();
  w.step_for(3.0);
  EXPECT_NEAR(w.joints()[kNeckYaw], 0.0, 0.02);
  EXPECT_NEAR(w.joints()[kEyesVersion], 0.0, 0.02);
}

}  // namespace
}  // namespace periskin

namespace periskin {
namespace {

TEST(World, OneThresholdForThePeripersonalSpaceAndTheController) {
  World w(parse_scene("[pps]\nthreshold = 0.3\n[control]\nmode = \"avoid\"\n", "t.toml",
                      RobotModel::icub_v2()));
  EXPECT_DOUBLE_EQ(w.pps().params().threshold, 0.3);
  PpsParams p = w.pps().params();
  p.threshold = 0.5;
  w.set_pps_params(p);
  EXPECT_DOUBLE_EQ(w.pps().params().threshold, 0.5);
  // A threshold the controller refuses changes neither.
  p.threshold = 1.0;
  EXPECT_THROW(w.set_pps_params(p), Error);
  EXPECT_DOUBLE_EQ(w.pps().params().threshold, 0.5);
}

}  // namespace
}  // namespace periskin

namespace periskin {
namespace {

// Another body than Bullet (a robot's, a log's): the same World learns from its touches,
// and has no simulated objects to add or move.
TEST(World, RunsOnABodyThatIsNotSimulated) {
  World w(parse_scene("", "b.toml", RobotModel::icub_v2()));
  ASSERT_TRUE(w.add_object(ObjectSpec{}).added());
  auto body = std::make_unique<testing::ScriptedBody>(w.skin());
  body->part_of = testing::part_indices(w.skin());
  SkinContact c;
  c.object = 3;
  c.part = SkinPartId::Torso;
  c.slots = {w.skin().find(SkinPartId::Torso)->taxels[0].slot};
  body->script[2] = {c};
  const testing::ScriptedBody& scripted = *body;
  w.set_body(std::move(body));
  EXPECT_EQ(w.body().name(), "scripted");
  EXPECT_TRUE(w.objects().empty()) << "the simulated objects went with the simulated body";
  EXPECT_FALSE(w.add_object(ObjectSpec{}).added());
  EXPECT_FALSE(w.start_approach(ApproachRequest{}).added());
  w.step();
  EXPECT_EQ(scripted.last_motion, BodyMotion::Teleport) << "it starts where the joints are";
  w.step();
  EXPECT_EQ(w.counters().contacts, 1u);
  EXPECT_EQ(w.counters().part_contacts.at(SkinPartId::Torso), 1u);
  const std::size_t torso = *w.part_index(SkinPartId::Torso);
  EXPECT_GT(w.skin_state()[torso].pressure[static_cast<std::size_t>(c.slots[0])], 0.0);
}

}  // namespace
}  // namespace periskin
