// BelievedBody and BodyErrors (sim/believed_body.h): the robot's belief about its body.
#include "sim/believed_body.h"

#include <gtest/gtest.h>

#include <limits>

#include "core/error.h"
#include "support/icub.h"
#include "support/test_support.h"

namespace periskin {
namespace {

using testing::icub;
using testing::icub_skin;

std::vector<int> part_links() {
  std::vector<int> links;
  for (const SkinPart& p : icub_skin().parts()) links.push_back(*icub().link_index(p.link));
  return links;
}

std::size_t index_of(SkinPartId id) {
  return static_cast<std::size_t>(icub_skin().find(id) - icub_skin().parts().data());
}

TEST(BelievedBody, WithoutErrorsItIsTheTrueBody) {
  const JointVector q = icub().home();
  const auto poses = icub().link_poses(q);
  BelievedBody b;
  b.update(icub(), icub_skin(), part_links(), BodyErrors{}, q, poses);
  EXPECT_EQ(b.joints(), q);
  ASSERT_EQ(b.link_poses().size(), poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i)
    EXPECT_TRUE(b.link_poses()[i].isApprox(poses[i], 0));
  ASSERT_EQ(b.part_poses().size(), icub_skin().parts().size());
  const auto links = part_links();
  for (std::size_t p = 0; p < links.size(); ++p)
    EXPECT_TRUE(b.part_pose(p).isApprox(poses[static_cast<std::size_t>(links[p])], 0));
}

TEST(BelievedBody, JointOffsetsAndPartErrorsMoveTheBelievedParts) {
  const JointVector q = icub().home();
  const auto poses = icub().link_poses(q);
  BodyErrors e;
  e.joint_offsets[kLeftElbow] = deg2rad(10);
  e.part_errors[SkinPartId::RightHand] = Iso3(Eigen::Translation3d(0, 0, 0.05));
  BelievedBody b;
  b.update(icub(), icub_skin(), part_links(), e, q, poses);
  EXPECT_NEAR(b.joints()[kLeftElbow] - q[kLeftElbow], deg2rad(10), 1e-15);
  const auto believed = icub().link_poses(q + e.joint_offsets);
  const std::size_t forearm = index_of(SkinPartId::LeftForearm);
  const std::size_t hand = index_of(SkinPartId::RightHand);
  const auto links = part_links();
  EXPECT_TRUE(b.part_pose(forearm).isApprox(believed[static_cast<std::size_t>(links[forearm])]));
  EXPECT_GT((b.part_pose(forearm).translation() -
             poses[static_cast<std::size_t>(links[forearm])].translation())
                .norm(),
            0.005);
  EXPECT_NEAR((b.part_pose(hand).translation() -
               poses[static_cast<std::size_t>(links[hand])].translation())
                  .norm(),
              0.05, 1e-12);
}

TEST(BodyErrors, NonFiniteErrorsAreRefused) {
  BodyErrors e;
  EXPECT_NO_THROW(e.validate());
  e.joint_offsets[kNeckYaw] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(e.validate(), Error);
  BodyErrors p;
  p.part_errors[SkinPartId::Torso] =
      Iso3(Eigen::Translation3d(std::numeric_limits<double>::infinity(), 0, 0));
  try {
    p.validate();
    ADD_FAILURE() << "accepted";
  } catch (const Error& err) {
    EXPECT_NE(std::string(err.what()).find("torso"), std::string::npos) << err.what();
  }
}

}  // namespace
}  // namespace periskin
