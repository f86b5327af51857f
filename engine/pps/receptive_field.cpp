#include "pps/receptive_field.h"

#include <cmath>
#include <limits>

namespace periskin {

TaxelFrame TaxelFrame::from_pose(const TaxelPose& pose) {
  return {pose.position, frame_from_z(pose.normal)};
}

bool is_finite(const PerceivedObject& object) {
  return object.position.allFinite() && object.velocity.allFinite() && std::isfinite(object.radius);
}

Vec3 point_in_taxel_frame(const TaxelFrame& taxel, const Vec3& point) {
  return taxel.rotation.transpose() * (point - taxel.position);
}

Vec3 velocity_in_taxel_frame(const TaxelFrame& taxel, const Vec3& velocity) {
  return taxel.rotation.transpose() * velocity;
}

Vec3 displacement_to_object(const Vec3& centre_in_taxel_frame, double radius, bool use_radius) {
  Vec3 d = centre_in_taxel_frame;
  if (use_radius && radius > 0.0) d.z() -= radius;
  return d;
}

double signed_distance(const Vec3& d) {
  const double n = d.norm();
  return d.z() < 0.0 ? -n : n;
}

double time_to_contact(const Vec3& d, const Vec3& v) {
  const double dd = d.squaredNorm();
  if (dd == 0.0) return 0.0;
  const double dv = d.dot(v);
  if (dv == 0.0) return std::numeric_limits<double>::infinity();
  return -dd / dv;
}

ReceptiveField::ReceptiveField(const ReceptiveFieldParams& p)
    : p_(p), tan_half_angle_(std::tan(p.half_angle)) {}

double ReceptiveField::radius_at(double z) const {
  const double h = std::abs(z);
  if (z < 0.0 && p_.below_skin == BelowSkin::Cylinder)
    return h <= p_.depth ? p_.apex_offset * tan_half_angle_ : 0.0;
  const double limit = z >= 0.0 ? p_.extent : p_.depth;
  if (h > limit) return 0.0;
  const double from_apex = h + p_.apex_offset;
  const double r = from_apex * tan_half_angle_;
  if (p_.shape == RfShape::Cone) return r;
  // Spherical sector: also inside the sphere of radius apex_offset + limit about the apex.
  const double R = p_.apex_offset + limit;
  const double r_sphere = std::sqrt(std::max(0.0, R * R - from_apex * from_apex));
  return std::min(r, r_sphere);
}

bool ReceptiveField::contains(const Vec3& d) const {
  const double radial2 = d.x() * d.x() + d.y() * d.y();
  if (d.z() < 0.0 && p_.below_skin == BelowSkin::Cylinder) {
    const double r = p_.apex_offset * tan_half_angle_;
    return -d.z() <= p_.depth && radial2 <= r * r;
  }
  const double h = std::abs(d.z());
  const double limit = d.z() >= 0.0 ? p_.extent : p_.depth;
  const double from_apex = h + p_.apex_offset;
  const double cone_r = from_apex * tan_half_angle_;
  if (radial2 > cone_r * cone_r) return false;
  if (p_.shape == RfShape::Cone) return h <= limit;
  const double R = p_.apex_offset + limit;
  return radial2 + from_apex * from_apex <= R * R;
}

namespace {
TaxelObservation observe_local(const Vec3& centre, const Vec3& velocity,
                               const PerceivedObject& object, const PpsParams& params) {
  const Vec3 d = displacement_to_object(centre, object.radius, params.use_object_radius);
  TaxelObservation o;
  o.distance = signed_distance(d);
  o.ttc = time_to_contact(d, velocity);
  o.inside = ReceptiveField(params.rf).contains(centre);  // the centre is what is in the field
  return o;
}
}  // namespace

TaxelObservation observe(const TaxelFrame& taxel, const PerceivedObject& object,
                         const PpsParams& params) {
  return observe_local(point_in_taxel_frame(taxel, object.position),
                       velocity_in_taxel_frame(taxel, object.velocity), object, params);
}

TaxelObservation observe(const TaxelPose& taxel, const PerceivedObject& object,
                         const PpsParams& params) {
  return observe(TaxelFrame::from_pose(taxel), object, params);
}

}  // namespace periskin
