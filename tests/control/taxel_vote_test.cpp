#include "control/taxel_vote.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "core/error.h"

namespace periskin {
namespace {

ControlTaxel taxel(Vec3 p, Vec3 n, double a, int id = -1) {
  return ControlTaxel{p, n.normalized(), a, id};
}

double angle_between(const Vec3& a, const Vec3& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0));
}

// Three taxels over the threshold and one under it, at positions far from the origin.
std::vector<ControlTaxel> patch() {
  return {taxel(Vec3(-0.25, -0.20, 0.05), Vec3(-1, 0.2, 0), 0.5, 11),
          taxel(Vec3(-0.26, -0.21, 0.06), Vec3(-1, 0, 0.3), 0.8, 12),
          taxel(Vec3(-0.24, -0.19, 0.04), Vec3(-1, -0.1, -0.1), 0.9, 13),
          taxel(Vec3(-0.20, -0.10, 0.00), Vec3(0, 1, 0), 0.3, 14)};
}

TEST(TaxelVote, PaperWeightingIsEquationsFiveAndSix) {
  const std::vector<ControlTaxel> t = patch();
  std::vector<int> voters;
  const PartVote v = vote_part(t, 0.4, VoteWeighting::Paper, &voters);
  ASSERT_EQ(v.voters, 3);
  Vec3 p = Vec3::Zero(), n = Vec3::Zero();
  for (int i = 0; i < 3; ++i) {
    p += t[static_cast<std::size_t>(i)].activation * t[static_cast<std::size_t>(i)].position;
    n += t[static_cast<std::size_t>(i)].activation * t[static_cast<std::size_t>(i)].normal;
  }
  EXPECT_TRUE(v.point.isApprox(p / 3, 1e-12));
  EXPECT_TRUE(v.normal.isApprox(n / 3, 1e-12));
  EXPECT_NEAR(v.max_activation, 0.9, 1e-15);
  EXPECT_NEAR(v.activation_sum, 0.5 + 0.8 + 0.9, 1e-12);
  EXPECT_EQ(voters, (std::vector<int>{0, 1, 2}));
  EXPECT_TRUE(v.direction.isApprox(n.normalized(), 1e-12));
}

TEST(TaxelVote, WeightedMeanStaysOnThePatchWhilePapersPointIsPulledToTheOrigin) {
  const std::vector<ControlTaxel> t = patch();
  const PartVote paper = vote_part(t, 0.4, VoteWeighting::Paper);
  const PartVote mean = vote_part(t, 0.4, VoteWeighting::WeightedMean);
  Vec3 p = Vec3::Zero();
  double sum = 0;
  for (int i = 0; i < 3; ++i) {
    p += t[static_cast<std::size_t>(i)].activation * t[static_cast<std::size_t>(i)].position;
    sum += t[static_cast<std::size_t>(i)].activation;
  }
  EXPECT_TRUE(mean.point.isApprox(p / sum, 1e-12));
  // The weighted mean lies within the voters' bounding box; the paper's P does not.
  for (int k = 0; k < 3; ++k) {
    double lo = 1e9, hi = -1e9;
    for (int i = 0; i < 3; ++i) {
      lo = std::min(lo, t[static_cast<std::size_t>(i)].position[k]);
      hi = std::max(hi, t[static_cast<std::size_t>(i)].position[k]);
    }
    EXPECT_GE(mean.point[k], lo - 1e-12);
    EXPECT_LE(mean.point[k], hi + 1e-12);
  }
  // Paper's P is the weighted mean scaled toward the origin by the mean activation.
  const double mean_activation = sum / 3;
  EXPECT_TRUE(paper.point.isApprox(mean_activation * mean.point, 1e-12));
  EXPECT_LT(paper.point.norm(), mean.point.norm() - 0.05);
  // N: same direction, lengths in the same ratio.
  EXPECT_LT(angle_between(paper.normal, mean.normal), 1e-6);
  EXPECT_NEAR(paper.normal.norm(), mean_activation * mean.normal.norm(), 1e-12);
  EXPECT_TRUE(paper.direction.isApprox(mean.direction, 1e-12));
}

TEST(TaxelVote, WithActivationsOfOneBothWeightingsAgree) {
  std::vector<ControlTaxel> t = patch();
  for (ControlTaxel& x : t) x.activation = 1.0;
  const PartVote paper = vote_part(t, 0.4, VoteWeighting::Paper);
  const PartVote mean = vote_part(t, 0.4, VoteWeighting::WeightedMean);
  EXPECT_EQ(paper.voters, 4);
  EXPECT_TRUE(paper.point.isApprox(mean.point, 1e-12));
  EXPECT_TRUE(paper.normal.isApprox(mean.normal, 1e-12));
}

TEST(TaxelVote, ThresholdIsStrictAndLive) {
  const std::vector<ControlTaxel> t = patch();
  EXPECT_EQ(vote_part(t, 0.5, VoteWeighting::WeightedMean).voters, 2);  // 0.5 does not exceed 0.5
  EXPECT_EQ(vote_part(t, 0.2, VoteWeighting::WeightedMean).voters, 4);
  EXPECT_EQ(vote_part(t, 0.95, VoteWeighting::WeightedMean).voters, 0);
  const PartVote none = vote_part(t, 0.95, VoteWeighting::WeightedMean);
  EXPECT_FALSE(none.usable());
  EXPECT_EQ(none.point, Vec3::Zero());
}

TEST(TaxelVote, NormalsAreTreatedAsDirections) {
  std::vector<ControlTaxel> unit = patch();
  std::vector<ControlTaxel> scaled = unit;
  for (ControlTaxel& x : scaled) x.normal *= 3.7;  // a caller that forgot to normalise
  const PartVote a = vote_part(unit, 0.4, VoteWeighting::WeightedMean);
  const PartVote b = vote_part(scaled, 0.4, VoteWeighting::WeightedMean);
  EXPECT_TRUE(a.normal.isApprox(b.normal, 1e-12));
  EXPECT_TRUE(a.point.isApprox(b.point, 1e-12));
}

TEST(TaxelVote, NonFiniteTaxelsAreIgnoredAndCounted) {
  const std::vector<ControlTaxel> clean = patch();
  std::vector<ControlTaxel> dirty = clean;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  dirty.push_back(taxel(Vec3(0, 0, 0), Vec3(1, 0, 0), nan));
  dirty.push_back(ControlTaxel{Vec3(inf, 0, 0), Vec3(1, 0, 0), 0.9, -1});
  dirty.push_back(ControlTaxel{Vec3(0, 0, 0), Vec3(nan, 0, 0), 0.9, -1});
  dirty.push_back(ControlTaxel{Vec3(0, 0, 0), Vec3::Zero(), 0.9, -1});
  dirty.push_back(ControlTaxel{Vec3(0, 0, 0), Vec3(1, 0, 0), inf, -1});
  const PartVote a = vote_part(clean, 0.4, VoteWeighting::WeightedMean);
  const PartVote b = vote_part(dirty, 0.4, VoteWeighting::WeightedMean);
  EXPECT_EQ(b.ignored, 5);
  EXPECT_EQ(b.voters, a.voters);
  EXPECT_TRUE(b.point.isApprox(a.point, 1e-12));
  EXPECT_TRUE(b.normal.isApprox(a.normal, 1e-12));
  EXPECT_TRUE(all_finite(b.point) && all_finite(b.normal));
}

TEST(TaxelVote, ActivationsAboveOneCountAsOne) {
  std::vector<ControlTaxel> t = {taxel(Vec3(0.1, 0, 0), Vec3(1, 0, 0), 5.0),
                                 taxel(Vec3(0.3, 0, 0), Vec3(1, 0, 0), 1.0)};
  const PartVote v = vote_part(t, 0.4, VoteWeighting::WeightedMean);
  EXPECT_NEAR(v.point.x(), 0.2, 1e-12);
  EXPECT_NEAR(v.max_activation, 1.0, 1e-15);
}

TEST(TaxelVote, OpposedNormalsCancelAndCannotLead) {
  const std::vector<ControlTaxel> t = {taxel(Vec3(0, 0, 0), Vec3(0, 0, 1), 0.7),
                                       taxel(Vec3(0, 0.01, 0), Vec3(0, 0, -1), 0.7)};
  const PartVote v = vote_part(t, 0.4, VoteWeighting::WeightedMean);
  EXPECT_EQ(v.voters, 2);
  EXPECT_EQ(v.direction, Vec3::Zero());
  EXPECT_FALSE(v.usable());
  const std::vector<PartVote> votes = {v};
  EXPECT_FALSE(most_activated(votes).has_value());
}

// The paper's warning: a palm and a forearm facing each other. Averaging the two parts
// together cancels the normals and puts P in the air; voting per part does not.
TEST(TaxelVote, SeveralPartsTheMostActivatedLeadsInsteadOfAnAverage) {
  const std::vector<ControlTaxel> forearm = {taxel(Vec3(-0.2, -0.15, 0.0), Vec3(0, 1, 0), 0.6),
                                             taxel(Vec3(-0.21, -0.15, 0.0), Vec3(0, 1, 0), 0.55)};
  const std::vector<ControlTaxel> palm = {taxel(Vec3(-0.2, -0.05, 0.0), Vec3(0, -1, 0), 0.8),
                                          taxel(Vec3(-0.21, -0.05, 0.0), Vec3(0, -1, 0), 0.7)};
  std::vector<ControlTaxel> together = forearm;
  together.insert(together.end(), palm.begin(), palm.end());
  const PartVote merged = vote_part(together, 0.4, VoteWeighting::WeightedMean);
  // Merged: the normals nearly cancel and P lies between the parts, on neither.
  EXPECT_LT(merged.normal.norm(), 0.2);
  EXPECT_GT(std::abs(merged.point.y() - (-0.15)), 0.03);
  EXPECT_GT(std::abs(merged.point.y() - (-0.05)), 0.03);

  const std::vector<PartVote> votes = {vote_part(forearm, 0.4, VoteWeighting::WeightedMean),
                                       vote_part(palm, 0.4, VoteWeighting::WeightedMean)};
  const std::optional<int> lead = most_activated(votes);
  ASSERT_TRUE(lead.has_value());
  EXPECT_EQ(*lead, 1);  // the palm: 0.8 > 0.6
  EXPECT_LT(angle_between(votes[1].direction, Vec3(0, -1, 0)), 1e-6);
  EXPECT_NEAR(votes[1].point.y(), -0.05, 1e-12);
}

TEST(TaxelVote, TiesGoToMoreVotersThenToTheEarlierPart) {
  const std::vector<ControlTaxel> one = {taxel(Vec3(0, 0, 0), Vec3(1, 0, 0), 0.7)};
  const std::vector<ControlTaxel> two = {taxel(Vec3(0, 0, 0), Vec3(1, 0, 0), 0.7),
                                         taxel(Vec3(0, 0, 0), Vec3(1, 0, 0), 0.5)};
  std::vector<PartVote> votes = {vote_part(one, 0.4, VoteWeighting::WeightedMean),
                                 vote_part(two, 0.4, VoteWeighting::WeightedMean)};
  EXPECT_EQ(most_activated(votes), 1);
  votes = {vote_part(two, 0.4, VoteWeighting::WeightedMean),
           vote_part(two, 0.4, VoteWeighting::WeightedMean)};
  EXPECT_EQ(most_activated(votes), 0);
  votes = {};
  EXPECT_FALSE(most_activated(votes).has_value());
}

TEST(ControlPartTest, MountsFollowTheLinkFrames) {
  const RobotModel robot = RobotModel::icub_v2();
  struct Case {
    const char* link;
    ChainId chain;
    int frame;
  };
  for (const Case& c :
       {Case{"l_hand", ChainId::LeftArm, 9}, Case{"l_forearm", ChainId::LeftArm, 7},
        Case{"l_upper_arm", ChainId::LeftArm, 5}, Case{"r_hand", ChainId::RightArm, 9},
        Case{"r_forearm", ChainId::RightArm, 7}, Case{"r_upper_arm", ChainId::RightArm, 5},
        Case{"chest", ChainId::Torso, 2}}) {
    const ControlPart p = make_control_part(robot, c.link, c.link);
    EXPECT_EQ(p.chain, c.chain) << c.link;
    EXPECT_EQ(p.frame, c.frame) << c.link;
    EXPECT_EQ(p.name, c.link);
  }
}

TEST(ControlPartTest, BadMountsAreRejectedNamingTheField) {
  const RobotModel robot = RobotModel::icub_v2();
  for (const char* link : {"nowhere", "root", "l_eye", "head"}) {
    try {
      make_control_part(robot, "x", link);
      ADD_FAILURE() << link << " was accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.where().field, "control.part.link") << link;
    }
  }
}

TEST(TaxelVote, WeightingNamesRoundTrip) {
  for (VoteWeighting w : {VoteWeighting::WeightedMean, VoteWeighting::Paper})
    EXPECT_EQ(vote_weighting_from(to_string(w)), w);
  EXPECT_FALSE(vote_weighting_from("median").has_value());
}

}  // namespace
}  // namespace periskin
