// [SECTION] Assembly        a part under construction, mirroring to the right side
// [SECTION] Surfaces        tapered-cylinder covers and box faces
// [SECTION] Arms            forearm (V2-like) and upper arm
// [SECTION] Torso
// [SECTION] Hands           palm (slots 96-143) and fingertips (slots 0-59)
#include "skin/procedural_skin.h"

#include <cmath>
#include <string>

#include "core/error.h"
#include "robot/icub_body.h"
#include "skin/triangle_module.h"

namespace periskin {
namespace {

// ---- [SECTION] Assembly ------------------------------------------------------------------------
class PartAssembler {
 public:
  explicit PartAssembler(SkinPartId id) {
    part_.id = id;
    part_.name = skin_part_name(id);
    part_.link = skin_part_link(id);
    part_.num_slots = skin_part_slots(id);
    part_.taxel2repr.assign(static_cast<std::size_t>(part_.num_slots), -1);
  }

  void add(int slot, const Vec3& position, const Vec3& normal, int representative) {
    part_.taxels.push_back(Taxel{slot, position, normal.normalized(), representative});
    part_.taxel2repr[static_cast<std::size_t>(slot)] = representative;
  }

  SkinPart finish() {
    part_.source = "procedural";
    part_.reindex();
    return std::move(part_);
  }

 private:
  SkinPart part_;
};

const BodyShape& cover(const RobotModel& robot, const std::string& name) {
  const auto i = robot.shape_index(name);
  if (!i) throw Error("procedural skin: the robot has no skin cover '" + name + "'");
  const BodyShape& s = robot.shapes()[static_cast<std::size_t>(*i)];
  if (!s.skin_cover) throw Error("procedural skin: shape '" + name + "' is not a skin cover");
  return s;
}

Iso3 zero_pose(const RobotModel& robot, std::string_view link) {
  const auto i = robot.link_index(link);
  if (!i) throw Error("procedural skin: unknown link '" + std::string(link) + "'");
  return robot.link_poses(JointVector::Zero())[static_cast<std::size_t>(*i)];
}

// The mirror image of a left part on the right side (same slots): through the root
// frame at the zero pose, where the right arm is the mirror of the left.
SkinPart mirror_to_right(const RobotModel& robot, const SkinPart& left, SkinPartId right) {
  const Iso3 from = zero_pose(robot, left.link);
  const Iso3 to_inv = zero_pose(robot, skin_part_link(right)).inverse();
  SkinPart r = left;
  r.id = right;
  r.name = skin_part_name(right);
  r.link = skin_part_link(right);
  for (Taxel& t : r.taxels) {
    t.position = to_inv * mirror_sagittal(Vec3(from * t.position));
    t.normal = (to_inv.linear() * mirror_sagittal(Vec3(from.linear() * t.normal))).normalized();
  }
  r.reindex();
  return r;
}

// ---- [SECTION] Surfaces ------------------------------------------------------------------------
// The outer surface of a (tapered) cylinder cover: local z is its axis, radius
// size.x at -z/2 and size.y at +z/2. Arc length u runs along +phi, v along +z, so
// u x v is the outward normal.
class CoverSurface {
 public:
  explicit CoverSurface(const BodyShape& s)
      : pose_(s.local), r_minus_(s.size.x()), r_plus_(s.size.y()), length_(s.size.z()) {}

  double radius(double z) const { return r_minus_ + (r_plus_ - r_minus_) * (z / length_ + 0.5); }
  // Angle about the axis of a direction given in the link frame.
  double angle_of(const Vec3& link_direction) const {
    const Vec3 d = pose_.linear().transpose() * link_direction;
    return std::atan2(d.y(), d.x());
  }
  // Axial (local z) coordinate of a point given in the link frame.
  double axial_of(const Vec3& link_point) const { return (pose_.inverse() * link_point).z(); }

  // The point (phi, z) of the surface that the plane point `uv` lands on when the
  // plane is rolled onto the cover with its origin at (phi0, z0) and v along the
  // generator: exact for a cone (it is developable), so distances in the module
  // plane are kept on the surface.
  void unroll(double phi0, double z0, const Vec2& uv, double& phi, double& z) const {
    const double slope = (r_plus_ - r_minus_) / length_;
    if (std::abs(slope) < 1e-9) {
      z = z0 + uv.y();
      phi = phi0 + uv.x() / radius(z);
      return;
    }
    const double slant = std::sqrt(1 + slope * slope);  // slant length per unit of z
    const double sin_half_angle = std::abs(slope) / slant;
    const double s0 = radius(z0) / sin_half_angle;  // the origin's distance from the apex
    const double away = slope > 0 ? 1.0 : -1.0;     // +v leads away from the apex?
    const double along = s0 + away * uv.y(), across = uv.x();
    phi = phi0 + std::atan2(across, along) / sin_half_angle;
    z = z0 + away * (std::hypot(along, across) - s0) / slant;
  }

  // Taxels of the placed modules: the patch's u = 0 at angle phi0, row 0 at axial z0.
  void lay(PartAssembler& out, double phi0, double z0, const std::vector<ModulePlacement>& placed,
           const std::vector<int>& triangles) const {
    if (placed.size() != triangles.size())
      throw Error("procedural skin: module count differs from the triangle list");
    const double slope = (r_plus_ - r_minus_) / length_;
    for (std::size_t m = 0; m < placed.size(); ++m) {
      const int tri = triangles[m];
      for (const ModuleTaxel& mt : triangle_module_layout(placed[m].corner_angle)) {
        double phi = 0, z = 0;
        unroll(phi0, z0, placed[m].centroid + mt.offset, phi, z);
        const double r = radius(z);
        const Vec3 p(r * std::cos(phi), r * std::sin(phi), z);
        const Vec3 n = Vec3(std::cos(phi), std::sin(phi), -slope).normalized();
        out.add(tri * kSlotsPerTriangle + mt.slot, pose_ * p, pose_.linear() * n,
                triangle_centre_slot(tri));
      }
    }
  }

 private:
  Iso3 pose_;
  double r_minus_, r_plus_, length_;
};

std::vector<int> triangle_range(int first, int count) {
  std::vector<int> v;
  for (int i = 0; i < count; ++i) v.push_back(first + i);
  return v;
}

std::vector<ModuleStrip> uniform_strips(int strips, int rows) {
  return std::vector<ModuleStrip>(static_cast<std::size_t>(strips), ModuleStrip{0, rows});
}

constexpr double kRow = kTriangleSide / 2;  // v distance between consecutive rows

// ---- [SECTION] Arms ----------------------------------------------------------------------------
// Left forearm, V2-like, in the forearm frame (origin at the wrist, elbow at -y):
// 16 modules (slots 0-191) on the +z7 half, 4 strips of 4 between 4.5 and 9.3 cm
// from the wrist; 8 modules on the -z7 half (triangles 16, 17, 19, 22, 24, 25, 28,
// 29), 4 strips of 2, the middle strips one row nearer the wrist. These are the
// places of the real V2 patches (../shared/data/icub-skin-positions).
SkinPart left_forearm(const RobotModel& robot) {
  PartAssembler out(SkinPartId::LeftForearm);
  const CoverSurface surface(cover(robot, "l_forearm_cover"));
  const Iso3 wrist_inv = zero_pose(robot, "l_forearm").inverse();
  const Vec3 to_elbow = (wrist_inv * zero_pose(robot, "l_elbow").translation()).normalized();
  auto axial = [&](double from_wrist) { return surface.axial_of(from_wrist * to_elbow); };
  // Rows run from the elbow towards the wrist (the cover's +z).
  surface.lay(out, surface.angle_of(Vec3::UnitZ()), axial(0.069) - 1.5 * kRow,
              tile_module_strips(uniform_strips(4, 4)), triangle_range(0, 16));
  surface.lay(out, surface.angle_of(-Vec3::UnitZ()), axial(0.0635),
              tile_module_strips({{0, 2}, {1, 2}, {1, 2}, {0, 2}}),
              {16, 17, 19, 22, 24, 25, 28, 29});
  return out.finish();
}

// Left upper arm, in frame 5 (origin on the elbow axis, the arm along +y): 35 modules
// (triangles 0-34), 7 strips of 5 centred 4.6 cm above the elbow axis (where the real
// patch is), leaving the side that faces the chest (+z5 on the left) bare.
SkinPart left_upper_arm(const RobotModel& robot) {
  PartAssembler out(SkinPartId::LeftUpperArm);
  const CoverSurface surface(cover(robot, "l_upper_arm_cover"));
  const Iso3 f5_inv = zero_pose(robot, "l_upper_arm").inverse();
  const Vec3 elbow = f5_inv * zero_pose(robot, "l_elbow").translation();
  const Vec3 up =
      (f5_inv * zero_pose(robot, "l_shoulder_pitch").translation() - elbow).normalized();
  surface.lay(out, surface.angle_of(-Vec3::UnitZ()),
              surface.axial_of(elbow + 0.046 * up) - 2 * kRow,
              tile_module_strips(uniform_strips(7, 5)), triangle_range(0, 35));
  return out.finish();
}

// ---- [SECTION] Torso ---------------------------------------------------------------------------
// 44 modules (triangles 0-43) on the front face of the chest cover, in the chest
// frame: 5 vertical strips of 9, the middle one without its top module (under the neck).
SkinPart torso(const RobotModel& robot) {
  PartAssembler out(SkinPartId::Torso);
  const BodyShape& box = cover(robot, "chest_cover");
  const Mat3& r = box.local.linear();
  const Vec3 n = r * Vec3(-1, 0, 0);  // the front face (the box is aligned with the root at zero)
  const Vec3 v_dir = r * Vec3(0, 0, 1);
  const Vec3 u_dir = v_dir.cross(n);  // u x v = n
  const Vec3 centre = box.local * Vec3(-0.5 * box.size.x(), 0, 0);
  const auto placed = tile_module_strips({{0, 9}, {0, 9}, {0, 8}, {0, 9}, {0, 9}});
  for (std::size_t m = 0; m < placed.size(); ++m) {
    const int tri = static_cast<int>(m);
    for (const ModuleTaxel& mt : triangle_module_layout(placed[m].corner_angle)) {
      const Vec2 uv = placed[m].centroid + mt.offset + Vec2(0, -4 * kRow);
      out.add(tri * kSlotsPerTriangle + mt.slot, centre + uv.x() * u_dir + uv.y() * v_dir, n,
              triangle_centre_slot(tri));
    }
  }
  return out.finish();
}

// ---- [SECTION] Hands ---------------------------------------------------------------------------
// Palm: 48 slots (96-143) on a 5 x 5.5 mm grid of the palm face (frame 9, z = 0):
// a full row across the finger base narrowing towards the wrist on the side away
// from the thumb (the thumb's root takes the other side), like the real V2.1 palm.
// Four grid points are thermal pads (slots 107, 119, 131, 139). The virtual
// taxels are five regions: near the fingers in the middle (A), on the little-finger
// side (B) and on the thumb side (D), the middle of the palm (C), and towards the
// wrist (E); their slots are the reference's (left 99, 101, 109, 122, 134; right
// 103, 101, 118, 124, 137 for A, B, C, D, E).
struct PalmSite {
  Vec2 xy;       // frame 9: x towards the fingers, y away from the thumb
  bool thermal;  // a thermal pad
  int region;    // 0..4 = A..E
};

std::vector<PalmSite> palm_sites() {
  // Columns (y = -0.025 + 0.005 c) of each row (x = -0.0025 - 0.0055 i).
  const int first[7] = {0, 1, 2, 4, 4, 5, 5}, last[7] = {10, 9, 9, 9, 9, 8, 8};
  const std::pair<int, int> thermal[4] = {{0, 10}, {2, 2}, {5, 8}, {6, 5}};
  const Vec2 centres[5] = {
      {-0.005, 0.001}, {-0.006, 0.0155}, {-0.0185, 0.0115}, {-0.004, -0.0155}, {-0.030, 0.0095}};
  std::vector<PalmSite> sites;
  for (int i = 0; i < 7; ++i)
    for (int c = first[i]; c <= last[i]; ++c) {
      PalmSite s{Vec2(-0.0025 - 0.0055 * i, -0.025 + 0.005 * c), false, 0};
      for (const auto& [ti, tc] : thermal) s.thermal |= (ti == i && tc == c);
      for (int k = 1; k < 5; ++k)
        if ((s.xy - centres[k]).norm() < (s.xy - centres[s.region]).norm()) s.region = k;
      sites.push_back(s);
    }
  return sites;
}

constexpr int kPalmFirstSlot = 96, kPalmSlots = 48;
constexpr int kPalmThermalSlots[4] = {107, 119, 131, 139};
constexpr int kPalmRepresentatives[2][5] = {{99, 101, 109, 122, 134}, {103, 101, 118, 124, 137}};

// Fingertips: 12 taxels on the last 2 cm of each finger, slots 12k..12k+11 for
// k = index, middle, ring, little, thumb; nine on the pad (3 x 3, the centre is
// slot 9, the virtual taxel) and three round the tip.
struct FingertipSite {
  int slot;
  double axial;    // along the capsule's straight part (m); > straight/2: on the tip cap
  double azimuth;  // rad, about the axis from the pad direction
  bool on_cap;
};
constexpr FingertipSite kFingertipSites[12] = {
    {0, -0.003, -0.87, false}, {1, -0.003, 0, false}, {2, -0.003, 0.87, false},
    {3, 0, -0.87, false},      {9, 0, 0, false},      {5, 0, 0.87, false},
    {6, 0.003, -0.87, false},  {7, 0.003, 0, false},  {8, 0.003, 0.87, false},
    {4, 0, -0.87, true},       {10, 0, 0, true},      {11, 0, 0.87, true}};

SkinPart hand(const RobotModel& robot, Side side) {
  const SkinPartId id = side == Side::Left ? SkinPartId::LeftHand : SkinPartId::RightHand;
  PartAssembler out(id);
  // Geometry is laid out on the left hand and mirrored, so both palms agree.
  const bool mirror = side == Side::Right;
  const Iso3 left_hand = zero_pose(robot, "l_hand");
  const Iso3 to_inv = zero_pose(robot, skin_part_link(id)).inverse();
  auto place = [&](const Vec3& p_left, const Vec3& n_left, Vec3& p, Vec3& n) {
    const Vec3 pr = left_hand * p_left, nr = left_hand.linear() * n_left;
    p = to_inv * (mirror ? mirror_sagittal(pr) : pr);
    n = to_inv.linear() * (mirror ? mirror_sagittal(nr) : nr);
  };

  // Palm: the face z = 0 of the left palm cover, facing -z.
  const BodyShape& palm = cover(robot, "l_palm_cover");
  const Vec3 palm_normal = -(palm.local.linear().col(2));
  const double face_z = (palm.local * Vec3(0, 0, -0.5 * palm.size.z())).z();
  const std::vector<PalmSite> sites = palm_sites();
  const int* reps = kPalmRepresentatives[side == Side::Left ? 0 : 1];
  // Each representative slot goes to the taxel nearest its region's centre, thermal
  // pads take their slots, the other taxels the remaining slots in grid order.
  std::vector<int> slot_of(sites.size(), -1);
  std::vector<bool> used(kPalmSlots, false);
  for (int t : kPalmThermalSlots) used[static_cast<std::size_t>(t - kPalmFirstSlot)] = true;
  int thermal_next = 0;
  for (std::size_t i = 0; i < sites.size(); ++i)
    if (sites[i].thermal) slot_of[i] = kPalmThermalSlots[thermal_next++];
  for (int region = 0; region < 5; ++region) {
    Vec2 mean = Vec2::Zero();
    int count = 0;
    for (const PalmSite& p : sites)
      if (!p.thermal && p.region == region) mean += p.xy, ++count;
    mean /= count;
    std::size_t best = sites.size();
    for (std::size_t i = 0; i < sites.size(); ++i)
      if (!sites[i].thermal && sites[i].region == region &&
          (best == sites.size() || (sites[i].xy - mean).norm() < (sites[best].xy - mean).norm()))
        best = i;
    slot_of[best] = reps[region];
    used[static_cast<std::size_t>(reps[region] - kPalmFirstSlot)] = true;
  }
  int next = 0;
  for (std::size_t i = 0; i < sites.size(); ++i) {
    if (slot_of[i] >= 0) continue;
    while (used[static_cast<std::size_t>(next)]) ++next;
    used[static_cast<std::size_t>(next)] = true;
    slot_of[i] = kPalmFirstSlot + next;
  }
  for (std::size_t i = 0; i < sites.size(); ++i) {
    if (sites[i].thermal) continue;
    Vec3 p, n;
    place(Vec3(sites[i].xy.x(), sites[i].xy.y(), face_z), palm_normal, p, n);
    out.add(slot_of[i], p, n, reps[sites[i].region]);
  }

  // Fingertips: the pad faces the palm side (-z9) on the fingers, the fingers on the thumb.
  for (std::size_t k = 0; k < kFingerNames.size(); ++k) {
    const BodyShape& tip = cover(robot, "l_" + std::string(kFingerNames[k]) + "_tip");
    const Vec3 axis = tip.local.linear().col(2);
    const Vec3 pad_hint = kFingerNames[k] == "thumb" ? Vec3(0.8, 0, 0.6) : Vec3(0, 0, -1);
    const Vec3 pad = (pad_hint - pad_hint.dot(axis) * axis).normalized();
    const Vec3 side_dir = axis.cross(pad);
    const double r = tip.size.x(), half = 0.5 * tip.size.z();
    const Vec3 centre = tip.local.translation();
    const int first = static_cast<int>(k) * kSlotsPerTriangle;
    for (const FingertipSite& f : kFingertipSites) {
      const Vec3 radial = std::cos(f.azimuth) * pad + std::sin(f.azimuth) * side_dir;
      Vec3 n_left, p_left;
      if (f.on_cap) {  // 50 degrees from the axis on the distal cap
        n_left = std::cos(deg2rad(50)) * axis + std::sin(deg2rad(50)) * radial;
        p_left = centre + half * axis + r * n_left;
      } else {
        n_left = radial;
        p_left = centre + f.axial * axis + r * radial;
      }
      Vec3 p, n;
      place(p_left, n_left, p, n);
      out.add(first + f.slot, p, n, first + 9);
    }
  }
  return out.finish();
}

}  // namespace

SkinPart make_procedural_part(const RobotModel& robot, SkinPartId id) {
  switch (id) {
    case SkinPartId::LeftHand:
      return hand(robot, Side::Left);
    case SkinPartId::RightHand:
      return hand(robot, Side::Right);
    case SkinPartId::LeftForearm:
      return left_forearm(robot);
    case SkinPartId::RightForearm:
      return mirror_to_right(robot, left_forearm(robot), SkinPartId::RightForearm);
    case SkinPartId::LeftUpperArm:
      return left_upper_arm(robot);
    case SkinPartId::RightUpperArm:
      return mirror_to_right(robot, left_upper_arm(robot), SkinPartId::RightUpperArm);
    case SkinPartId::Torso:
      return torso(robot);
  }
  throw Error("procedural skin: unknown part id " + std::to_string(static_cast<int>(id)));
}

SkinModel make_procedural_skin(const RobotModel& robot) {
  SkinModel m;
  for (const SkinPartId id : kAllSkinParts) m.replace(make_procedural_part(robot, id));
  return m;
}

}  // namespace periskin
