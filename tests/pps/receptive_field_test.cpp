#include "pps/receptive_field.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/rng.h"

namespace periskin {
namespace {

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
  const ReceptiveField rf(p);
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
  const ReceptiveField cyl(p);
  EXPECT_TRUE(cyl.contains(Vec3(at_skin * (1 - 1e-12), 0, -0.05)));
  EXPECT_FALSE(cyl.contains(Vec3(at_skin * (1 + 1e-9), 0, -0.05)));
  EXPECT_TRUE(cyl.contains(Vec3(0, 0, -p.depth)));
  EXPECT_FALSE(cyl.contains(Vec3(0, 0, -p.depth * (1 + 1e-12))));
  EXPECT_DOUBLE_EQ(cyl.radius_at(-0.05), at_skin);

  p.below_skin = BelowSkin::Mirrored;
  const ReceptiveField mir(p);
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
  const ReceptiveField rf(p);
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
  EXPECT_TRUE(ReceptiveField(cone).contains(Vec3(0.5 * (sphere_r + cone_r), 0, h)));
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

}  // namespace
}  // namespace periskin
