// Where an object is as seen from one taxel: the signed distance D, the time to
// contact TTC, and whether it is inside the taxel's receptive field (RF).
//
// Everything is given in one common frame (the iCub root frame in the simulation):
// a taxel is a position and an outward unit normal (TaxelPose), or a full frame
// (TaxelFrame, z = normal) when the caller has one. Points are moved into a taxel
// frame with rotation AND translation; velocities with the rotation only (the
// original code translated velocities like points, which corrupts TTC).
//
// D, TTC and RF membership depend only on the normal (the RF is symmetric about
// it), so TaxelPose and TaxelFrame give the same answers; the pose form is what
// the batch evaluator uses in its hot loop.
#pragma once

#include "core/math.h"
#include "pps/params.h"

namespace periskin {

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
  int id = 0;                    // caller's identifier (stable over an approach)
  Vec3 position = Vec3::Zero();  // centre, m
  Vec3 velocity = Vec3::Zero();  // m/s
  double radius = -1.0;          // m; negative when unknown (the original's -1)
};

// True when position, velocity and radius are all finite.
bool is_finite(const PerceivedObject& object);

// Point and velocity in the taxel frame. The velocity is rotated, never translated.
Vec3 point_in_taxel_frame(const TaxelFrame& taxel, const Vec3& point);
Vec3 velocity_in_taxel_frame(const TaxelFrame& taxel, const Vec3& velocity);

// The displacement from the taxel to the object, in the taxel frame, with the
// object's radius taken off its z component when the radius is known and used
// (the later code's convention: D then measures to the object's surface).
//
// Receptive-field membership is tested on the object's CENTRE, not on this
// displacement: the field is the volume where an object is seen by the taxel, and
// a 6 cm cube whose centre is 3 cm above the skin is in the field of the taxels
// under it. Testing the radius-shifted point instead would shrink every field by
// the object's radius (the field is only 3 cm wide at the skin), so a large object
// about to touch would leave every field and switch the taxels off.
Vec3 displacement_to_object(const Vec3& centre_in_taxel_frame, double radius, bool use_radius);

// D = sgn(d . z) |d| (paper eq. 1). An object exactly on the taxel plane (d . z = 0)
// counts as in front of the skin (D = +|d|).
double signed_distance(const Vec3& d);

// TTC = -|d|^2 / (d . v): positive when approaching, negative when receding.
// Tangential motion (d . v = 0) never reaches the taxel: +infinity (the original
// code returned 0 there, i.e. "contact now"). At d = 0 the object touches: 0.
double time_to_contact(const Vec3& d, const Vec3& v);

// The RF volume of ReceptiveFieldParams, in the taxel frame.
class ReceptiveField {
 public:
  explicit ReceptiveField(const ReceptiveFieldParams& p);
  // d: displacement from the taxel to the object (taxel frame). Points on the
  // boundary are inside.
  bool contains(const Vec3& d) const;
  // Radius of the RF cross-section at height z (|z| below the skin), 0 outside.
  double radius_at(double z) const;
  const ReceptiveFieldParams& params() const { return p_; }

 private:
  ReceptiveFieldParams p_;
  double tan_half_angle_ = 0;
};

// An object related to one taxel.
struct TaxelObservation {
  double distance = 0;  // D, m
  double ttc = 0;       // s (may be +-infinity)
  bool inside = false;  // inside the RF
};

TaxelObservation observe(const TaxelPose& taxel, const PerceivedObject& object,
                         const PpsParams& params);
TaxelObservation observe(const TaxelFrame& taxel, const PerceivedObject& object,
                         const PpsParams& params);

}  // namespace periskin
