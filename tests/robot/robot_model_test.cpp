#include "robot/robot_model.h"

#include <gtest/gtest.h>

#include <set>

#include "core/error.h"
#include "core/rng.h"
#include "robot/icub_body.h"

namespace periskin {
namespace {

constexpr double kMm = 1e-3;

const RobotModel& icub() {
  static const RobotModel m = RobotModel::icub_v2();
  return m;
}

Vec3 origin_of(const RobotModel& m, const JointVector& q, const std::string& link) {
  const auto i = m.link_index(link);
  EXPECT_TRUE(i.has_value()) << link;
  return m.link_poses(q)[static_cast<std::size_t>(*i)].translation();
}

// The reference's sanity figures (root frame, m): the left side takes the first sign.
struct Figure {
  const char* link;
  Vec3 left;
};

void expect_figures(const JointVector& q, std::initializer_list<Figure> figures) {
  for (const Figure& f : figures) {
    const std::string name = f.link;
    const Vec3 right(f.left.x(), -f.left.y(), f.left.z());
    const Vec3 l = origin_of(icub(), q, "l_" + name), r = origin_of(icub(), q, "r_" + name);
    EXPECT_LT((l - f.left).cwiseAbs().maxCoeff(), 1 * kMm) << "l_" << name << ": " << l.transpose();
    EXPECT_LT((r - right).cwiseAbs().maxCoeff(), 1 * kMm) << "r_" << name << ": " << r.transpose();
  }
}

TEST(RobotModelSanity, ZeroPoseMatchesTheReference) {
  // Shoulder = frame 3, wrist = 7, hand = 9; eyes: last frame of the eye chains.
  expect_figures(JointVector::Zero(), {{"shoulder_pitch", Vec3(-0.011, -0.110, 0.175)},
                                       {"forearm", Vec3(-0.011, -0.110, -0.118)},
                                       {"hand", Vec3(-0.011, -0.084, -0.181)},
                                       {"eye", Vec3(-0.056, -0.034, 0.347)}});
}

TEST(RobotModelSanity, HomePoseMatchesTheReference) {
  expect_figures(icub().home(), {{"elbow", Vec3(-0.104, -0.171, 0.056)},
                                 {"forearm", Vec3(-0.239, -0.209, 0.040)},
                                 {"hand", Vec3(-0.304, -0.202, 0.026)}});
}

TEST(RobotModelSanity, EyeOpticalAxesPointForwardAtZero) {
  const auto poses = icub().link_poses(JointVector::Zero());
  for (const char* eye : {"l_eye", "r_eye"}) {
    const Vec3 z = poses[static_cast<std::size_t>(*icub().link_index(eye))].linear().col(2);
    EXPECT_GT(z.dot(-Vec3::UnitX()), 1 - 1e-9) << eye;
  }
}

TEST(RobotModelJoints, NamesAreUniqueAndLimitsOrdered) {
  const auto& j = icub().joints();
  ASSERT_EQ(static_cast<int>(j.size()), kNumJoints);
  std::set<std::string> names;
  for (const auto& info : j) {
    EXPECT_TRUE(names.insert(info.name).second) << info.name;
    EXPECT_LT(info.min, info.max) << info.name;
    EXPECT_GT(info.max_velocity, 0) << info.name;
  }
  EXPECT_EQ(icub().joint_index("l_elbow"), kLeftElbow);
  EXPECT_EQ(icub().joint_index("eyes_vergence"), kEyesVergence);
  EXPECT_EQ(icub().joint_index("torso_pitch"), kTorsoPitch);
  EXPECT_FALSE(icub().joint_index("l_knee").has_value());
}

TEST(RobotModelJoints, LimitsFollowTheReferenceTables) {
  const auto deg = [](int joint) {
    const auto& info = icub().joints()[static_cast<std::size_t>(joint)];
    return std::pair{rad2deg(info.min), rad2deg(info.max)};
  };
  EXPECT_NEAR(deg(kLeftShoulderPitch).first, -95.5, 1e-9);
  EXPECT_NEAR(deg(kRightShoulderRoll).second, 160.8, 1e-9);
  EXPECT_NEAR(deg(kRightElbow).first, 5.5, 1e-9);
  EXPECT_NEAR(deg(kTorsoPitch).second, 84, 1e-9);
  EXPECT_NEAR(deg(kNeckRoll).first, -70, 1e-9);
  EXPECT_NEAR(deg(kEyesVersion).first, -50, 1e-9);
  EXPECT_NEAR(deg(kEyesVergence).second, 90, 1e-9);
  // Velocities: torso 50, arm 100, neck 100, eyes 200 deg/s.
  EXPECT_NEAR(rad2deg(icub().joints()[kTorsoYaw].max_velocity), 50, 1e-9);
  EXPECT_NEAR(rad2deg(icub().joints()[kLeftWristYaw].max_velocity), 100, 1e-9);
  EXPECT_NEAR(rad2deg(icub().joints()[kEyesTilt].max_velocity), 200, 1e-9);
}

TEST(RobotModelJoints, ClampBringsEveryJointIntoItsLimits) {
  JointVector q = JointVector::Constant(10.0);  // rad: far above every maximum
  q[kLeftElbow] = -10.0;
  const JointVector c = icub().clamp(q);
  EXPECT_TRUE(icub().within_limits(c));
  EXPECT_FALSE(icub().within_limits(q));
  EXPECT_DOUBLE_EQ(c[kLeftElbow], icub().joints()[kLeftElbow].min);
  EXPECT_DOUBLE_EQ(c[kTorsoPitch], icub().joints()[kTorsoPitch].max);
  const JointVector home = icub().home();
  EXPECT_EQ(icub().clamp(home), home);  // already inside: unchanged
}

TEST(RobotModelJoints, ClampRejectsNaNNamingTheJoint) {
  JointVector q = icub().home();
  q[kRightWristPitch] = std::numeric_limits<double>::quiet_NaN();
  try {
    icub().clamp(q);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.where().field, "r_wrist_pitch");
  }
}

TEST(RobotModelChains, ChainAnglesTakeTheFlatJoints) {
  Rng rng(7);
  JointVector q;
  for (int i = 0; i < kNumJoints; ++i) q[i] = rng.uniform(-1, 1);
  const VecX arm = icub().chain_angles(ChainId::RightArm, q);
  ASSERT_EQ(arm.size(), 10);
  EXPECT_EQ(arm[0], q[kTorsoPitch]);
  EXPECT_EQ(arm[2], q[kTorsoYaw]);
  EXPECT_EQ(arm[3], q[kRightShoulderPitch]);
  EXPECT_EQ(arm[9], q[kRightWristYaw]);
  const VecX torso = icub().chain_angles(ChainId::Torso, q);
  ASSERT_EQ(torso.size(), 3);
  EXPECT_EQ(torso[1], q[kTorsoRoll]);
  for (const ChainId id : {ChainId::Torso, ChainId::LeftArm, ChainId::RightArm})
    EXPECT_EQ(static_cast<int>(icub().chain_joints(id).size()), icub().chain(id).size());
}

TEST(RobotModelChains, EyePansCombineVersionAndVergence) {
  JointVector q = JointVector::Zero();
  q[kNeckYaw] = 0.2;
  q[kEyesTilt] = -0.1;
  q[kEyesVersion] = 0.3;
  q[kEyesVergence] = 0.4;
  const VecX l = icub().chain_angles(ChainId::LeftEye, q);
  const VecX r = icub().chain_angles(ChainId::RightEye, q);
  ASSERT_EQ(l.size(), 8);
  EXPECT_DOUBLE_EQ(l[5], 0.2);
  EXPECT_DOUBLE_EQ(l[6], -0.1);
  EXPECT_DOUBLE_EQ(l[7], 0.3 + 0.2);
  EXPECT_DOUBLE_EQ(r[7], 0.3 - 0.2);
}

TEST(RobotModelChains, VergenceMakesTheOpticalAxesCross) {
  // With vergence, the two optical axes meet in front of the robot, on its midline.
  JointVector q = JointVector::Zero();
  q[kEyesVergence] = deg2rad(20);
  const auto poses = icub().link_poses(q);
  const Iso3& l = poses[static_cast<std::size_t>(*icub().link_index("l_eye"))];
  const Iso3& r = poses[static_cast<std::size_t>(*icub().link_index("r_eye"))];
  const Vec3 lz = l.linear().col(2), rz = r.linear().col(2);
  // Closest points of the two axes.
  const Vec3 w = l.translation() - r.translation();
  const double b = lz.dot(rz), d = lz.dot(w), e = rz.dot(w);
  const double s = (b * e - d) / (1 - b * b), t = (e - b * d) / (1 - b * b);
  const Vec3 pl = l.translation() + s * lz, pr = r.translation() + t * rz;
  EXPECT_LT((pl - pr).norm(), 1e-6);
  EXPECT_GT(s, 0.05);            // in front of the eyes
  EXPECT_NEAR(pl.y(), 0, 1e-6);  // on the midline
  EXPECT_NEAR(s, 0.034 / std::sin(deg2rad(10)), 1e-3);
}

TEST(RobotModelLinks, IndexByName) {
  const auto& links = icub().links();
  std::set<std::string> names;
  for (std::size_t i = 0; i < links.size(); ++i) {
    EXPECT_TRUE(names.insert(links[i].name).second) << links[i].name;
    EXPECT_EQ(icub().link_index(links[i].name), static_cast<int>(i));
  }
  for (const char* n : {"root", "chest", "neck_pitch", "neck_roll", "head", "l_eye", "r_eye",
                        "l_shoulder_pitch", "r_shoulder_roll", "l_upper_arm", "r_elbow",
                        "l_forearm", "r_wrist_pitch", "l_hand", "r_hand"})
    EXPECT_TRUE(icub().link_index(n).has_value()) << n;
  EXPECT_FALSE(icub().link_index("l_foot").has_value());
  const LinkInfo& fa = links[static_cast<std::size_t>(*icub().link_index("r_forearm"))];
  EXPECT_EQ(fa.chain, ChainId::RightArm);
  EXPECT_EQ(fa.frame, 7);
}

TEST(RobotModelLinks, PosesFollowTheChains) {
  Rng rng(8);
  JointVector q;
  for (int i = 0; i < kNumJoints; ++i) q[i] = rng.uniform(-0.5, 0.5);
  const auto poses = icub().link_poses(q);
  ASSERT_EQ(poses.size(), icub().links().size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const LinkInfo& l = icub().links()[i];
    if (l.frame < 0) {
      EXPECT_TRUE(poses[i].isApprox(Iso3::Identity()));
      continue;
    }
    const auto f = icub().chain(l.chain).frames(icub().chain_angles(l.chain, q));
    EXPECT_TRUE(poses[i].isApprox(f[static_cast<std::size_t>(l.frame)], 1e-12)) << l.name;
  }
  std::vector<Iso3> out(poses.size());
  icub().link_poses(q, out.data());
  for (std::size_t i = 0; i < poses.size(); ++i) EXPECT_TRUE(out[i].isApprox(poses[i], 1e-15));
}

TEST(RobotModelLinks, ArmsAreMirrorImagesForEqualAngles) {
  // Body shapes of the right side are the mirror of the left (icub_body.h): that is
  // only right if every right link frame is the mirrored left one up to a fixed
  // rotation, whatever the (equal) joint angles.
  Rng rng(9);
  const auto zero = icub().link_poses(JointVector::Zero());
  for (int trial = 0; trial < 10; ++trial) {
    JointVector q = JointVector::Zero();
    for (int i = 0; i < 7; ++i) {
      const double a = rng.uniform(-1, 1);
      q[kLeftShoulderPitch + i] = a;
      q[kRightShoulderPitch + i] = a;
    }
    const auto poses = icub().link_poses(q);
    for (const char* name : {"shoulder_pitch", "shoulder_roll", "upper_arm", "elbow", "forearm",
                             "wrist_pitch", "hand"}) {
      const auto li = static_cast<std::size_t>(*icub().link_index(std::string("l_") + name));
      const auto ri = static_cast<std::size_t>(*icub().link_index(std::string("r_") + name));
      // A shape fixed in the left link, mirrored at zero, then carried by the right link.
      const Iso3 right_local = zero[ri].inverse() * mirror_sagittal(zero[li]);
      const Iso3 carried = poses[ri] * right_local;
      EXPECT_TRUE(carried.isApprox(mirror_sagittal(poses[li]), 1e-9)) << name << " trial " << trial;
    }
  }
}

TEST(RobotModelPostures, HomeIsTheReferenceHome) {
  const JointVector& h = icub().posture("home");
  const double arm[7] = {-30, 30, 0, 45, 0, 0, 0};
  for (int i = 0; i < 7; ++i) {
    EXPECT_NEAR(rad2deg(h[kLeftShoulderPitch + i]), arm[i], 1e-12);
    EXPECT_NEAR(rad2deg(h[kRightShoulderPitch + i]), arm[i], 1e-12);
  }
  for (int j : {kTorsoPitch, kTorsoRoll, kTorsoYaw, kNeckPitch, kNeckRoll, kNeckYaw, kEyesTilt,
                kEyesVersion, kEyesVergence})
    EXPECT_EQ(h[j], 0.0);
  EXPECT_EQ(&icub().home(), &h);
}

TEST(RobotModelPostures, AllKnownPosturesAreWithinLimits) {
  for (const char* n : {"home", "zero", "arms_forward", "hands_up", "look_at_hand"})
    EXPECT_TRUE(icub().postures().count(n)) << n;
  for (const auto& [name, q] : icub().postures()) EXPECT_TRUE(icub().within_limits(q)) << name;
  // "zero" is the DH zero brought into the limits: only the elbows move (to 5.5 deg).
  const JointVector& z = icub().posture("zero");
  for (int i = 0; i < kNumJoints; ++i) {
    if (i == kLeftElbow || i == kRightElbow)
      EXPECT_NEAR(rad2deg(z[i]), 5.5, 1e-12);
    else
      EXPECT_EQ(z[i], 0.0) << icub().joints()[static_cast<std::size_t>(i)].name;
  }
}

TEST(RobotModelPostures, DemoPosturesDoWhatTheirNamesSay) {
  const RobotModel& m = icub();
  const Vec3 shoulder = origin_of(m, m.home(), "l_shoulder_pitch");
  // arms_forward: hands well ahead of the chest at shoulder height or so.
  const Vec3 fwd = origin_of(m, m.posture("arms_forward"), "l_hand");
  EXPECT_LT(fwd.x(), -0.25);
  EXPECT_GT(fwd.z(), shoulder.z() - 0.05);
  // hands_up: wrists above the shoulders, forearms pointing up.
  const JointVector& up = m.posture("hands_up");
  const Vec3 wrist = origin_of(m, up, "l_forearm"), elbow = origin_of(m, up, "l_elbow");
  EXPECT_GT(wrist.z(), shoulder.z() + 0.1);
  EXPECT_GT((wrist - elbow).normalized().z(), 0.9);
  // look_at_hand: the left hand lies close to both optical axes.
  const JointVector& look = m.posture("look_at_hand");
  const auto poses = m.link_poses(look);
  const Vec3 hand = poses[static_cast<std::size_t>(*m.link_index("l_hand"))].translation();
  for (const char* eye : {"l_eye", "r_eye"}) {
    const Iso3& e = poses[static_cast<std::size_t>(*m.link_index(eye))];
    const Vec3 d = hand - e.translation();
    const double off_axis = (d - d.dot(e.linear().col(2)) * e.linear().col(2)).norm();
    EXPECT_LT(off_axis, 0.05) << eye;
    EXPECT_GT(d.dot(e.linear().col(2)), 0.2) << eye;
  }
}

TEST(RobotModelPostures, UnknownPostureThrowsListingTheKnownOnes) {
  try {
    icub().posture("moonwalk");
    FAIL() << "no error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("moonwalk"), std::string::npos);
    EXPECT_NE(what.find("home"), std::string::npos);
  }
}

TEST(RobotModelGeometry, RootHeightIsTheLegLength) {
  EXPECT_NEAR(icub().root_height(), 0.1199 + 0.2345 + 0.2005 + 0.068, 1e-12);
  EXPECT_GE(icub().root_height(), 0.60);
  EXPECT_LE(icub().root_height(), 0.63);
}

}  // namespace
}  // namespace periskin
