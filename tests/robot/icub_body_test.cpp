#include "robot/icub_body.h"

#include <gtest/gtest.h>

#include <set>

#include "core/rng.h"

namespace periskin {
namespace {

const RobotModel& icub() {
  static const RobotModel m = RobotModel::icub_v2();
  return m;
}

const BodyShape& shape(const std::string& name) {
  const auto i = icub().shape_index(name);
  if (!i) throw std::runtime_error("no shape " + name);
  return icub().shapes()[static_cast<std::size_t>(*i)];
}

Iso3 world(const BodyShape& s, const JointVector& q) {
  return icub().link_poses(q)[static_cast<std::size_t>(s.link)] * s.local;
}

Iso3 link_pose(const std::string& link, const JointVector& q) {
  return icub().link_poses(q)[static_cast<std::size_t>(*icub().link_index(link))];
}

// Highest / lowest world z of an ellipsoid or a box.
double extent_z(const BodyShape& s, const Iso3& pose, double sign) {
  const Mat3& r = pose.linear();
  const Vec3 half = s.kind == BodyShape::Kind::Box ? Vec3(0.5 * s.size) : s.size;
  double reach = 0;
  if (s.kind == BodyShape::Kind::Box)
    reach =
        std::abs(r(2, 0)) * half.x() + std::abs(r(2, 1)) * half.y() + std::abs(r(2, 2)) * half.z();
  else
    reach = Vec3(r(2, 0) * half.x(), r(2, 1) * half.y(), r(2, 2) * half.z()).norm();
  return pose.translation().z() + sign * reach;
}

// Signed "inside" measure of a point for an ellipsoid: < 1 inside.
double ellipsoid_level(const BodyShape& s, const Iso3& pose, const Vec3& p) {
  const Vec3 l = pose.inverse() * p;
  return Vec3(l.x() / s.size.x(), l.y() / s.size.y(), l.z() / s.size.z()).squaredNorm();
}

bool inside_box(const BodyShape& s, const Iso3& pose, const Vec3& p, double margin) {
  const Vec3 l = pose.inverse() * p;
  return (l.cwiseAbs() - 0.5 * s.size).maxCoeff() < -margin;
}

TEST(IcubBody, EveryShapeIsWellFormed) {
  std::set<std::string> names;
  ASSERT_GT(icub().shapes().size(), 50u);
  for (const BodyShape& s : icub().shapes()) {
    EXPECT_TRUE(names.insert(s.name).second) << s.name;
    ASSERT_GE(s.link, 0) << s.name;
    ASSERT_LT(s.link, static_cast<int>(icub().links().size())) << s.name;
    EXPECT_TRUE(s.local.linear().isUnitary(1e-9)) << s.name;
    EXPECT_GT(s.local.linear().determinant(), 0) << s.name;
    EXPECT_GT(s.size.x(), 0) << s.name;
    if (s.kind != BodyShape::Kind::Sphere) {
      EXPECT_GT(s.size.y(), 0) << s.name;
      if (s.kind != BodyShape::Kind::Capsule) {
        EXPECT_GT(s.size.z(), 0) << s.name;
      }
    }
    for (int c = 0; c < 4; ++c) EXPECT_TRUE(s.color[c] >= 0 && s.color[c] <= 1) << s.name;
  }
  for (const char* n :
       {"pelvis", "l_thigh", "r_shank", "l_foot", "chest_cover", "chest_back", "neck", "head_shell",
        "face_plate", "l_eyeball", "r_pupil", "l_shoulder_pitch_housing", "r_shoulder_roll_housing",
        "l_upper_arm_cover", "r_forearm_cover", "l_palm_cover", "r_thumb", "l_index_tip",
        "r_little_tip"})
    EXPECT_TRUE(icub().shape_index(n).has_value()) << n;
}

TEST(IcubBody, SkinCoversAreTheExpectedShapes) {
  std::set<std::string> covers;
  for (const BodyShape& s : icub().shapes())
    if (s.skin_cover) covers.insert(s.name);
  std::set<std::string> expected = {"chest_cover"};
  for (const char* s : {"l_", "r_"}) {
    for (const char* p : {"upper_arm_cover", "forearm_cover", "palm_cover"})
      expected.insert(std::string(s) + p);
    for (const auto f : kFingerNames) expected.insert(std::string(s) + std::string(f) + "_tip");
  }
  EXPECT_EQ(covers, expected);
}

TEST(IcubBody, RightSideMirrorsTheLeftInAnyArmPosture) {
  Rng rng(11);
  for (int trial = 0; trial < 3; ++trial) {
    JointVector q = icub().home();
    for (int i = 0; i < 7; ++i)
      q[kLeftShoulderPitch + i] = q[kRightShoulderPitch + i] =
          rng.uniform(-0.4, 0.4) + q[kLeftShoulderPitch + i];
    const auto poses = icub().link_poses(q);
    int pairs = 0;
    for (const BodyShape& l : icub().shapes()) {
      if (l.name.rfind("l_", 0) != 0) continue;
      const BodyShape& r = shape("r_" + l.name.substr(2));
      EXPECT_EQ(l.kind, r.kind);
      EXPECT_EQ(l.size, r.size);
      EXPECT_EQ(l.skin_cover, r.skin_cover);
      const Iso3 lw = poses[static_cast<std::size_t>(l.link)] * l.local;
      const Iso3 rw = poses[static_cast<std::size_t>(r.link)] * r.local;
      // Same place and axis (every kind is symmetric about its local z up to the
      // ends, boxes also under axis flips, so x and y may differ in sign).
      const Iso3 m = mirror_sagittal(lw);
      EXPECT_LT((rw.translation() - m.translation()).norm(), 1e-9) << l.name;
      const double z_dot = rw.linear().col(2).dot(m.linear().col(2));
      const bool tapered = l.kind == BodyShape::Kind::Cylinder && l.size.x() != l.size.y();
      EXPECT_GT(tapered ? z_dot : std::abs(z_dot), 1 - 1e-9) << l.name;
      if (l.kind == BodyShape::Kind::Box || l.kind == BodyShape::Kind::Ellipsoid) {
        EXPECT_GT(std::abs(rw.linear().col(0).dot(m.linear().col(0))), 1 - 1e-9) << l.name;
      }
      ++pairs;
    }
    EXPECT_GT(pairs, 25);
  }
}

TEST(IcubBody, ForearmCoverSpansElbowToWrist) {
  const JointVector& q = icub().home();  // frame 6 is the forearm's own: exact in any pose
  for (const char* s : {"l_", "r_"}) {
    const std::string side = s;
    const BodyShape& c = shape(side + "forearm_cover");
    EXPECT_EQ(icub().links()[static_cast<std::size_t>(c.link)].name, side + "forearm");
    ASSERT_EQ(c.kind, BodyShape::Kind::Cylinder);
    EXPECT_TRUE(c.skin_cover);
    const Iso3 w = world(c, q);
    const Vec3 minus_end = w * Vec3(0, 0, -0.5 * c.size.z()),
               plus_end = w * Vec3(0, 0, 0.5 * c.size.z());
    const Vec3 elbow = link_pose(side + "elbow", q).translation();
    const Vec3 wrist = link_pose(side + "forearm", q).translation();
    EXPECT_LT((minus_end - elbow).norm(), 0.015) << side;
    EXPECT_LT((plus_end - wrist).norm(), 0.010) << side;
    EXPECT_NEAR(c.size.x(), 0.042, 1e-12);  // elbow end
    EXPECT_NEAR(c.size.y(), 0.033, 1e-12);  // wrist end
  }
}

TEST(IcubBody, UpperArmCoverSpansShoulderToElbow) {
  // At zero the elbow frame's origin lies on the upper arm's axis (with the elbow
  // bent it swings 1.5 cm around the elbow axis).
  const JointVector q = JointVector::Zero();
  const BodyShape& c = shape("l_upper_arm_cover");
  const Iso3 w = world(c, q);
  const Vec3 axis = w.linear().col(2);
  const Vec3 elbow = link_pose("l_elbow", q).translation();
  const Vec3 shoulder = link_pose("l_shoulder_pitch", q).translation();
  EXPECT_GT(axis.dot((shoulder - elbow).normalized()), 0.999);
  const Vec3 lo = w * Vec3(0, 0, -0.5 * c.size.z()), hi = w * Vec3(0, 0, 0.5 * c.size.z());
  EXPECT_LT((lo - elbow).norm(), 0.015);
  EXPECT_LT((hi - shoulder).norm(), 0.05);
  EXPECT_GT((hi - shoulder).norm(), 0.02);  // leaves the shoulder joint visible
}

TEST(IcubBody, HandIsBeyondTheWristWithFingersBeyondThePalm) {
  const JointVector& q = icub().home();
  for (const char* s : {"l_", "r_"}) {
    const std::string side = s;
    const Vec3 elbow = link_pose(side + "elbow", q).translation();
    const Vec3 wrist = link_pose(side + "forearm", q).translation();
    const Vec3 along = (wrist - elbow).normalized();
    const Iso3 palm = world(shape(side + "palm_cover"), q);
    EXPECT_GT((palm.translation() - wrist).dot(along), 0.02) << side;
    // The hand frame's origin lies on the palm face (the skin file's plane z = 0).
    const Iso3 hand = link_pose(side + "hand", q);
    const Vec3 local = palm.inverse() * hand.translation();
    EXPECT_NEAR(std::abs(local.z()), 0.011, 1e-9) << side;
    // The palm faces away from the box: -z9 on the left, +z9 on the right (real files).
    const Vec3 palm_normal = (side == "l_" ? -1.0 : 1.0) * hand.linear().col(2);
    EXPECT_LT((palm.translation() - hand.translation()).dot(palm_normal), 0) << side;
    const double palm_reach = (palm.translation() - wrist).dot(hand.linear().col(0)) + 0.0345;
    for (const char* f : {"index", "middle", "ring", "little"}) {
      const Iso3 tip = world(shape(side + f + "_tip"), q);
      EXPECT_GT((tip.translation() - wrist).dot(hand.linear().col(0)), palm_reach + 0.05) << f;
    }
    // The thumb is opposed: its tip stands out on the palm side, near the index.
    const BodyShape& thumb_tip = shape(side + "thumb_tip");
    const Vec3 tt = world(thumb_tip, q).translation();
    EXPECT_GT((tt - hand.translation()).dot(palm_normal), 0.02) << side;
    const Vec3 index_root = world(shape(side + "index"), q).translation();
    EXPECT_LT((tt - index_root).norm(), 0.07) << side;
  }
}

TEST(IcubBody, FingersAreSpreadInPortOrder) {
  // Index next to the thumb, little farthest from it, 16 mm apart.
  const JointVector& q = icub().home();
  const Iso3 hand = link_pose("l_hand", q);
  const Vec3 thumb = world(shape("l_thumb_base"), q).translation();
  double last = -1;
  for (const char* f : {"index", "middle", "ring", "little"}) {
    const double d = (hand.inverse() * world(shape(std::string("l_") + f), q).translation() -
                      hand.inverse() * thumb)
                         .y();
    EXPECT_GT(d, last + 0.015) << f;
    last = d;
  }
}

TEST(IcubBody, HeadSitsAboveTheNeckAndEyesMatchTheirFrames) {
  for (const JointVector& q : {icub().home(), icub().posture("look_at_hand")}) {
    const BodyShape& neck = shape("neck");
    const Iso3 nw = world(neck, q);
    const Vec3 neck_top = nw * Vec3(0, 0, 0.5 * neck.size.z());
    const Iso3 head = world(shape("head_shell"), q);
    const Vec3 neck_axis = nw.linear().col(2);
    EXPECT_GT((head.translation() - neck_top).dot(neck_axis), 0.0);
    EXPECT_LT(ellipsoid_level(shape("head_shell"), head, neck_top),
              1.0);  // the neck enters the head
    for (const char* s : {"l_", "r_"}) {
      const std::string side = s;
      const Iso3 eye = link_pose(side + "eye", q);
      const BodyShape& ball = shape(side + "eyeball");
      EXPECT_LT((world(ball, q).translation() - eye.translation()).norm(), 1e-12);
      const Vec3 pupil = world(shape(side + "pupil"), q).translation() - eye.translation();
      EXPECT_GT(pupil.normalized().dot(eye.linear().col(2)), 1 - 1e-12);
      // The front of each eye stands out of the face plate and of the shell.
      const Vec3 front = eye.translation() + ball.size.x() * eye.linear().col(2);
      EXPECT_GT(ellipsoid_level(shape("face_plate"), world(shape("face_plate"), q), front), 1.0);
      EXPECT_GT(ellipsoid_level(shape("head_shell"), head, front), 1.0);
    }
  }
}

TEST(IcubBody, FeetTouchTheFloorAndTheRobotIsAboutAMetreTall) {
  const JointVector& q = icub().home();
  for (const char* f : {"l_foot", "r_foot"})
    EXPECT_NEAR(extent_z(shape(f), world(shape(f), q), -1), -icub().root_height(), 1e-12) << f;
  double lowest = 1e9;
  for (const BodyShape& s : icub().shapes())
    if (s.kind == BodyShape::Kind::Box) lowest = std::min(lowest, extent_z(s, world(s, q), -1));
  EXPECT_NEAR(lowest, -icub().root_height(), 1e-12);
  const double top = extent_z(shape("head_shell"), world(shape("head_shell"), q), +1);
  EXPECT_NEAR(top + icub().root_height(), 1.04, 0.03);  // "Height about 1.04 m"
}

TEST(IcubBody, ChestFitsBetweenTheArms) {
  // At home and at zero the upper arm and forearm covers stay out of the chest box.
  for (const JointVector& q : {icub().home(), icub().posture("zero")}) {
    for (const char* torso : {"chest_cover", "chest_yoke"}) {
      const BodyShape& chest = shape(torso);
      const Iso3 cw = world(chest, q);
      for (const char* cover : {"l_upper_arm_cover", "r_upper_arm_cover", "l_forearm_cover"}) {
        const BodyShape& c = shape(cover);
        const Iso3 w = world(c, q);
        for (int i = 0; i <= 10; ++i) {
          const double t = i / 10.0;
          const double z = (t - 0.5) * c.size.z(), r = c.size.x() + t * (c.size.y() - c.size.x());
          for (int k = 0; k < 24; ++k) {
            const double a = 2 * kPi * k / 24;
            const Vec3 p = w * Vec3(r * std::cos(a), r * std::sin(a), z);
            EXPECT_FALSE(inside_box(chest, cw, p, 0.002)) << torso << " " << cover << " t " << t;
          }
        }
      }
    }
  }
}

TEST(IcubBody, ShouldersAndHipsAreWhereTheReferenceSays) {
  const JointVector q = JointVector::Zero();
  const Vec3 shoulder = link_pose("l_shoulder_pitch", q).translation();
  EXPECT_LT((world(shape("l_shoulder_ball"), q).translation() - shoulder).norm(), 1e-12);
  const Iso3 housing = world(shape("l_shoulder_pitch_housing"), q);
  EXPECT_LT((housing.translation() - shoulder).norm(), 0.05);
  EXPECT_NEAR(world(shape("l_hip"), q).translation().y(), -0.0681, 1e-12);
  EXPECT_NEAR(world(shape("r_hip"), q).translation().z(), -0.1199, 1e-12);
  const BodyShape& chest = shape("chest_cover");
  EXPECT_NEAR(chest.size.y(), 0.134, 1e-12);  // 0.134 wide
}

}  // namespace
}  // namespace periskin
