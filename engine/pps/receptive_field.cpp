#include "pps/receptive_field.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace periskin {

namespace {
// The 2015 code's rfAngle, measured from the skin plane, and its near-skin cylinder.
constexpr double kOriginalAngleFromPlane = deg2rad(40.0);
constexpr double kOriginalCylinderBins = 2.0;
// The later code's sector: 50 degrees from the normal, 7 cm half-width at the skin.
constexpr double kLaterHalfAngle = deg2rad(50.0);
constexpr double kLaterHalfWidthAtSkin = 0.07;
}  // namespace

// ---- [SECTION] Taxels and objects --------------------------------------------------------------
TaxelFrame TaxelFrame::from_pose(const TaxelPose& pose) {
  return {pose.position, frame_from_z(pose.normal)};
}

bool is_finite(const PerceivedObject& object) {
  return object.position.allFinite() && object.velocity.allFinite() &&
         std::isfinite(object.radius) && object.surface.finite();
}

Vec3 point_in_taxel_frame(const TaxelFrame& taxel, const Vec3& point) {
  return taxel.rotation.transpose() * (point - taxel.position);
}

Vec3 velocity_in_taxel_frame(const TaxelFrame& taxel, const Vec3& velocity) {
  return taxel.rotation.transpose() * velocity;
}

// ---- [SECTION] D and TTC -----------------------------------------------------------------------
ObjectDisplacement measure_object(const Vec3& taxel, const Vec3& normal,
                                  const PerceivedObject& object, bool use_surface) {
  ObjectDisplacement m;
  if (use_surface && object.surface.known()) {
    const Vec3 from_centre = taxel - object.position;
    const SurfaceQuery q = object.surface.query(from_centre);
    if (q.inside) {
      m.distance = -q.depth;  // d stays 0: the taxel is in the solid
      return m;
    }
    m.d = q.nearest - from_centre;
  } else if (use_surface && object.radius > 0.0) {
    m.d = object.position - taxel - object.radius * normal;
  } else {
    m.d = object.position - taxel;
  }
  const double n = m.d.norm();
  m.distance = m.d.dot(normal) < 0.0 ? -n : n;
  return m;
}

double extent_toward_skin(const PerceivedObject& object, const Vec3& normal, bool use_surface) {
  if (!use_surface) return 0.0;
  if (object.surface.known()) return object.surface.extent_along(-normal);
  return object.radius > 0.0 ? object.radius : 0.0;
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

// ---- [SECTION] Receptive field -----------------------------------------------------------------
RfGeometry::RfGeometry(const PpsParams& p) : preset(p.rf.preset), custom(p.rf) {
  reach_above = std::max(p.d_max, 0.0);
  reach_below = std::max(-p.d_min, 0.0);
  original = ConeOrCylinder::from_angle(kOriginalAngleFromPlane,
                                        kOriginalCylinderBins * p.d_bin_width());
  tan_half = std::tan(kLaterHalfAngle);
  apex_offset = kLaterHalfWidthAtSkin / tan_half;
  sphere_above2 = (reach_above + apex_offset) * (reach_above + apex_offset);
  sphere_below2 = (reach_below + apex_offset) * (reach_below + apex_offset);
  const double t = std::tan(p.rf.half_angle);
  custom_tan2 = t * t;
  custom_cyl_r2 = p.rf.apex_offset * p.rf.apex_offset * custom_tan2;
  custom_sector_above2 = (p.rf.apex_offset + p.rf.extent) * (p.rf.apex_offset + p.rf.extent);
  custom_sector_below2 = (p.rf.apex_offset + p.rf.depth) * (p.rf.apex_offset + p.rf.depth);
}

ReceptiveField::ReceptiveField(const PpsParams& p) : g_(p) {}

bool ReceptiveField::contains(const Vec3& centre, double extent) const {
  Vec3 q = centre;
  if (g_.preset == RfPreset::Later) q.z() -= extent;
  return rf_contains(g_, q.x(), q.y(), q.x() * q.x() + q.y() * q.y(), q.z(), extent);
}

double ReceptiveField::radius_at(double z) const {
  const double h = std::abs(z);
  switch (g_.preset) {
    case RfPreset::Original: {
      const double reach = z >= 0.0 ? g_.reach_above : g_.reach_below;
      if (h > reach) return 0.0;
      double r = h * std::sqrt(g_.original.cone_slope2);
      if (h <= g_.original.cyl_height) r = std::max(r, std::sqrt(g_.original.cyl_r2));
      return std::min(r, std::sqrt(std::max(0.0, reach * reach - h * h)));
    }
    case RfPreset::Later: {
      if (h > (z >= 0.0 ? g_.reach_above : g_.reach_below)) return 0.0;
      const double from_apex = h + g_.apex_offset;
      const double sphere = z >= 0.0 ? g_.sphere_above2 : g_.sphere_below2;
      return std::min(g_.tan_half * from_apex,
                      std::sqrt(std::max(0.0, sphere - from_apex * from_apex)));
    }
    case RfPreset::Custom:
      break;
  }
  const ReceptiveFieldParams& p = g_.custom;
  const double tan_half = std::sqrt(g_.custom_tan2);
  if (z < 0.0 && p.below_skin == BelowSkin::Cylinder)
    return h <= p.depth ? p.apex_offset * tan_half : 0.0;
  const double limit = z >= 0.0 ? p.extent : p.depth;
  if (h > limit) return 0.0;
  const double from_apex = h + p.apex_offset;
  const double r = from_apex * tan_half;
  if (p.shape == RfShape::Cone) return r;
  // Spherical sector: also inside the sphere of radius apex_offset + limit about the apex.
  const double R = p.apex_offset + limit;
  return std::min(r, std::sqrt(std::max(0.0, R * R - from_apex * from_apex)));
}

double ReceptiveField::reach() const {
  switch (g_.preset) {
    case RfPreset::Original:
      return std::max(g_.reach_above, g_.reach_below);
    case RfPreset::Later: {
      // On the bounding sphere about the apex, |p|^2 = R^2 - s^2 - 2 s z is largest at
      // the skin: sqrt(R^2 - s^2) bounds every point of the field.
      const double s2 = g_.apex_offset * g_.apex_offset;
      return std::sqrt(std::max(g_.sphere_above2, g_.sphere_below2) - s2);
    }
    case RfPreset::Custom:
      break;
  }
  const ReceptiveFieldParams& p = g_.custom;
  return (std::max(p.extent, p.depth) + p.apex_offset) / std::cos(p.half_angle) + p.apex_offset;
}

double ReceptiveField::height_above() const {
  return g_.preset == RfPreset::Custom ? g_.custom.extent : g_.reach_above;
}

double ReceptiveField::depth_below() const {
  return g_.preset == RfPreset::Custom ? g_.custom.depth : g_.reach_below;
}

// ---- [SECTION] Observation ---------------------------------------------------------------------
TaxelObservation observe(const TaxelFrame& taxel, const PerceivedObject& object,
                         const PpsParams& params, const Vec3& taxel_velocity) {
  const Vec3 normal = taxel.rotation.col(2);
  const ObjectDisplacement m =
      measure_object(taxel.position, normal, object, params.use_object_radius);
  TaxelObservation o;
  o.distance = m.distance;
  o.ttc = time_to_contact(m.d, object.velocity - taxel_velocity);
  const ReceptiveField rf(params);
  o.inside = rf.contains(point_in_taxel_frame(taxel, object.position),
                         extent_toward_skin(object, normal, params.use_object_radius));
  return o;
}

TaxelObservation observe(const TaxelPose& taxel, const PerceivedObject& object,
                         const PpsParams& params, const Vec3& taxel_velocity) {
  return observe(TaxelFrame::from_pose(taxel), object, params, taxel_velocity);
}

}  // namespace periskin
