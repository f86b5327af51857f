// WorldModel (sim/world_model.h), EventLog (sim/world_events.h) and the simulated body
// as a BodySource (sim/bullet_body.h).
#include "sim/world_model.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "sim/bullet_body.h"
#include "sim/world_events.h"
#include "support/icub.h"

namespace periskin {
namespace {

using testing::icub;
using testing::icub_skin;

TEST(WorldModel, IndexesTheLinkOfEverySkinPart) {
  WorldModel m(icub(), icub_skin());
  ASSERT_EQ(m.part_links.size(), icub_skin().parts().size());
  for (std::size_t p = 0; p < m.part_links.size(); ++p)
    EXPECT_EQ(icub().links()[static_cast<std::size_t>(m.part_links[p])].name,
              icub_skin().parts()[p].link);
  EXPECT_EQ(m.part_index(icub_skin().parts()[2].id), 2u);
  EXPECT_TRUE(m.learning);
  EXPECT_TRUE(m.errors.part_errors.empty());
}

TEST(WorldModel, APartOnAnUnknownLinkIsRefusedAndTheModelKept) {
  WorldModel m(icub(), icub_skin());
  SkinModel bad = icub_skin();
  bad.find(SkinPartId::Torso)->link = "tail";
  try {
    m.set_skin(bad);
    ADD_FAILURE() << "accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("tail"), std::string::npos) << e.what();
  }
  EXPECT_EQ(m.skin.find(SkinPartId::Torso)->link, icub_skin().find(SkinPartId::Torso)->link);
  EXPECT_EQ(m.part_links.size(), icub_skin().parts().size());
}

TEST(EventLog, KeepsTheMostRecentAndCountsThemAll) {
  EventLog log;
  for (std::size_t i = 0; i < EventLog::kCapacity + 5; ++i)
    log.add(0.1 * static_cast<double>(i), "event " + std::to_string(i));
  EXPECT_EQ(log.logged(), EventLog::kCapacity + 5);
  ASSERT_EQ(log.events().size(), EventLog::kCapacity);
  EXPECT_EQ(log.events().front().text, "event 5");
  EXPECT_EQ(log.events().back().text, "event " + std::to_string(EventLog::kCapacity + 4));
}

// The simulated body follows its commands: a move carries the links there during the tick
// (Bullet derives their velocities), a teleport puts them there at rest.
TEST(BulletBody, GoesWhereItIsCommandedAndFeelsWithBullet) {
  JointVector q = icub().home();
  BulletBody body(icub(), icub_skin(), PhysicsParams{}, icub().link_poses(q));
  EXPECT_FALSE(body.measured_joints()) << "a kinematic body is where it is commanded";
  ASSERT_NE(body.physics(), nullptr);
  q[kLeftElbow] += 0.3;
  const auto target = icub().link_poses(q);
  body.command(q, target, BodyMotion::Move);
  body.advance(0.001);
  for (std::size_t i = 0; i < target.size(); ++i)
    EXPECT_TRUE(body.physics()->robot_pose()[i].isApprox(target[i], 1e-9));
  ASSERT_EQ(body.tactile().size(), icub_skin().parts().size());
  EXPECT_TRUE(body.contacts().empty());

  // A ball 5 mm into the skin of the left palm presses it.
  const SkinPart& hand = *icub_skin().find(SkinPartId::LeftHand);
  const Iso3& pose = target[static_cast<std::size_t>(*icub().link_index(hand.link))];
  const Taxel& t = hand.taxels[hand.taxels.size() / 2];
  ObjectSpec ball;
  ball.size = 0.02;
  ball.gravity = false;
  ball.pose = Iso3(Eigen::Translation3d(pose * t.position + pose.linear() * t.normal * 0.015));
  ASSERT_TRUE(body.physics()->add_object(ball).added());
  body.command(q, target, BodyMotion::Teleport);
  body.advance(0.001);
  bool touched = false;
  for (const SkinContact& c : body.contacts()) touched |= c.part == SkinPartId::LeftHand;
  const std::size_t p = static_cast<std::size_t>(&hand - icub_skin().parts().data());
  EXPECT_GT(body.tactile()[p][static_cast<std::size_t>(t.slot)], 0.0);
  EXPECT_TRUE(touched);
}

}  // namespace
}  // namespace periskin
