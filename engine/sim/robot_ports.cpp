// The iCub's YARP ports, to and from Periskin's model.
#include "sim/robot_ports.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace periskin {

namespace {
constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
constexpr std::size_t kMaxContacts = 64;
constexpr std::size_t kMaxContactTaxels = 1024;
constexpr std::size_t kMaxVisualEvents = 64;

[[noreturn]] void fail(const std::string& source, int column, const std::string& field, const std::string& what) {
  throw Error(what, SourceLocation(source, 0, column, field));
}
}  // namespace

// ---- [SECTION] Names -----------------------------------------------------------------------

std::string_view joint_part_name(JointPart p) {
  switch (p) {
    case JointPart::Torso: return "torso";
    case JointPart::LeftArm: return "left_arm";
    case JointPart::RightArm: return "right_arm";
    case JointPart::Head: return "head";
  }
  return "?";
}

std::string_view skin_port_part_name(SkinPartId id) {
  switch (id) {
    case SkinPartId::LeftHand: return "left_hand";
    case SkinPartId::LeftForearm: return "left_forearm";
    case SkinPartId::LeftUpperArm: return "left_arm";
    case SkinPartId::RightHand: return "right_hand";
    case SkinPartId::RightForearm: return "right_forearm";
    case SkinPartId::RightUpperArm: return "right_arm";
    case SkinPartId::Torso: return "torso";
  }
  return "?";
}

std::string joint_state_port(std::string_view robot, JointPart p) {
  return "/" + std::string(robot) + "/" + std::string(joint_part_name(p)) + "/state:o";
}

std::string skin_port(std::string_view robot, SkinPartId id) {
  return "/" + std::string(robot) + "/skin/" + std::string(skin_port_part_name(id)) + "_comp";
}

// ---- [SECTION] Joints ----------------------------------------------------------------------

const std::vector<int>& joint_port_layout(JointPart p) {
  static const std::vector<int> torso = {kTorsoYaw, kTorsoRoll, kTorsoPitch};
  static const std::vector<int> left = {kLeftShoulderPitch, kLeftShoulderRoll, kLeftShoulderYaw, kLeftElbow,
                                        kLeftWristProsup,   kLeftWristPitch,   kLeftWristYaw,    -1,
                                        -1, -1, -1, -1, -1, -1, -1, -1};
  static const std::vector<int> right = {kRightShoulderPitch, kRightShoulderRoll, kRightShoulderYaw, kRightElbow,
                                         kRightWristProsup,   kRightWristPitch,   kRightWristYaw,    -1,
                                         -1, -1, -1, -1, -1, -1, -1, -1};
  static const std::vector<int> head = {kNeckPitch, kNeckRoll, kNeckYaw, kEyesTilt, kEyesVersion, kEyesVergence};
  switch (p) {
    case JointPart::Torso: return torso;
    case JointPart::LeftArm: return left;
    case JointPart::RightArm: return right;
    case JointPart::Head: return head;
  }
  return torso;
}

std::size_t joint_port_min_values(JointPart p) {
  const auto& l = joint_port_layout(p);
  std::size_t n = 0;
  for (std::size_t i = 0; i < l.size(); ++i) {
    if (l[i] >= 0) n = i + 1;
  }
  return n;
}

void apply_joint_state(JointPart p, std::span<const double> degrees, JointVector& q, const std::string& source) {
  const auto& layout = joint_port_layout(p);
  const std::size_t need = joint_port_min_values(p);
  const std::string field = std::string(joint_part_name(p)) + " joints";
  if (degrees.size() < need) {
    fail(source, 0, field,
         std::to_string(degrees.size()) + " values, " + std::to_string(need) + " or more expected");
  }
  for (std::size_t i = 0; i < layout.size() && i < degrees.size(); ++i) {
    if (layout[i] < 0) continue;
    if (!std::isfinite(degrees[i])) {
      fail(source, static_cast<int>(i) + 1, field, "value " + std::to_string(i) + " is not a number");
    }
  }
  for (std::size_t i = 0; i < layout.size() && i < degrees.size(); ++i) {
    if (layout[i] >= 0) q[layout[i]] = degrees[i] * kDegToRad;
  }
}

std::vector<double> joint_state_frame(JointPart p, const JointVector& q) {
  const auto& layout = joint_port_layout(p);
  std::vector<double> out(layout.size(), 0.0);
  for (std::size_t i = 0; i < layout.size(); ++i) {
    if (layout[i] >= 0) out[i] = q[layout[i]] / kDegToRad;
  }
  return out;
}

// ---- [SECTION] Skin ------------------------------------------------------------------------

std::vector<double> taxel_pressures(const SkinPart& part, std::span<const double> slots, const std::string& source) {
  if (slots.size() < static_cast<std::size_t>(part.num_slots)) {
    fail(source, 0, part.name + " skin",
         std::to_string(slots.size()) + " values, " + std::to_string(part.num_slots) + " slots expected");
  }
  std::vector<double> out;
  out.reserve(part.taxels.size());
  for (const Taxel& t : part.taxels) {
    const double v = slots[static_cast<std::size_t>(t.slot)];
    if (!std::isfinite(v)) fail(source, t.slot + 1, part.name + " skin", "slot " + std::to_string(t.slot) + " is not a number");
    out.push_back(v);
  }
  return out;
}

// ---- [SECTION] Skin events -----------------------------------------------------------------

namespace {

Vec3 vec3_of(const net::Value& v, const std::string& source, int column, const char* field) {
  if (!v.is_list() || v.items.size() != 3 || !v.items[0].is_number() || !v.items[1].is_number() ||
      !v.items[2].is_number()) {
    fail(source, column, field, "expected a list of 3 numbers, got " + net::to_text(v));
  }
  const Vec3 out(v.items[0].as_double(), v.items[1].as_double(), v.items[2].as_double());
  if (!out.allFinite()) fail(source, column, field, "not finite: " + net::to_text(v));
  return out;
}

}  // namespace

std::vector<SkinEventContact> parse_skin_events(const net::Bottle& b, const std::string& source) {
  if (b.size() > kMaxContacts) fail(source, 0, "contacts", "more than " + std::to_string(kMaxContacts) + " contacts");
  std::vector<SkinEventContact> out;
  for (std::size_t k = 0; k < b.size(); ++k) {
    const int col = static_cast<int>(k) + 1;
    const net::Value& c = b[k];
    if (!c.is_list() || c.items.size() < 8) fail(source, col, "contact", "expected ((ids) (CoP) (F) (M) (geoCenter) (normal) (taxels) pressure)");
    const auto& ids = c.items[0];
    if (!ids.is_list() || ids.items.size() < 4) fail(source, col, "contact ids", "expected (id bodyPart linkNum skinPart)");
    for (const auto& v : ids.items) {
      if (!v.is_integer()) fail(source, col, "contact ids", "not an integer: " + net::to_text(v));
    }
    SkinEventContact s;
    s.id = static_cast<int>(ids.items[0].integer);
    s.body_part = static_cast<int>(ids.items[1].integer);
    s.link = static_cast<int>(ids.items[2].integer);
    const auto part = ids.items[3].integer;
    if (part < 1 || part > 7) fail(source, col, "skinPart", "skin part " + std::to_string(part) + " is not 1..7");
    s.skin_part = static_cast<SkinPartId>(part);
    s.cop = vec3_of(c.items[1], source, col, "CoP");
    s.force = vec3_of(c.items[2], source, col, "F");
    s.moment = vec3_of(c.items[3], source, col, "M");
    s.geo_center = vec3_of(c.items[4], source, col, "geoCenter");
    s.normal = vec3_of(c.items[5], source, col, "normal");
    const auto& taxels = c.items[6];
    if (!taxels.is_list() || taxels.items.size() > kMaxContactTaxels) fail(source, col, "taxels", "expected a list of taxel ids");
    for (const auto& t : taxels.items) {
      if (!t.is_integer() || t.integer < 0 || t.integer > 100000) fail(source, col, "taxels", "bad taxel id " + net::to_text(t));
      s.taxels.push_back(static_cast<int>(t.integer));
    }
    if (!c.items[7].is_number()) fail(source, col, "pressure", "not a number: " + net::to_text(c.items[7]));
    s.pressure = c.items[7].as_double();
    out.push_back(std::move(s));
  }
  return out;
}

// ---- [SECTION] Visual events ---------------------------------------------------------------

std::vector<VisualEvent> parse_visual_events(const net::Bottle& b, const std::string& source) {
  std::vector<VisualEvent> out;
  auto number = [&](const net::Value& v, int col, const char* field) {
    if (!v.is_number() || !std::isfinite(v.as_double())) fail(source, col, field, "not a number: " + net::to_text(v));
    return v.as_double();
  };
  if (b.size() == 3 && b[0].is_number() && b[1].is_number() && b[2].is_number()) {
    VisualEvent e;
    e.position = Vec3(number(b[0], 1, "x"), number(b[1], 2, "y"), number(b[2], 3, "z"));
    e.source = "point";
    out.push_back(e);
    return out;
  }
  if (b.size() > kMaxVisualEvents) fail(source, 0, "events", "more than " + std::to_string(kMaxVisualEvents) + " events");
  for (std::size_t k = 0; k < b.size(); ++k) {
    const int col = static_cast<int>(k) + 1;
    const auto& ev = b[k];
    if (!ev.is_list() || ev.items.size() < 7) {
      fail(source, col, "event", "expected (px py pz vx vy vz radius \"source\" threat) or a point x y z");
    }
    VisualEvent e;
    e.position = Vec3(number(ev.items[0], col, "px"), number(ev.items[1], col, "py"), number(ev.items[2], col, "pz"));
    e.velocity = Vec3(number(ev.items[3], col, "vx"), number(ev.items[4], col, "vy"), number(ev.items[5], col, "vz"));
    e.radius = number(ev.items[6], col, "radius");
    if (ev.items.size() > 7) e.source = ev.items[7].is_string() ? ev.items[7].bytes : net::to_text(ev.items[7]);
    if (ev.items.size() > 8) e.threat = number(ev.items[8], col, "threat");
    out.push_back(std::move(e));
  }
  return out;
}

// ---- [SECTION] Outputs ---------------------------------------------------------------------

net::Bottle pps_events_aggreg(const std::vector<PartActivationEvent>& events) {
  net::Bottle out;
  for (const auto& e : events) {
    net::Bottle l{net::Value::int32(static_cast<int>(e.part))};
    for (const Vec3* v : {&e.link_point, &e.link_normal, &e.root_point, &e.root_normal}) {
      for (int i = 0; i < 3; ++i) l.push_back(net::Value::float64((*v)[i]));
    }
    l.push_back(net::Value::float64(e.magnitude));
    l.push_back(net::Value::string(skin_part_name(e.part)));
    out.push_back(net::Value::list(std::move(l)));
  }
  return out;
}

std::vector<double> skin_gui_frame(const SkinPart& part, std::span<const double> activations) {
  std::vector<double> out(static_cast<std::size_t>(part.num_slots), 0.0);
  for (std::size_t i = 0; i < part.taxels.size() && i < activations.size(); ++i) {
    const double a = std::isfinite(activations[i]) ? std::clamp(activations[i], 0.0, 1.0) : 0.0;
    out[static_cast<std::size_t>(part.taxels[i].slot)] = 255.0 * a;
  }
  return out;
}

}  // namespace periskin
