#include "robot/robot_model.h"

#include <array>
#include <cmath>
#include <string>

#include "core/error.h"
#include "robot/icub_body.h"

namespace periskin {
namespace {

// Base transform H0 of every iKin chain below version 3.0 (icub.md).
Iso3 ikin_base() {
  Iso3 h = Iso3::Identity();
  h.linear() << 0, -1, 0,  //
      0, 0, -1,            //
      1, 0, 0;
  return h;
}

DhLink dh(double a, double d, double alpha_deg, double offset_deg) {
  return DhLink{a, d, deg2rad(alpha_deg), deg2rad(offset_deg)};
}

// Torso pitch and roll: the first two links of every chain.
void push_lower_torso(std::vector<DhLink>& links) {
  links.push_back(dh(0.032, 0, 90, 0));
  links.push_back(dh(0, -0.0055, 90, -90));
}

DhChain torso_chain() {
  std::vector<DhLink> l;
  push_lower_torso(l);
  l.push_back(dh(0.00231, -0.1933, -90, -90));
  return DhChain(ikin_base(), std::move(l));
}

DhChain arm_chain(Side side) {
  std::vector<DhLink> l;
  push_lower_torso(l);
  if (side == Side::Left) {
    l.push_back(dh(0.0233647, -0.1433, -90, 105));
    l.push_back(dh(0, 0.10774, -90, 90));
    l.push_back(dh(0, 0, 90, -90));
    l.push_back(dh(0.015, 0.15228, -90, 75));
    l.push_back(dh(-0.015, 0, 90, 0));
    l.push_back(dh(0, 0.1413, 90, -90));
    l.push_back(dh(0, 0, 90, 90));
    l.push_back(dh(0.0625, -0.02598, 0, 0));
  } else {
    l.push_back(dh(-0.0233647, -0.1433, 90, -105));
    l.push_back(dh(0, -0.10774, 90, -90));
    l.push_back(dh(0, 0, -90, -90));
    l.push_back(dh(-0.015, -0.15228, -90, -105));
    l.push_back(dh(0.015, 0, 90, 0));
    l.push_back(dh(0, -0.1413, 90, -90));
    l.push_back(dh(0, 0, 90, 90));
    l.push_back(dh(0.0625, 0.02598, 0, 180));
  }
  return DhChain(ikin_base(), std::move(l));
}

DhChain eye_chain(Side side) {
  std::vector<DhLink> l;
  push_lower_torso(l);
  l.push_back(dh(0, -0.2233, -90, -90));                            // torso yaw, with the head's d
  l.push_back(dh(0.0095, 0, 90, 90));                               // neck pitch
  l.push_back(dh(0, 0, -90, -90));                                  // neck roll
  l.push_back(dh(-0.0509, 0.08205, -90, 90));                       // neck yaw
  l.push_back(dh(0, side == Side::Left ? -0.034 : 0.034, -90, 0));  // eye tilt
  l.push_back(dh(0, 0, 90, -90));                                   // eye pan
  return DhChain(ikin_base(), std::move(l));
}

JointInfo joint(std::string name, double min_deg, double max_deg, double vmax_deg) {
  return JointInfo{std::move(name), deg2rad(min_deg), deg2rad(max_deg), deg2rad(vmax_deg)};
}

constexpr double kTorsoSpeed = 50, kArmSpeed = 100, kNeckSpeed = 100, kEyeSpeed = 200;

void push_arm_joints(std::vector<JointInfo>& j, const std::string& s) {
  j.push_back(joint(s + "_shoulder_pitch", -95.5, 5, kArmSpeed));
  j.push_back(joint(s + "_shoulder_roll", 0, 160.8, kArmSpeed));
  j.push_back(joint(s + "_shoulder_yaw", -37, 100, kArmSpeed));
  j.push_back(joint(s + "_elbow", 5.5, 106, kArmSpeed));
  j.push_back(joint(s + "_wrist_prosup", -50, 50, kArmSpeed));
  j.push_back(joint(s + "_wrist_pitch", -65, 10, kArmSpeed));
  j.push_back(joint(s + "_wrist_yaw", -25, 25, kArmSpeed));
}

// Arm joints in port order (shoulder pitch, roll, yaw, elbow, prosup, wrist pitch, yaw), deg.
using ArmDeg = std::array<double, 7>;

void set_arm(JointVector& q, Side side, const ArmDeg& deg) {
  const int first = side == Side::Left ? kLeftShoulderPitch : kRightShoulderPitch;
  for (int i = 0; i < 7; ++i) q[first + i] = deg2rad(deg[static_cast<std::size_t>(i)]);
}

}  // namespace

RobotModel RobotModel::icub_v2() {
  RobotModel m;

  // ---- joints (flat vector order of the Joint enum)
  auto& j = m.joints_;
  j.push_back(joint("torso_pitch", -22, 84, kTorsoSpeed));
  j.push_back(joint("torso_roll", -39, 39, kTorsoSpeed));
  j.push_back(joint("torso_yaw", -59, 59, kTorsoSpeed));
  push_arm_joints(j, "l");
  push_arm_joints(j, "r");
  j.push_back(joint("neck_pitch", -40, 30, kNeckSpeed));
  j.push_back(joint("neck_roll", -70, 60, kNeckSpeed));
  j.push_back(joint("neck_yaw", -55, 55, kNeckSpeed));
  j.push_back(joint("eyes_tilt", -35, 15, kEyeSpeed));
  j.push_back(joint("eyes_version", -50, 50, kEyeSpeed));
  j.push_back(joint("eyes_vergence", 0, 90, kEyeSpeed));

  // ---- chains, in ChainId order, and the joint driving each of their links
  m.chains_ = {torso_chain(), arm_chain(Side::Left), arm_chain(Side::Right), eye_chain(Side::Left),
               eye_chain(Side::Right)};
  const std::vector<int> torso = {kTorsoPitch, kTorsoRoll, kTorsoYaw};
  auto arm = [&](int first) {
    std::vector<int> v = torso;
    for (int i = 0; i < 7; ++i) v.push_back(first + i);
    return v;
  };
  std::vector<int> eye = torso;
  for (int k : {kNeckPitch, kNeckRoll, kNeckYaw, kEyesTilt, kEyesVersion}) eye.push_back(k);
  m.chain_joints_ = {torso, arm(kLeftShoulderPitch), arm(kRightShoulderPitch), eye, eye};

  // ---- named link frames
  auto link = [&](std::string name, ChainId c, int frame) {
    m.links_.push_back(LinkInfo{std::move(name), c, frame});
  };
  link("root", ChainId::Torso, -1);
  link("torso_pitch", ChainId::Torso, 0);
  link("torso_roll", ChainId::Torso, 1);
  link("chest", ChainId::Torso, 2);
  link("neck_pitch", ChainId::LeftEye, 3);
  link("neck_roll", ChainId::LeftEye, 4);
  link("head", ChainId::LeftEye, 5);
  link("l_eye", ChainId::LeftEye, 7);
  link("r_eye", ChainId::RightEye, 7);
  for (const auto& [s, c] : {std::pair{"l", ChainId::LeftArm}, std::pair{"r", ChainId::RightArm}}) {
    const std::string p = s;
    link(p + "_shoulder_pitch", c, 3);
    link(p + "_shoulder_roll", c, 4);
    link(p + "_upper_arm", c, 5);
    link(p + "_elbow", c, 6);
    link(p + "_forearm", c, 7);
    link(p + "_wrist_pitch", c, 8);
    link(p + "_hand", c, 9);
  }

  // ---- postures
  JointVector home = JointVector::Zero();
  set_arm(home, Side::Left, {-30, 30, 0, 45, 0, 0, 0});
  set_arm(home, Side::Right, {-30, 30, 0, 45, 0, 0, 0});
  m.postures_["home"] = home;
  m.postures_["zero"] = m.clamp(JointVector::Zero());

  JointVector forward = JointVector::Zero();  // both arms reaching ahead, palms facing each other
  set_arm(forward, Side::Left, {-75, 20, 10, 30, 0, 0, 0});
  set_arm(forward, Side::Right, {-75, 20, 10, 30, 0, 0, 0});
  m.postures_["arms_forward"] = forward;

  JointVector up = JointVector::Zero();  // upper arms sideways, forearms up, palms forward
  set_arm(up, Side::Left, {-40, 80, -30, 100, 20, 0, 0});
  set_arm(up, Side::Right, {-40, 80, -30, 100, 20, 0, 0});
  m.postures_["hands_up"] = up;

  JointVector look = home;  // the left hand held up in front, head and eyes on it
  set_arm(look, Side::Left, {-50, 25, 20, 70, -30, 0, 0});
  look[kNeckPitch] = deg2rad(-25);
  look[kNeckYaw] = deg2rad(12);
  look[kEyesTilt] = deg2rad(-8);
  look[kEyesVergence] = deg2rad(12);
  m.postures_["look_at_hand"] = look;

  // Legs (v2): hip 0.1199 below the root, thigh 0.2345, shank 0.2005, ankle to sole 0.068.
  m.root_height_ = 0.1199 + 0.2345 + 0.2005 + 0.068;

  m.shapes_ = make_icub_v2_body(m);
  return m;
}

std::optional<int> RobotModel::joint_index(std::string_view name) const {
  for (std::size_t i = 0; i < joints_.size(); ++i)
    if (joints_[i].name == name) return static_cast<int>(i);
  return std::nullopt;
}

JointVector RobotModel::clamp(const JointVector& q) const {
  JointVector out;
  for (int i = 0; i < kNumJoints; ++i) {
    const JointInfo& info = joints_[static_cast<std::size_t>(i)];
    if (!std::isfinite(q[i]))
      throw Error("joint angle is not a finite number", SourceLocation({}, 0, 0, info.name));
    out[i] = std::min(std::max(q[i], info.min), info.max);
  }
  return out;
}

bool RobotModel::within_limits(const JointVector& q, double tolerance) const {
  for (int i = 0; i < kNumJoints; ++i) {
    const JointInfo& info = joints_[static_cast<std::size_t>(i)];
    if (!(q[i] >= info.min - tolerance && q[i] <= info.max + tolerance)) return false;
  }
  return true;
}

const DhChain& RobotModel::chain(ChainId id) const {
  return chains_[static_cast<std::size_t>(id)];
}

const std::vector<int>& RobotModel::chain_joints(ChainId id) const {
  return chain_joints_[static_cast<std::size_t>(id)];
}

VecX RobotModel::chain_angles(ChainId id, const JointVector& q) const {
  const std::vector<int>& map = chain_joints(id);
  VecX a(static_cast<Eigen::Index>(map.size()));
  for (std::size_t i = 0; i < map.size(); ++i) a[static_cast<Eigen::Index>(i)] = q[map[i]];
  if (id == ChainId::LeftEye) a[7] = q[kEyesVersion] + 0.5 * q[kEyesVergence];
  if (id == ChainId::RightEye) a[7] = q[kEyesVersion] - 0.5 * q[kEyesVergence];
  return a;
}

std::optional<int> RobotModel::link_index(std::string_view name) const {
  for (std::size_t i = 0; i < links_.size(); ++i)
    if (links_[i].name == name) return static_cast<int>(i);
  return std::nullopt;
}

std::vector<Iso3> RobotModel::link_poses(const JointVector& q) const {
  std::vector<Iso3> out(links_.size());
  link_poses(q, out.data());
  return out;
}

void RobotModel::link_poses(const JointVector& q, Iso3* out) const {
  // Every chain's frames on the stack; chains are short (<= 10 links).
  std::array<std::array<Iso3, DhChain::kMaxLinks>, kNumChains> frames;
  for (int c = 0; c < kNumChains; ++c) {
    const auto id = static_cast<ChainId>(c);
    const DhChain& ch = chain(id);
    const std::vector<int>& map = chain_joints(id);
    std::array<double, DhChain::kMaxLinks> angles{};
    for (std::size_t i = 0; i < map.size(); ++i) angles[i] = q[map[i]];
    if (id == ChainId::LeftEye) angles[7] = q[kEyesVersion] + 0.5 * q[kEyesVergence];
    if (id == ChainId::RightEye) angles[7] = q[kEyesVersion] - 0.5 * q[kEyesVergence];
    ch.frames(angles.data(), frames[static_cast<std::size_t>(c)].data());
  }
  for (std::size_t i = 0; i < links_.size(); ++i) {
    const LinkInfo& l = links_[i];
    out[i] = l.frame < 0
                 ? Iso3::Identity()
                 : frames[static_cast<std::size_t>(l.chain)][static_cast<std::size_t>(l.frame)];
  }
}

std::optional<int> RobotModel::shape_index(std::string_view name) const {
  for (std::size_t i = 0; i < shapes_.size(); ++i)
    if (shapes_[i].name == name) return static_cast<int>(i);
  return std::nullopt;
}

const JointVector& RobotModel::posture(const std::string& name) const {
  const auto it = postures_.find(name);
  if (it == postures_.end()) {
    std::string known;
    for (const auto& [n, q] : postures_) known += (known.empty() ? "" : ", ") + n;
    throw Error("unknown posture '" + name + "' (known: " + known + ")");
  }
  return it->second;
}

}  // namespace periskin
