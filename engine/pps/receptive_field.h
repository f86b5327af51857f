// Where an object is as seen from one taxel: the signed distance D, the time to
// contact TTC, and whether it is inside the taxel's receptive field (RF).
//
// Everything is given in one common frame (the iCub root frame in the simulation):
// a taxel is a position and an outward unit normal (TaxelPose), or a full frame
// (TaxelFrame, z = normal) when the caller has one. Points are moved into a taxel
// frame with rotation AND translation; velocities with the rotation only (the
// original code translated velocities like points, which corrupts TTC).
//
// D and TTC depend only on the normal; so does RF membership, except for the Later
// preset's square cross-section, whose sides follow the frame's x and y axes
// (TaxelFrame::from_pose picks them deterministically from the normal, and the
// batch evaluator uses the same ones).
//
// [SECTION] Taxels and objects   [SECTION] D and TTC   [SECTION] Receptive field
// [SECTION] Observation
#pragma once

#include <cmath>

#include "core/math.h"
#include "core/object_surface.h"
#include "pps/params.h"

namespace periskin {

// ---- [SECTION] Taxels and objects --------------------------------------------------------------
struct TaxelPose {
  Vec3 position = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();  // unit, pointing out of the body
};

struct TaxelFrame {
  Vec3 position = Vec3::Zero();
  Mat3 rotation = Mat3::Identity();  // columns: the taxel's x, y, z axes; z = outward normal
  static TaxelFrame from_pose(const TaxelPose& pose);  // x and y chosen deterministically
  TaxelPose pose() const { return {position, rotation.col(2)}; }
};

// What perception reports about one object, in the common frame.
struct PerceivedObject {
  PerceivedObject() = default;
  PerceivedObject(int id_, const Vec3& position_, const Vec3& velocity_, double radius_,
                  const ObjectSurface& surface_ = {})
      : id(id_), position(position_), velocity(velocity_), radius(radius_), surface(surface_) {}

  int id = 0;                    // caller's identifier (stable over an approach)
  Vec3 position = Vec3::Zero();  // centre, m
  Vec3 velocity = Vec3::Zero();  // m/s
  double radius = -1.0;          // m; negative when unknown (the original's -1)
  // Its surface when perception knows the shape (a cube, a toy): D is then measured
  // to that surface. Kind::Point when only the radius (or nothing) is known.
  ObjectSurface surface;
};

// True when position, velocity, radius and surface are all finite.
bool is_finite(const PerceivedObject& object);

// Point and velocity in the taxel frame. The velocity is rotated, never translated.
Vec3 point_in_taxel_frame(const TaxelFrame& taxel, const Vec3& point);
Vec3 velocity_in_taxel_frame(const TaxelFrame& taxel, const Vec3& velocity);

// ---- [SECTION] D and TTC -----------------------------------------------------------------------
// What D measures to, from a taxel at `taxel` with outward normal `normal` (common
// frame), when the object's surface is used:
//  - a known surface (PerceivedObject::surface): its point nearest to the taxel, so
//    that a cube resting on the skin with a face or an edge gives D = 0 under it;
//    a taxel inside the solid gets D = -(its depth);
//  - a radius only: the centre moved toward the skin by the radius (the later code's
//    convention, z - radius);
//  - nothing (or use_surface false): the centre (the 2015 code and the paper).
// `d` runs from the taxel to that point (0 for a taxel inside the solid).
struct ObjectDisplacement {
  Vec3 d = Vec3::Zero();
  double distance = 0;  // D, m
};
ObjectDisplacement measure_object(const Vec3& taxel, const Vec3& normal,
                                  const PerceivedObject& object, bool use_surface);

// How far the object reaches from its centre toward the skin, along -normal: its
// radius, its surface's extent along -normal, 0 when nothing is known or used.
double extent_toward_skin(const PerceivedObject& object, const Vec3& normal, bool use_surface);

// The displacement from the taxel to the object, in the taxel frame, with the
// object's radius taken off its z component when the radius is known and used
// (the later code's convention for a radius-only object).
Vec3 displacement_to_object(const Vec3& centre_in_taxel_frame, double radius, bool use_radius);

// D = sgn(d . z) |d| (paper eq. 1). An object exactly on the taxel plane (d . z = 0)
// counts as in front of the skin (D = +|d|).
double signed_distance(const Vec3& d);

// TTC = -|d|^2 / (d . v): positive when approaching, negative when receding.
// Tangential motion (d . v = 0) never reaches the taxel: +infinity (the original
// code returned 0 there, i.e. "contact now"). At d = 0 the object touches: 0.
double time_to_contact(const Vec3& d, const Vec3& v);

// ---- [SECTION] Receptive field -----------------------------------------------------------------
// The 2015 code's field shape: a cone whose side makes the angle a with the skin plane,
// mirrored below the skin, or a cylinder of height h on both sides of the skin with the
// cone's radius at h. Strict, as the 2015 test was written: r^2 < z^2 / tan^2 a, or
// |z| <= h and r^2 < (h / tan a)^2. The Original preset's shape (a = 40 degrees, h = 2 D
// bins) and the journal's field (the file's `angl`, pps/journal_replay.h).
struct ConeOrCylinder {
  double cone_slope2 = 0;  // (1 / tan a)^2: r^2 < z^2 cone_slope2
  double cyl_height = 0;   // h
  double cyl_r2 = 0;       // (h / tan a)^2

  static ConeOrCylinder from_angle(double angle_from_plane, double cylinder_height) {
    const double slope = 1.0 / std::tan(angle_from_plane);
    return {slope * slope, cylinder_height, (cylinder_height * slope) * (cylinder_height * slope)};
  }
  // radial2 = x^2 + y^2 in the taxel frame, z along the normal.
  bool contains(double radial2, double z) const {
    return radial2 < z * z * cone_slope2 || (std::abs(z) <= cyl_height && radial2 < cyl_r2);
  }
};

// The resolved geometry of one RfPreset (with the D range and bin width it needs),
// shared by ReceptiveField and the batch evaluator's hot loop.
struct RfGeometry {
  RfPreset preset = RfPreset::Custom;
  // Original: 40 degrees from the skin plane, a cylinder of 2 bin widths
  ConeOrCylinder original;
  double reach_above = 0;  // the D range: |p| <= d_max in front, <= -d_min behind
  double reach_below = 0;
  // Later (also uses reach_above / reach_below)
  double tan_half = 0;      // tan 50 deg
  double apex_offset = 0;   // 0.0587 m
  double sphere_above2 = 0;  // (d_max + apex)^2
  double sphere_below2 = 0;  // (-d_min + apex)^2
  // Custom
  ReceptiveFieldParams custom;
  double custom_tan2 = 0, custom_cyl_r2 = 0, custom_sector_above2 = 0, custom_sector_below2 = 0;

  explicit RfGeometry(const PpsParams& p);
  RfGeometry() = default;
};

// Membership of the point (x, y, z) in the taxel frame; radial2 = x^2 + y^2 (passed in
// so that callers that know it from the normal alone need not compute x and y, which
// only the Later preset reads). `extent`: how far the object reaches from that point
// toward the taxel (Original: the reach is bounded by the D range, i.e. by the
// object's near side, not its centre). The preset as a template argument for the hot
// loop. The Later preset's caller moves the point down by the extent itself.
template <RfPreset P>
inline bool rf_contains_as(const RfGeometry& g, double x, double y, double radial2, double z,
                           double extent = 0.0) {
  if constexpr (P == RfPreset::Original) {
    // The 2015 test (strict, as it was written), then the reach bounded by the D range.
    if (!g.original.contains(radial2, z)) return false;
    const double reach = (z >= 0.0 ? g.reach_above : g.reach_below) + extent;
    return radial2 + z * z <= reach * reach;
  } else if constexpr (P == RfPreset::Later) {
    const double h = std::abs(z);
    if (h > (z > 0.0 ? g.reach_above : g.reach_below)) return false;
    const double from_apex = h + g.apex_offset;
    if (radial2 + from_apex * from_apex > (z > 0.0 ? g.sphere_above2 : g.sphere_below2))
      return false;
    const double a = g.tan_half * from_apex;
    return std::abs(x) <= a && std::abs(y) <= a;
  } else {
    const ReceptiveFieldParams& p = g.custom;
    if (z < 0.0 && p.below_skin == BelowSkin::Cylinder)
      return -z <= p.depth && radial2 <= g.custom_cyl_r2;
    const double h = std::abs(z);
    const double from_apex = h + p.apex_offset;
    if (radial2 > from_apex * from_apex * g.custom_tan2) return false;
    if (p.shape == RfShape::Cone) return h <= (z >= 0.0 ? p.extent : p.depth);
    return radial2 + from_apex * from_apex <=
           (z >= 0.0 ? g.custom_sector_above2 : g.custom_sector_below2);
  }
}

inline bool rf_contains(const RfGeometry& g, double x, double y, double radial2, double z,
                        double extent = 0.0) {
  switch (g.preset) {
    case RfPreset::Original:
      return rf_contains_as<RfPreset::Original>(g, x, y, radial2, z, extent);
    case RfPreset::Later:
      return rf_contains_as<RfPreset::Later>(g, x, y, radial2, z);
    case RfPreset::Custom:
      return rf_contains_as<RfPreset::Custom>(g, x, y, radial2, z);
  }
  return false;
}

// The RF volume of PpsParams::rf (its preset resolved with the D range), in the taxel frame.
class ReceptiveField {
 public:
  explicit ReceptiveField(const PpsParams& p);
  // Is an object in the field? `centre`: its centre in the taxel frame; `extent`: how
  // far it reaches from the centre toward the skin (extent_toward_skin): the Later
  // preset tests the centre moved down by it, the Original one ends its reach where the
  // object's near side leaves the D range. Points on the boundary are inside
  // (Original: as the 2015 code, strictly inside its cone and cylinder).
  bool contains(const Vec3& centre, double extent = 0.0) const;
  // Half-width of the cross-section at height z (|z| below the skin), 0 outside: the
  // radius of a round section, half the side of the Later preset's square.
  double radius_at(double z) const;
  // The farthest point of the field from the taxel (for culling).
  double reach() const;
  // The field's extent above the skin along the normal, and below it.
  double height_above() const;
  double depth_below() const;
  RfPreset preset() const { return g_.preset; }
  const RfGeometry& geometry() const { return g_; }

 private:
  RfGeometry g_;
};

// ---- [SECTION] Observation ---------------------------------------------------------------------
// An object related to one taxel.
struct TaxelObservation {
  double distance = 0;  // D, m
  double ttc = 0;       // s (may be +-infinity)
  bool inside = false;  // inside the RF
};

// `taxel_velocity`: the velocity of the taxel's point on its moving link (common frame).
// TTC uses the object's velocity relative to it, so that an arm moving away from a still
// object sees it receding, and one moving toward it sees it approaching.
TaxelObservation observe(const TaxelPose& taxel, const PerceivedObject& object,
                         const PpsParams& params, const Vec3& taxel_velocity = Vec3::Zero());
TaxelObservation observe(const TaxelFrame& taxel, const PerceivedObject& object,
                         const PpsParams& params, const Vec3& taxel_velocity = Vec3::Zero());

}  // namespace periskin
