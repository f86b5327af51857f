// The real iCub's YARP ports: their names, the layout of what they carry, and the conversion to
// and from Periskin's model (joint vector, skin parts, perceived objects, activations).
//
// [SECTION] Names          /<robot>/<part>/state:o, /<robot>/skin/<part>_comp
// [SECTION] Joints         port order and degrees -> the flat joint vector (rad)
// [SECTION] Skin           *_comp vectors (0..255 per slot) -> pressure per taxel
// [SECTION] Skin events    skinManager's /skinManager/skin_events:o contact lists
// [SECTION] Visual events  visuoTactileWrapper's events, or a plain "x y z" point
// [SECTION] Outputs        /periskin/pps_events_aggreg:o (visuoTactileRF's format) and
//                          per-part activation vectors in skinGui's layout
//
// Layouts (../shared/reference/icub.md, pps-algorithm.md):
//   torso state:o     3 values: yaw roll pitch (degrees; the reverse of the chain)
//   arm state:o       16: shoulder pitch roll yaw, elbow, wrist prosup pitch yaw, 9 hand joints
//   head state:o      6: neck pitch roll yaw, eyes tilt version vergence
//   skin *_comp       hand 192, forearm 384, upper arm ("<side>_arm") 768, torso 768 slots
//   skin_events:o     ((id bodyPart linkNum skinPart) (CoP) (F) (M) (geoCenter) (normal) (taxels...) pressure) ...
//   visual events     (px py pz vx vy vz radius "source" threat) ... in the root frame, m, m/s
//   pps_events_aggreg (skinPart cx cy cz nx ny nz cx cy cz nx ny nz magnitude "name") ... link then root frame
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/math.h"
#include "net/bottle.h"
#include "robot/robot_model.h"
#include "skin/skin_model.h"

namespace periskin {

// ---- [SECTION] Names -----------------------------------------------------------------------

enum class JointPart { Torso, LeftArm, RightArm, Head };
inline constexpr JointPart kJointParts[] = {JointPart::Torso, JointPart::LeftArm, JointPart::RightArm, JointPart::Head};

std::string_view joint_part_name(JointPart p);        // "torso", "left_arm", "right_arm", "head"
std::string_view skin_port_part_name(SkinPartId id);  // "left_hand", "left_forearm", "left_arm", ..., "torso"
// "/icub/torso/state:o"; `robot` is the prefix without slashes ("icub", "icubSim").
std::string joint_state_port(std::string_view robot, JointPart p);
// "/icub/skin/left_forearm_comp".
std::string skin_port(std::string_view robot, SkinPartId id);

// ---- [SECTION] Joints ----------------------------------------------------------------------

// The flat joint (robot/robot_model.h) behind each value of the port, -1 for the ones Periskin
// does not model (the hand's nine).
const std::vector<int>& joint_port_layout(JointPart p);
// How many values a frame must have at least (the modelled ones): 3, 7, 7, 6.
std::size_t joint_port_min_values(JointPart p);

// Writes a frame (degrees, port order) into `q` (rad). Throws Error naming `source`, the value's
// index (as column) and the joint on a short frame or a value that is not finite. Values beyond
// the joint limits are kept (what the encoders say is what the robot is).
void apply_joint_state(JointPart p, std::span<const double> degrees, JointVector& q, const std::string& source);
// The frame the robot would send for `q` (degrees, port order; unmodelled joints 0).
std::vector<double> joint_state_frame(JointPart p, const JointVector& q);

// ---- [SECTION] Skin ------------------------------------------------------------------------

// The pressure (0..255, 0 = none) of each taxel of `part` (in part.taxels order) from a *_comp
// frame. Throws Error naming `source` when the frame is shorter than the part's slots or holds
// a value that is not finite.
std::vector<double> taxel_pressures(const SkinPart& part, std::span<const double> slots, const std::string& source);

// ---- [SECTION] Skin events -----------------------------------------------------------------

struct SkinEventContact {
  int id = 0;
  int body_part = 0;
  int link = 0;
  SkinPartId skin_part = SkinPartId::LeftForearm;
  Vec3 cop = Vec3::Zero();
  Vec3 force = Vec3::Zero();
  Vec3 moment = Vec3::Zero();
  Vec3 geo_center = Vec3::Zero();
  Vec3 normal = Vec3::Zero();
  std::vector<int> taxels;  // slots of the touched taxels
  double pressure = 0;
};

// Throws Error naming `source`, the contact's index (as column) and the field when a contact is
// malformed; at most 64 contacts and 1024 taxels per contact are read (more is an error).
std::vector<SkinEventContact> parse_skin_events(const net::Bottle& b, const std::string& source);

// ---- [SECTION] Visual events ---------------------------------------------------------------

struct VisualEvent {
  Vec3 position = Vec3::Zero();  // root frame, m
  Vec3 velocity = Vec3::Zero();  // m/s
  double radius = -1;            // m; -1 when unknown
  std::string source;            // "optFlow", "pf3dTracker", "point", ...
  double threat = 0;
};

// visuoTactileWrapper's Bottle of (px py pz vx vy vz radius "source" threat) lists, or a plain
// point "x y z" (velocity 0, radius unknown, source "point"). At most 64 events. Throws Error
// naming `source` and the event on anything else.
std::vector<VisualEvent> parse_visual_events(const net::Bottle& b, const std::string& source);

// ---- [SECTION] Outputs ---------------------------------------------------------------------

struct PartActivationEvent {
  SkinPartId part = SkinPartId::LeftForearm;
  Vec3 link_point = Vec3::Zero();   // where the activation is, in the part's link frame
  Vec3 link_normal = Vec3::UnitZ();
  Vec3 root_point = Vec3::Zero();   // the same in the root frame
  Vec3 root_normal = Vec3::UnitZ();
  double magnitude = 0;             // the part's largest activation
};

// One list per part, as visuoTactileRF's pps_events_aggreg:o.
net::Bottle pps_events_aggreg(const std::vector<PartActivationEvent>& events);

// A part's activations (per taxel, part.taxels order, 0..1) as a skinGui frame: num_slots values,
// 255 x activation on the taxels' slots, 0 on absent and thermal slots.
std::vector<double> skin_gui_frame(const SkinPart& part, std::span<const double> activations);

}  // namespace periskin
