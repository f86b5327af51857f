// The oracle: ground truth through an error model (camera rate, noise, offset,
// radius known or not, range), and its parameters' checks.
#include "perception/oracle_perception.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/error.h"

namespace periskin {
namespace {

std::vector<TrueObject> one_ball() {
  return {{7, Vec3(0.3, -0.1, 0.2), Vec3(-0.1, 0.0, 0.05), 0.02}};
}

TEST(OracleParams, DefaultsAreValid) {
  EXPECT_NO_THROW(OracleParams{}.validate());
}

TEST(OracleParams, EachBadFieldIsNamed) {
  struct Case {
    void (*spoil)(OracleParams&);
    const char* field;
  };
  const Case cases[] = {
      {[](OracleParams& p) { p.rate = 0.5; }, "perception.rate"},
      {[](OracleParams& p) { p.rate = std::nan(""); }, "perception.rate"},
      {[](OracleParams& p) { p.position_noise = -0.01; }, "perception.position_noise"},
      {[](OracleParams& p) { p.velocity_noise = 11; }, "perception.velocity_noise"},
      {[](OracleParams& p) { p.offset = Vec3(2, 0, 0); }, "perception.offset"},
      {[](OracleParams& p) { p.offset = Vec3(INFINITY, 0, 0); }, "perception.offset"},
      {[](OracleParams& p) { p.max_range = 0; }, "perception.max_range"},
  };
  for (const Case& c : cases) {
    OracleParams p;
    c.spoil(p);
    try {
      p.validate();
      ADD_FAILURE() << c.field << " accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.where().field, c.field) << e.what();
    }
  }
  EXPECT_THROW(OraclePerception(OracleParams{0.0}), Error);  // the constructor checks too
}

TEST(OraclePerception, WithoutErrorsItReportsTheTruthAtTheCameraRate) {
  OraclePerception p;  // 30 Hz
  Rng rng(1);
  const auto truth = one_ball();
  p.update(0.0, truth, rng);
  ASSERT_EQ(p.objects().size(), 1u);
  const TrackedObject& o = p.objects()[0];
  EXPECT_EQ(o.id, 7);
  EXPECT_EQ(o.position, truth[0].position);
  EXPECT_EQ(o.velocity, truth[0].velocity);
  EXPECT_EQ(o.radius, 0.02);
  EXPECT_EQ(o.stamp, 0.0);
  // Until the next frame (1/30 s), nothing new is reported: the stamp stays.
  std::vector<TrueObject> moved = truth;
  moved[0].position.x() += 0.1;
  p.update(0.02, moved, rng);
  EXPECT_EQ(p.objects()[0].stamp, 0.0);
  EXPECT_EQ(p.objects()[0].position, truth[0].position);
  p.update(1.0 / 30.0, moved, rng);
  EXPECT_NEAR(p.objects()[0].stamp, 1.0 / 30.0, 1e-12);
  EXPECT_EQ(p.objects()[0].position, moved[0].position);
}

TEST(OraclePerception, TheCameraClockDoesNotDriftWithTheTick) {
  OracleParams params;
  params.rate = 30;
  OraclePerception p(params);
  Rng rng(1);
  int frames = 0;
  double last = -1;
  for (int tick = 0; tick <= 3000; ++tick) {  // 3 s of 1 ms ticks
    p.update(tick * 0.001, one_ball(), rng);
    if (p.objects()[0].stamp != last) {
      ++frames;
      last = p.objects()[0].stamp;
    }
  }
  EXPECT_EQ(frames, 91);  // t = 0, 1/30, ..., 3.0
}

TEST(OraclePerception, OffsetAndRadiusFollowTheErrorModel) {
  OracleParams params;
  params.offset = Vec3(0.0, 0.0, -0.05);
  params.radius_known = false;
  OraclePerception p(params);
  Rng rng(1);
  p.update(0.0, one_ball(), rng);
  EXPECT_NEAR((p.objects()[0].position - one_ball()[0].position).z(), -0.05, 1e-15);
  EXPECT_EQ(p.objects()[0].radius, -1.0);  // as the original code reported it
}

TEST(OraclePerception, NoiseHasTheStatedSpreadAndIsDeterministic) {
  OracleParams params;
  params.rate = 1000;
  params.position_noise = 0.01;
  params.velocity_noise = 0.2;
  OraclePerception a(params), b(params);
  Rng ra(42), rb(42);
  double sum = 0, sum2 = 0, vsum2 = 0;
  const int n = 4000;
  for (int k = 0; k < n; ++k) {
    const double t = k * 0.001;
    a.update(t, one_ball(), ra);
    b.update(t, one_ball(), rb);
    ASSERT_EQ(a.objects()[0].position, b.objects()[0].position);  // same seed, same errors
    const double e = a.objects()[0].position.x() - one_ball()[0].position.x();
    sum += e;
    sum2 += e * e;
    const double ve = a.objects()[0].velocity.y() - one_ball()[0].velocity.y();
    vsum2 += ve * ve;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.001);
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.01, 0.001);
  EXPECT_NEAR(std::sqrt(vsum2 / n), 0.2, 0.02);
}

TEST(OraclePerception, ObjectsOutOfRangeOrNotFiniteAreNotSeen) {
  OraclePerception p;  // max_range 3 m
  Rng rng(1);
  std::vector<TrueObject> truth = one_ball();
  truth.push_back({8, Vec3(3.5, 0, 0), Vec3::Zero(), 0.02});
  truth.push_back({9, Vec3(NAN, 0, 0), Vec3::Zero(), 0.02});
  truth.push_back({10, Vec3(0.2, 0, 0), Vec3(0, INFINITY, 0), 0.02});
  p.update(0.0, truth, rng);
  ASSERT_EQ(p.objects().size(), 1u);
  EXPECT_EQ(p.objects()[0].id, 7);
  EXPECT_EQ(p.name(), "oracle");
}

std::vector<TrueObject> one_cube() {
  const ObjectSurface cube = ObjectSurface::box(Vec3::Constant(0.02), Mat3::Identity());
  return {TrueObject(4, Vec3(0.1, 0.2, 0.3), Vec3(0, 0, -0.1), cube.bounding_radius(), cube)};
}

TEST(OraclePerception, ReportsTheShapeWhenItIsKnown) {
  OraclePerception oracle;
  Rng rng(1);
  oracle.update(0.0, one_cube(), rng);
  ASSERT_EQ(oracle.objects().size(), 1u);
  const TrackedObject& o = oracle.objects()[0];
  EXPECT_EQ(o.id, 4);
  EXPECT_EQ(o.surface.kind, ObjectSurface::Kind::Box);
  EXPECT_NEAR(o.radius, 0.02 * std::sqrt(3.0), 1e-12);
}

TEST(OraclePerception, RadiusOnlyOrNothing) {
  OracleParams p;
  p.shape_known = false;
  Rng rng(1);
  OraclePerception radius_only(p);
  radius_only.update(0.0, one_cube(), rng);
  EXPECT_FALSE(radius_only.objects()[0].surface.known());
  EXPECT_GT(radius_only.objects()[0].radius, 0.0);
  p.shape_known = true;
  p.radius_known = false;  // as the original's visual events: radius -1, no shape
  OraclePerception nothing(p);
  nothing.update(0.0, one_cube(), rng);
  EXPECT_FALSE(nothing.objects()[0].surface.known());
  EXPECT_EQ(nothing.objects()[0].radius, -1.0);
}

}  // namespace
}  // namespace periskin
