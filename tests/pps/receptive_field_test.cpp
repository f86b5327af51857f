#include "pps/receptive_field.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/rng.h"

namespace periskin {
namespace {

// The parametric field of ReceptiveFieldParams (the Custom preset).
ReceptiveField custom_field(const ReceptiveFieldParams& rf) {
  PpsParams p;
  p.rf = rf;
  p.rf.preset = RfPreset::Custom;
  return ReceptiveField(p);
}

TEST(SignedDistance, PositiveInFrontNegativeBehindMagnitudeIsTheNorm) {
  EXPECT_DOUBLE_EQ(signed_distance(Vec3(0, 0, 0.1)), 0.1);
  EXPECT_DOUBLE_EQ(signed_distance(Vec3(0, 0, -0.1)), -0.1);
  const Vec3 oblique(0.03, -0.04, 0.12);
  EXPECT_DOUBLE_EQ(signed_distance(oblique), oblique.norm());
  const Vec3 behind(0.03, -0.04, -0.12);
  EXPECT_DOUBLE_EQ(signed_distance(behind), -behind.norm());
  // On the taxel plane: in front, with the lateral distance.
  EXPECT_DOUBLE_EQ(signed_distance(Vec3(0.05, 0, 0)), 0.05);
  EXPECT_DOUBLE_EQ(signed_distance(Vec3::Zero()), 0.0);
}

TEST(TimeToContact, ApproachingRecedingTangential) {
  const Vec3 d(0, 0, 0.2);
  EXPECT_DOUBLE_EQ(time_to_contact(d, Vec3(0, 0, -0.1)), 2.0);   // approaching: positive
  EXPECT_DOUBLE_EQ(time_to_contact(d, Vec3(0, 0, 0.1)), -2.0);   // receding: negative
  EXPECT_TRUE(std::isinf(time_to_contact(d, Vec3(0.1, 0, 0))));  // tangential: never
  EXPECT_GT(time_to_contact(d, Vec3(0.1, 0, 0)), 0.0);
  EXPECT_DOUBLE_EQ(time_to_contact(Vec3::Zero(), Vec3(0, 0, -1)), 0.0);  // touching
  // Oblique: -|d|^2 / (d . v).
  const Vec3 d2(0.1, 0, 0.1), v2(-0.05, 0.02, -0.05);
  EXPECT_DOUBLE_EQ(time_to_contact(d2, v2), -d2.squaredNorm() / d2.dot(v2));
  EXPECT_GT(time_to_contact(d2, v2), 0.0);
}

TEST(TaxelFrame, VelocitiesAreRotatedNeverTranslated) {
  TaxelFrame f;
  f.position = Vec3(1.0, -2.0, 3.0);
  f.rotation = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  const Vec3 v(0.1, -0.2, 0.05);
  EXPECT_TRUE(velocity_in_taxel_frame(f, v).isApprox(f.rotation.transpose() * v, 1e-15));
  TaxelFrame moved = f;
  moved.position = Vec3(-5, 7, 0.5);
  EXPECT_TRUE(velocity_in_taxel_frame(moved, v).isApprox(velocity_in_taxel_frame(f, v), 1e-15));
  // Points are translated too.
  const Vec3 p = f.position + f.rotation * Vec3(0.01, 0.02, 0.15);
  EXPECT_TRUE(point_in_taxel_frame(f, p).isApprox(Vec3(0.01, 0.02, 0.15), 1e-12));
  // An object 0.15 m in front of a taxel far from the origin, approaching at 0.1 m/s along
  // the normal: TTC 1.5 s (a velocity moved like a point would be off by the taxel position).
  PerceivedObject o;
  o.position = f.position + f.rotation.col(2) * 0.15;
  o.velocity = -0.1 * f.rotation.col(2);
  const TaxelObservation ob = observe(f, o, PpsParams{});
  EXPECT_NEAR(ob.ttc, 1.5, 1e-12);
  EXPECT_NEAR(ob.distance, 0.15, 1e-12);
  EXPECT_TRUE(ob.inside);
}

TEST(TaxelFrame, FromPoseHasTheNormalAsZAndIsOrthonormal) {
  const TaxelPose pose{Vec3(0.1, 0.2, 0.3), Vec3(0.3, -0.4, 0.5).normalized()};
  const TaxelFrame f = TaxelFrame::from_pose(pose);
  EXPECT_TRUE(f.rotation.col(2).isApprox(pose.normal, 1e-12));
  EXPECT_TRUE((f.rotation.transpose() * f.rotation).isApprox(Mat3::Identity(), 1e-12));
  EXPECT_NEAR(f.rotation.determinant(), 1.0, 1e-12);
}

TEST(Displacement, RadiusIsTakenOffTheNormalComponentWhenKnownAndUsed) {
  const Vec3 c(0.01, 0.0, 0.1);
  EXPECT_TRUE(displacement_to_object(c, 0.03, true).isApprox(Vec3(0.01, 0.0, 0.07)));
  EXPECT_TRUE(displacement_to_object(c, -1.0, true).isApprox(c));   // unknown radius
  EXPECT_TRUE(displacement_to_object(c, 0.03, false).isApprox(c));  // radius not used
}

TEST(ReceptiveField, ConeEdges) {
  ReceptiveFieldParams p;  // cone, 40 degrees, apex 0.018 below, extent 0.2
  const ReceptiveField rf = custom_field(p);
  const double t = std::tan(p.half_angle);
  for (double h : {0.0, 0.05, 0.1, 0.2}) {
    const double r = (h + p.apex_offset) * t;
    EXPECT_DOUBLE_EQ(rf.radius_at(h), r);
    EXPECT_TRUE(rf.contains(Vec3(r * (1 - 1e-12), 0, h))) << h;
    EXPECT_TRUE(rf.contains(Vec3(0, -r * (1 - 1e-12), h))) << h;
    EXPECT_FALSE(rf.contains(Vec3(r * (1 + 1e-9), 0, h))) << h;
  }
  EXPECT_TRUE(rf.contains(Vec3(0, 0, p.extent)));
  EXPECT_FALSE(rf.contains(Vec3(0, 0, p.extent * (1 + 1e-12))));
  EXPECT_EQ(rf.radius_at(p.extent + 1e-6), 0.0);
}

TEST(ReceptiveField, BelowTheSkinCylinderByDefaultMirroredOnRequest) {
  ReceptiveFieldParams p;
  const double at_skin = p.apex_offset * std::tan(p.half_angle);
  const ReceptiveField cyl = custom_field(p);
  EXPECT_TRUE(cyl.contains(Vec3(at_skin * (1 - 1e-12), 0, -0.05)));
  EXPECT_FALSE(cyl.contains(Vec3(at_skin * (1 + 1e-9), 0, -0.05)));
  EXPECT_TRUE(cyl.contains(Vec3(0, 0, -p.depth)));
  EXPECT_FALSE(cyl.contains(Vec3(0, 0, -p.depth * (1 + 1e-12))));
  EXPECT_DOUBLE_EQ(cyl.radius_at(-0.05), at_skin);

  p.below_skin = BelowSkin::Mirrored;
  const ReceptiveField mir = custom_field(p);
  const double r = (0.05 + p.apex_offset) * std::tan(p.half_angle);
  EXPECT_TRUE(mir.contains(Vec3(r * (1 - 1e-12), 0, -0.05)));
  EXPECT_FALSE(mir.contains(Vec3(r * (1 + 1e-9), 0, -0.05)));
  EXPECT_GT(r, at_skin);
  EXPECT_TRUE(mir.contains(Vec3(at_skin * 1.5, 0, -0.05)));
  EXPECT_FALSE(cyl.contains(Vec3(at_skin * 1.5, 0, -0.05)));
}

TEST(ReceptiveField, SphericalSectorIsRoundedAtTheTop) {
  ReceptiveFieldParams p;
  p.shape = RfShape::SphericalSector;
  p.half_angle = deg2rad(50);
  p.apex_offset = 0.059;
  const ReceptiveField rf = custom_field(p);
  const double R = p.apex_offset + p.extent;
  EXPECT_TRUE(rf.contains(Vec3(0, 0, p.extent)));
  EXPECT_FALSE(rf.contains(Vec3(0, 0, p.extent + 1e-9)));
  // Near the rim at the cone's height limit the sphere cuts in: a cone would hold this point.
  const double h = 0.19;
  const double cone_r = (h + p.apex_offset) * std::tan(p.half_angle);
  const double sphere_r = std::sqrt(R * R - (h + p.apex_offset) * (h + p.apex_offset));
  ASSERT_LT(sphere_r, cone_r);
  EXPECT_TRUE(rf.contains(Vec3(sphere_r * (1 - 1e-9), 0, h)));
  EXPECT_FALSE(rf.contains(Vec3(sphere_r * (1 + 1e-9), 0, h)));
  EXPECT_DOUBLE_EQ(rf.radius_at(h), sphere_r);
  ReceptiveFieldParams cone = p;
  cone.shape = RfShape::Cone;
  EXPECT_TRUE(custom_field(cone).contains(Vec3(0.5 * (sphere_r + cone_r), 0, h)));
  // Low down, the angular limit applies.
  const double low = 0.02;
  const double low_r = (low + p.apex_offset) * std::tan(p.half_angle);
  EXPECT_TRUE(rf.contains(Vec3(low_r * (1 - 1e-12), 0, low)));
  EXPECT_FALSE(rf.contains(Vec3(low_r * (1 + 1e-9), 0, low)));
}

TEST(Observe, PoseAndFrameAgreeForAnyRotationAboutTheNormal) {
  Rng rng(7);
  PpsParams params;
  for (int k = 0; k < 200; ++k) {
    const Vec3 n = Vec3(rng.gaussian(), rng.gaussian(), rng.gaussian()).normalized();
    const TaxelPose pose{Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)), n};
    TaxelFrame frame = TaxelFrame::from_pose(pose);
    frame.rotation =
        frame.rotation * Eigen::AngleAxisd(rng.uniform(0, 6.28), Vec3::UnitZ()).toRotationMatrix();
    PerceivedObject o;
    o.position = pose.position + 0.15 * Vec3(rng.gaussian(), rng.gaussian(), rng.gaussian());
    o.velocity = Vec3(rng.gaussian(), rng.gaussian(), rng.gaussian());
    o.radius = rng.uniform() < 0.5 ? -1.0 : 0.02;
    const TaxelObservation a = observe(pose, o, params);
    const TaxelObservation b = observe(frame, o, params);
    EXPECT_NEAR(a.distance, b.distance, 1e-12);
    EXPECT_NEAR(a.ttc, b.ttc, 1e-9 * std::max(1.0, std::abs(a.ttc)));
    EXPECT_EQ(a.inside, b.inside);
  }
}

TEST(Observe, KnownRadiusMeasuresToTheSurface) {
  PerceivedObject o;
  o.position = Vec3(0, 0, 0.1);
  o.radius = 0.03;
  PpsParams p;
  EXPECT_NEAR(observe(TaxelPose{}, o, p).distance, 0.07, 1e-15);
  p.use_object_radius = false;
  EXPECT_NEAR(observe(TaxelPose{}, o, p).distance, 0.10, 1e-15);
  o.radius = -1;  // unknown
  p.use_object_radius = true;
  EXPECT_NEAR(observe(TaxelPose{}, o, p).distance, 0.10, 1e-15);
}

TEST(PerceivedObject, FiniteCheck) {
  PerceivedObject o;
  EXPECT_TRUE(is_finite(o));
  o.velocity.x() = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(is_finite(o));
  o.velocity.x() = 0;
  o.position.z() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(is_finite(o));
  o.position.z() = 0;
  o.radius = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(is_finite(o));
}


// ---- presets

PpsParams with_preset(RfPreset preset) {
  PpsParams p;
  p.rf.preset = preset;
  return p;
}

TEST(ReceptiveFieldOriginal, FortyDegreesFromThePlaneMirroredBelowTheSkin) {
  const ReceptiveField rf(with_preset(RfPreset::Original));
  const double slope = 1.0 / std::tan(deg2rad(40.0));  // r < z / tan 40: 50 degrees from z
  EXPECT_NEAR(std::atan(slope), deg2rad(50.0), 1e-12);
  for (double z : {0.05, 0.1}) {  // beyond the near-skin cylinder, within the reach
    const double r = z * slope;
    EXPECT_TRUE(rf.contains(Vec3(r * (1 - 1e-9), 0, z))) << z;
    EXPECT_FALSE(rf.contains(Vec3(r * (1 + 1e-9), 0, z))) << z;
    EXPECT_TRUE(rf.contains(Vec3(0, 0.6 * r * (1 - 1e-9), -z * 0.6))) << z;  // the mirror
    EXPECT_FALSE(rf.contains(Vec3(0, 0.6 * r * (1 + 1e-9), -z * 0.6))) << z;
  }
}

TEST(ReceptiveFieldOriginal, NearSkinCylinderOfTwoBins) {
  PpsParams p = with_preset(RfPreset::Original);  // 20 bins over 0.3 m: 1.5 cm
  const ReceptiveField rf(p);
  const double h = 2 * p.d_bin_width();              // 3 cm
  const double r = h / std::tan(deg2rad(40.0));      // 3.58 cm
  EXPECT_NEAR(r, 0.0358, 5e-4);
  for (double z : {0.0, 0.01, -0.02, h, -h}) {
    EXPECT_TRUE(rf.contains(Vec3(r * (1 - 1e-9), 0, z))) << z;
    EXPECT_FALSE(rf.contains(Vec3(r * (1 + 1e-9), 0, z))) << z;
  }
  EXPECT_NEAR(rf.radius_at(0.0), r, 1e-12);  // about 7 cm wide at the skin
  EXPECT_NEAR(rf.radius_at(0.01), r, 1e-12);
  // Just above the cylinder the cone is as wide: the field has no step.
  EXPECT_NEAR(rf.radius_at(h + 1e-9), r, 1e-6);
  // Fewer bins, wider bins, a taller and wider cylinder.
  p.d_bins = 8;
  const ReceptiveField coarse(p);
  EXPECT_TRUE(coarse.contains(Vec3(0.08, 0, 0.02)));
  EXPECT_FALSE(rf.contains(Vec3(0.08, 0, 0.02)));
}

TEST(ReceptiveFieldOriginal, ReachFollowsTheDistanceRange) {
  PpsParams p = with_preset(RfPreset::Original);
  const ReceptiveField rf(p);
  EXPECT_TRUE(rf.contains(Vec3(0, 0, 0.2)));
  EXPECT_FALSE(rf.contains(Vec3(0, 0, 0.2 + 1e-9)));
  EXPECT_TRUE(rf.contains(Vec3(0, 0, -0.1)));
  EXPECT_FALSE(rf.contains(Vec3(0, 0, -0.1 - 1e-9)));
  EXPECT_DOUBLE_EQ(rf.height_above(), 0.2);
  EXPECT_DOUBLE_EQ(rf.depth_below(), 0.1);
  EXPECT_DOUBLE_EQ(rf.reach(), 0.2);
  // A 45 cm file: a field that reaches 45 cm.
  p.d_min = -0.05;
  p.d_max = 0.45;
  const ReceptiveField far(p);
  EXPECT_TRUE(far.contains(Vec3(0, 0, 0.44)));
  EXPECT_TRUE(far.contains(Vec3(0.2, 0, 0.3)));  // |p| = 0.36, inside the 50-degree cone
  EXPECT_FALSE(far.contains(Vec3(0, 0, -0.06)));
  EXPECT_DOUBLE_EQ(far.height_above(), 0.45);
  // The custom geometry does not matter.
  p.rf.half_angle = deg2rad(5);
  p.rf.extent = 0.05;
  EXPECT_TRUE(ReceptiveField(p).contains(Vec3(0.2, 0, 0.3)));
}

TEST(ReceptiveFieldOriginal, WiderThanTheCustomDefault) {
  const ReceptiveField original(with_preset(RfPreset::Original));
  const ReceptiveField custom(with_preset(RfPreset::Custom));
  EXPECT_GT(original.radius_at(0.0), 2 * custom.radius_at(0.0));
  EXPECT_GT(original.radius_at(0.1), custom.radius_at(0.1));
}

TEST(ReceptiveFieldLater, SquareSectionFiftyDegreesApexBelow) {
  const PpsParams p = with_preset(RfPreset::Later);
  const ReceptiveField rf(p);
  const double s = 0.0587;  // the apex below the skin: 7 cm half-width at the skin
  const double t = std::tan(deg2rad(50.0));
  EXPECT_NEAR(s * t, 0.07, 1e-4);
  for (double z : {0.0, 0.03}) {
    const double a = (z + (0.07 / t)) * t;
    const double a_below = (0.5 * z + (0.07 / t)) * t;
    EXPECT_NEAR(rf.radius_at(z), a, 1e-12) << z;
    // A square: the corner is in, the round section's rim beyond the side is out.
    EXPECT_TRUE(rf.contains(Vec3(a * (1 - 1e-9), a * (1 - 1e-9), z))) << z;
    EXPECT_FALSE(rf.contains(Vec3(a * (1 + 1e-9), 0, z))) << z;
    EXPECT_FALSE(rf.contains(Vec3(0, -a * (1 + 1e-9), z))) << z;
    // Mirrored below, with the apex above the skin.
    EXPECT_TRUE(rf.contains(Vec3(-a_below * (1 - 1e-9), 0, -0.5 * z))) << z;
    EXPECT_FALSE(rf.contains(Vec3(-a_below * (1 + 1e-9), 0, -0.5 * z))) << z;
  }
  // Bounded by the sphere about the apex through the end of the range.
  const double R = 0.2 + 0.07 / t;
  EXPECT_TRUE(rf.contains(Vec3(0, 0, 0.2)));
  EXPECT_FALSE(rf.contains(Vec3(0, 0, 0.2 + 1e-9)));
  const double z = 0.18, from_apex = z + 0.07 / t;
  const double rim = std::sqrt(R * R - from_apex * from_apex);
  EXPECT_TRUE(rf.contains(Vec3(rim * (1 - 1e-9), 0, z)));
  EXPECT_FALSE(rf.contains(Vec3(rim * (1 + 1e-9), 0, z)));
  EXPECT_GE(rf.reach(), Vec3(rim, 0, z).norm());
}

TEST(ReceptiveFieldLater, TestsTheCentreMovedDownByTheObjectsExtent) {
  const ReceptiveField rf(with_preset(RfPreset::Later));
  EXPECT_FALSE(rf.contains(Vec3(0, 0, 0.21)));
  EXPECT_TRUE(rf.contains(Vec3(0, 0, 0.21), 0.02));  // a 2 cm ball whose bottom is at 19 cm
  // The 2015 cone is tested on the centre; its reach (the D range) ends where the object's
  // near side leaves the range.
  const ReceptiveField original(with_preset(RfPreset::Original));
  EXPECT_TRUE(original.contains(Vec3(0, 0, 0.21), 0.02));
  EXPECT_FALSE(original.contains(Vec3(0, 0, 0.23), 0.02));
  EXPECT_FALSE(original.contains(Vec3(0.04, 0, 0.02), 0.02));  // outside the cylinder: centre
}

TEST(ReceptiveFieldPresets, EveryPointOfTheFieldIsWithinItsReach) {
  Rng rng(3);
  for (RfPreset preset : {RfPreset::Original, RfPreset::Later, RfPreset::Custom}) {
    const ReceptiveField rf(with_preset(preset));
    int inside = 0;
    for (int k = 0; k < 20000; ++k) {
      const Vec3 q(rng.uniform(-0.4, 0.4), rng.uniform(-0.4, 0.4), rng.uniform(-0.2, 0.4));
      if (!rf.contains(q)) continue;
      ++inside;
      EXPECT_LE(q.norm(), rf.reach() + 1e-12) << to_string(preset);
      EXPECT_LE(q.z(), rf.height_above() + 1e-12);
      EXPECT_GE(q.z(), -rf.depth_below() - 1e-12);
    }
    EXPECT_GT(inside, 100) << to_string(preset);
  }
}

// ---- distance to the real surface

TEST(MeasureObject, KnownSurfacesMeasureToTheNearestPoint) {
  const Vec3 taxel(0.1, 0.2, 0.3), n = Vec3(0, 0, 1);
  PerceivedObject cube;
  cube.surface = ObjectSurface::box(Vec3::Constant(0.03), Mat3::Identity());
  cube.radius = cube.surface.bounding_radius();
  // Resting on a face over the taxel, and off-centre under the same face.
  for (double dx : {0.0, 0.02}) {
    cube.position = taxel + Vec3(dx, 0, 0.03);
    EXPECT_NEAR(measure_object(taxel, n, cube, true).distance, 0.0, 1e-12) << dx;
  }
  // The bounding sphere would say the cube is 2.2 cm inside the skin.
  cube.position = taxel + Vec3(0, 0, 0.03);
  PerceivedObject as_ball = cube;
  as_ball.surface = ObjectSurface::point();
  EXPECT_NEAR(measure_object(taxel, n, as_ball, true).distance, 0.03 - cube.radius, 1e-12);
  // Hovering 5 cm above: D = 5 cm; beside the taxel: positive and the real gap.
  cube.position = taxel + Vec3(0, 0, 0.08);
  EXPECT_NEAR(measure_object(taxel, n, cube, true).distance, 0.05, 1e-12);
  cube.position = taxel + Vec3(0.07, 0, 0.0);
  EXPECT_NEAR(measure_object(taxel, n, cube, true).distance, 0.04, 1e-12);
  // Pressed 1 cm into the taxel: -1 cm.
  cube.position = taxel + Vec3(0, 0, 0.02);
  EXPECT_NEAR(measure_object(taxel, n, cube, true).distance, -0.01, 1e-12);
  // Not used: the centre.
  EXPECT_NEAR(measure_object(taxel, n, cube, false).distance, 0.02, 1e-12);
}

TEST(MeasureObject, RadiusOnlyKeepsTheLaterConvention) {
  PerceivedObject o;
  o.position = Vec3(0.05, 0, 0.03);
  o.radius = 0.02;
  const ObjectDisplacement m = measure_object(Vec3::Zero(), Vec3::UnitZ(), o, true);
  EXPECT_NEAR(m.distance, Vec3(0.05, 0, 0.01).norm(), 1e-12);  // z - radius
  o.surface = ObjectSurface::sphere(0.02);
  EXPECT_NEAR(measure_object(Vec3::Zero(), Vec3::UnitZ(), o, true).distance,
              o.position.norm() - 0.02, 1e-12);  // the sphere's nearest point
}

TEST(MeasureObject, ExtentTowardTheSkin) {
  PerceivedObject o;
  EXPECT_EQ(extent_toward_skin(o, Vec3::UnitZ(), true), 0.0);
  o.radius = 0.02;
  EXPECT_EQ(extent_toward_skin(o, Vec3::UnitZ(), true), 0.02);
  EXPECT_EQ(extent_toward_skin(o, Vec3::UnitZ(), false), 0.0);
  // A 6 cm cube standing on an edge reaches 3 sqrt(2) cm down.
  o.surface = ObjectSurface::box(Vec3::Constant(0.03),
                                 Eigen::AngleAxisd(kPi / 4, Vec3::UnitX()).toRotationMatrix());
  EXPECT_NEAR(extent_toward_skin(o, Vec3::UnitZ(), true), 0.03 * std::sqrt(2.0), 1e-12);
}


// ---- time to contact from the relative velocity

TEST(Observe, TimeToContactIsRelativeToTheMovingTaxel) {
  PerceivedObject still;  // a still object 10 cm in front of the taxel
  still.position = Vec3(0, 0, 0.1);
  const PpsParams p;
  // The arm moves away from it at 10 cm/s: the object recedes, TTC -1 s (not "never").
  const TaxelObservation away = observe(TaxelPose{}, still, p, Vec3(0, 0, -0.1));
  EXPECT_NEAR(away.ttc, -1.0, 1e-12);
  // Toward it: contact in 1 s, though the object itself does not move.
  EXPECT_NEAR(observe(TaxelPose{}, still, p, Vec3(0, 0, 0.1)).ttc, 1.0, 1e-12);
  // Without the taxel's velocity, a still object never arrives.
  EXPECT_TRUE(std::isinf(observe(TaxelPose{}, still, p).ttc));
  // An object carried along with the arm never arrives either.
  PerceivedObject carried = still;
  carried.velocity = Vec3(0, 0, -0.1);
  EXPECT_TRUE(std::isinf(observe(TaxelPose{}, carried, p, Vec3(0, 0, -0.1)).ttc));
  // D does not depend on the velocities.
  EXPECT_DOUBLE_EQ(away.distance, 0.1);
}

}  // namespace
}  // namespace periskin
