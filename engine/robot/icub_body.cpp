// [SECTION] Colours and pose helpers
// [SECTION] Builder     root-frame or link-frame placement, mirrored sides
// [SECTION] Legs and pelvis
// [SECTION] Torso and head
// [SECTION] Arms and hands
#include "robot/icub_body.h"

#include <string>
#include <utility>

#include "core/error.h"

namespace periskin {

// ---- [SECTION] Colours and pose helpers --------------------------------------------------------
namespace {

// iCub colours: white/light grey plastic covers, dark grey mechanics, a black face.
const Vec4f kWhite(0.93f, 0.93f, 0.91f, 1.0f);
const Vec4f kLightGrey(0.76f, 0.77f, 0.78f, 1.0f);
const Vec4f kMidGrey(0.50f, 0.51f, 0.53f, 1.0f);
const Vec4f kDarkGrey(0.22f, 0.23f, 0.25f, 1.0f);
const Vec4f kPalmGrey(0.27f, 0.27f, 0.29f, 1.0f);
const Vec4f kFace(0.07f, 0.07f, 0.08f, 1.0f);
const Vec4f kEyeWhite(0.96f, 0.96f, 0.94f, 1.0f);
const Vec4f kPupil(0.02f, 0.02f, 0.03f, 1.0f);

using Kind = BodyShape::Kind;

Iso3 at(const Vec3& p) {
  Iso3 t = Iso3::Identity();
  t.translation() = p;
  return t;
}

Iso3 at(const Vec3& p, const Mat3& r) {
  Iso3 t = at(p);
  t.linear() = r;
  return t;
}

// A pose centred between a and b whose local z runs from a to b.
Iso3 segment(const Vec3& a, const Vec3& b) {
  return at(0.5 * (a + b), frame_from_z(b - a));
}

// Rotation whose local z is `z` and whose local x is as close as possible to `x_hint`.
Mat3 frame_zx(const Vec3& z, const Vec3& x_hint) {
  const Vec3 zz = z.normalized();
  const Vec3 x = (x_hint - x_hint.dot(zz) * zz).normalized();
  Mat3 r;
  r.col(0) = x;
  r.col(1) = zz.cross(x);
  r.col(2) = zz;
  return r;
}

}  // namespace

Vec3 mirror_sagittal(const Vec3& p) {
  return Vec3(p.x(), -p.y(), p.z());
}

Iso3 mirror_sagittal(const Iso3& pose) {
  const Mat3 m = Vec3(1, -1, 1).asDiagonal();
  Iso3 out = Iso3::Identity();
  out.linear() = m * pose.linear() * m;
  out.translation() = m * pose.translation();
  return out;
}

std::string_view side_prefix(Side side) {
  return side == Side::Left ? "l_" : "r_";
}

// ---- [SECTION] Builder -------------------------------------------------------------------------
namespace {

class BodyBuilder {
 public:
  explicit BodyBuilder(const RobotModel& robot)
      : robot_(robot), zero_(robot.link_poses(JointVector::Zero())) {}

  const Iso3& zero_pose(const std::string& link) const { return zero_[index(link)]; }

  // A shape placed in the root frame with the robot at the zero pose.
  void root(std::string name, const std::string& link, Kind kind, const Iso3& pose, Vec3 size,
            const Vec4f& color, bool cover = false) {
    local(std::move(name), link, kind, zero_pose(link).inverse() * pose, size, color, cover);
  }

  // A shape placed in its link frame.
  void local(std::string name, const std::string& link, Kind kind, const Iso3& pose, Vec3 size,
             const Vec4f& color, bool cover = false) {
    BodyShape s;
    s.name = std::move(name);
    s.link = static_cast<int>(index(link));
    s.local = pose;
    s.kind = kind;
    s.size = size;
    s.color = color;
    s.skin_cover = cover;
    shapes_.push_back(std::move(s));
  }

  // A left-side shape in the root frame at the zero pose ("l_" + name on "l_" + link)
  // and its mirror image on the right.
  void sides_root(const std::string& name, const std::string& link, Kind kind, const Iso3& pose,
                  Vec3 size, const Vec4f& color, bool cover = false) {
    root("l_" + name, "l_" + link, kind, pose, size, color, cover);
    root("r_" + name, "r_" + link, kind, mirror_sagittal(pose), size, color, cover);
  }

  // A left-side shape given in the left link's frame, and its mirror image.
  void sides_local(const std::string& name, const std::string& link, Kind kind, const Iso3& pose,
                   Vec3 size, const Vec4f& color, bool cover = false) {
    sides_root(name, link, kind, zero_pose("l_" + link) * pose, size, color, cover);
  }

  // A left-side capsule from a to b (end-cap centres at a and b) in the left link's frame.
  void sides_capsule(const std::string& name, const std::string& link, const Vec3& a, const Vec3& b,
                     double radius, const Vec4f& color, bool cover = false) {
    sides_local(name, link, Kind::Capsule, segment(a, b), Vec3(radius, radius, (b - a).norm()),
                color, cover);
  }

  std::vector<BodyShape> take() { return std::move(shapes_); }

 private:
  std::size_t index(const std::string& link) const {
    const auto i = robot_.link_index(link);
    if (!i) throw Error("body geometry: unknown link '" + link + "'");
    return static_cast<std::size_t>(*i);
  }

  const RobotModel& robot_;
  std::vector<Iso3> zero_;
  std::vector<BodyShape> shapes_;
};

// ---- [SECTION] Legs and pelvis -----------------------------------------------------------------
// Standing straight: hips at y +-0.0681, 0.1199 below the root; thigh 0.2345, shank
// 0.2005, ankle to sole 0.068, so the soles are at z = -root_height().
void add_legs(BodyBuilder& b, double root_height) {
  const double hip_z = -0.1199, knee_z = hip_z - 0.2345, ankle_z = knee_z - 0.2005;
  const double sole_z = -root_height;
  b.root("pelvis", "root", Kind::Box, at(Vec3(0.002, 0, -0.068)), Vec3(0.095, 0.150, 0.070),
         kLightGrey);
  b.root("torso_pitch_axle", "root", Kind::Cylinder, at(Vec3(0, 0, 0), frame_from_z(Vec3::UnitY())),
         Vec3(0.030, 0.030, 0.120), kDarkGrey);
  for (const Side side : {Side::Left, Side::Right}) {
    const std::string s(side_prefix(side));
    const double y = side == Side::Left ? -0.0681 : 0.0681;
    b.root(s + "hip", "root", Kind::Sphere, at(Vec3(0, y, hip_z)), Vec3(0.036, 0, 0), kDarkGrey);
    b.root(s + "thigh", "root", Kind::Cylinder,
           segment(Vec3(0, y, knee_z + 0.008), Vec3(0, y, hip_z - 0.012)),
           Vec3(0.030, 0.034, hip_z - 0.012 - knee_z - 0.008), kWhite);
    b.root(s + "knee", "root", Kind::Sphere, at(Vec3(0, y, knee_z)), Vec3(0.031, 0, 0), kDarkGrey);
    b.root(s + "shank", "root", Kind::Cylinder,
           segment(Vec3(0, y, ankle_z + 0.012), Vec3(0, y, knee_z - 0.008)),
           Vec3(0.024, 0.029, knee_z - 0.008 - ankle_z - 0.012), kWhite);
    b.root(s + "ankle", "root", Kind::Cylinder,
           at(Vec3(0, y, ankle_z), frame_from_z(Vec3::UnitY())), Vec3(0.021, 0.021, 0.046),
           kDarkGrey);
    const double foot_h = 0.046;  // its top meets the ankle cylinder
    b.root(s + "foot", "root", Kind::Box, at(Vec3(-0.028, y, sole_z + 0.5 * foot_h)),
           Vec3(0.135, 0.064, foot_h), kMidGrey);
  }
}

// ---- [SECTION] Torso and head ------------------------------------------------------------------
void add_torso_and_head(BodyBuilder& b) {
  // Waist: the torso pitch/roll/yaw mechanics around the yaw axis (x = -0.0055).
  b.root("waist", "torso_roll", Kind::Cylinder,
         segment(Vec3(-0.0055, 0, -0.03), Vec3(-0.0055, 0, 0.062)), Vec3(0.047, 0.047, 0.092),
         kDarkGrey);
  // Chest: the front cover (0.134 wide, its front face 7.8 cm ahead of the root axis,
  // carrying the torso skin from about z 0.06 to 0.22 like the real robot), and the
  // electronics box behind it.
  b.root("chest_cover", "chest", Kind::Box, at(Vec3(-0.028, 0, 0.142)), Vec3(0.100, 0.134, 0.165),
         kWhite, true);
  b.root("chest_yoke", "chest", Kind::Box, at(Vec3(-0.026, 0, 0.203)), Vec3(0.090, 0.160, 0.040),
         kLightGrey);
  b.root("chest_back", "chest", Kind::Box, at(Vec3(0.044, 0, 0.140)), Vec3(0.046, 0.118, 0.150),
         kDarkGrey);
  b.root("neck_base", "chest", Kind::Box, at(Vec3(-0.008, 0, 0.236)), Vec3(0.070, 0.075, 0.024),
         kDarkGrey);

  // Neck: pitch axis (root y) at z 0.2553, then a cylinder r 0.015 x 0.077 along the yaw axis.
  b.root("neck_pitch_axle", "neck_pitch", Kind::Cylinder,
         at(Vec3(-0.0055, 0, 0.2553), frame_from_z(Vec3::UnitY())), Vec3(0.017, 0.017, 0.050),
         kDarkGrey);
  b.root("neck", "neck_roll", Kind::Cylinder,
         segment(Vec3(-0.0055, 0, 0.2553), Vec3(-0.0055, 0, 0.3323)), Vec3(0.015, 0.015, 0.077),
         kMidGrey);

  // Head: a rounded white shell, a dark face plate (0.104 x 0.093) from which the
  // eyes (0.068 apart, centred on the eye frames) stand out.
  b.root("head_shell", "head", Kind::Ellipsoid, at(Vec3(0.000, 0, 0.362)),
         Vec3(0.062, 0.058, 0.062), kWhite);
  b.root("face_plate", "head", Kind::Ellipsoid, at(Vec3(-0.024, 0, 0.343)),
         Vec3(0.042, 0.054, 0.050), kFace);
  for (const Side side : {Side::Left, Side::Right}) {
    const std::string s(side_prefix(side));
    b.local(s + "eyeball", s + "eye", Kind::Sphere, Iso3::Identity(), Vec3(0.0125, 0, 0),
            kEyeWhite);
    b.local(s + "pupil", s + "eye", Kind::Ellipsoid, at(Vec3(0, 0, 0.0112)),
            Vec3(0.0060, 0.0060, 0.0025), kPupil);
  }
}

// ---- [SECTION] Arms and hands ------------------------------------------------------------------
void add_arms(BodyBuilder& b, const RobotModel& robot) {
  const std::vector<Iso3> arm = robot.chain(ChainId::LeftArm).frames(VecX::Zero(10));
  const Iso3& f2 = arm[2];  // its z is the shoulder pitch axis
  const Iso3& f3 = arm[3];  // origin: shoulder centre; z: shoulder roll axis
  const Vec3 pitch_axis = f2.linear().col(2);
  const Vec3 shoulder = f3.translation();
  const Vec3 elbow = arm[6].translation();

  // Shoulder: pitch and roll housings (r 0.031 and 0.03) and the joint ball.
  b.sides_root(
      "shoulder_pitch_housing", "shoulder_pitch", Kind::Cylinder,
      segment(f2.translation() + 0.050 * pitch_axis, f2.translation() + 0.118 * pitch_axis),
      Vec3(0.031, 0.031, 0.068), kDarkGrey);
  b.sides_root("shoulder_roll_housing", "shoulder_pitch", Kind::Cylinder, at(shoulder, f3.linear()),
               Vec3(0.030, 0.030, 0.066), kDarkGrey);
  b.sides_root("shoulder_ball", "shoulder_roll", Kind::Sphere, at(shoulder), Vec3(0.033, 0, 0),
               kMidGrey);

  // Upper arm (frame 5: origin on the elbow axis, 1.5 cm ahead of the arm axis).
  const Iso3 f5_inv = b.zero_pose("l_upper_arm").inverse();
  const Vec3 e5 = f5_inv * elbow, c5 = f5_inv * shoulder;
  const Vec3 up = (c5 - e5).normalized();
  b.sides_local("upper_arm_bone", "upper_arm", Kind::Cylinder, segment(e5, c5),
                Vec3(0.026, 0.026, (c5 - e5).norm()), kDarkGrey);
  b.sides_local("upper_arm_cover", "upper_arm", Kind::Cylinder,
                segment(e5 - 0.004 * up, e5 + 0.118 * up), Vec3(0.037, 0.040, 0.122), kWhite, true);
  b.sides_local("elbow_joint", "upper_arm", Kind::Cylinder, Iso3::Identity(),
                Vec3(0.024, 0.024, 0.072), kDarkGrey);

  // Forearm (frame 7: origin at the wrist, elbow at y = -0.1413). The cover's axis sits
  // 6 mm off the bone towards +z7, as the real V2 skin wraps it.
  const Iso3 f7_inv = b.zero_pose("l_forearm").inverse();
  const Vec3 e7 = f7_inv * elbow;
  const Vec3 to_wrist = -e7.normalized();
  const Vec3 offset(0, 0, 0.006);
  const Vec3 cover_a = e7 + 0.010 * to_wrist + offset, cover_b = -0.003 * to_wrist + offset;
  b.sides_local("forearm_cover", "forearm", Kind::Cylinder,
                at(0.5 * (cover_a + cover_b), frame_zx(to_wrist, Vec3::UnitX())),
                Vec3(0.042, 0.033, (cover_b - cover_a).norm()), kWhite, true);
  // Wrist: the pitch joint's housing, along the pitch axis (z7) at the wrist centre.
  b.sides_local("wrist", "forearm", Kind::Cylinder, Iso3::Identity(), Vec3(0.015, 0.015, 0.036),
                kDarkGrey);

  // Hand (frame 9, left: x from the wrist to the fingers, the palm is the plane z = 0
  // facing -z, the back of the hand towards +z; the wrist centre is at (-0.0625, 0, 0.026)).
  // Palm box 0.022 x 0.069 x 0.065 (thickness x length x width).
  b.sides_local("palm_cover", "hand", Kind::Box, at(Vec3(-0.028, 0, 0.011)),
                Vec3(0.069, 0.065, 0.022), kPalmGrey, true);
  b.sides_local("hand_back", "hand", Kind::Box, at(Vec3(-0.030, 0, 0.025)),
                Vec3(0.062, 0.060, 0.008), kLightGrey);
  // Fingers r 0.0065, 16 mm apart, from the palm's distal edge; the last 2 cm is the
  // fingertip (skin cover). Index next to the thumb (-y).
  const double finger_len[4] = {0.080, 0.084, 0.080, 0.073};
  const double finger_y[4] = {-0.024, -0.008, 0.008, 0.024};
  const double r = 0.0065, tip_r = 0.0068, tip_len = 0.020, base_x = 0.0065, axis_z = 0.011;
  for (int i = 0; i < 4; ++i) {
    const std::string f(kFingerNames[static_cast<std::size_t>(i)]);
    const Vec3 root(base_x, finger_y[i], axis_z), dir = Vec3::UnitX();
    const double len = finger_len[i];
    b.sides_capsule(f, "hand", root + r * dir, root + (len - tip_len - r) * dir, r, kMidGrey);
    b.sides_capsule(f + "_tip", "hand", root + (len - tip_len + tip_r) * dir,
                    root + (len - tip_r) * dir, tip_r, kWhite, true);
  }
  // Thumb (0.064): from the palm's side near the wrist, opposed to the fingers in
  // front of the palm.
  const Vec3 thumb_root(-0.036, -0.031, 0.008);
  const Vec3 thumb_dir = Vec3(0.62, 0.12, -0.77).normalized();
  const double thumb_len = 0.064;
  b.sides_local("thumb_base", "hand", Kind::Sphere, at(thumb_root), Vec3(0.0105, 0, 0), kDarkGrey);
  b.sides_capsule("thumb", "hand", thumb_root + r * thumb_dir,
                  thumb_root + (thumb_len - tip_len - r) * thumb_dir, r, kMidGrey);
  b.sides_capsule("thumb_tip", "hand", thumb_root + (thumb_len - tip_len + tip_r) * thumb_dir,
                  thumb_root + (thumb_len - tip_r) * thumb_dir, tip_r, kWhite, true);
}

}  // namespace

std::vector<BodyShape> make_icub_v2_body(const RobotModel& robot) {
  BodyBuilder b(robot);
  add_legs(b, robot.root_height());
  add_torso_and_head(b);
  add_arms(b, robot);
  return b.take();
}

}  // namespace periskin
