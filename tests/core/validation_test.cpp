// The one error format of every check: "file:line:col: field: what".
#include "core/validation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "support/test_support.h"

namespace periskin {
namespace {

using testing::error_of;

TEST(Interval, EndsAreOpenOrClosed) {
  EXPECT_TRUE(Interval::closed(0, 1).contains(0));
  EXPECT_TRUE(Interval::closed(0, 1).contains(1));
  EXPECT_FALSE(Interval::above(0, 1).contains(0));
  EXPECT_TRUE(Interval::above(0, 1).contains(1));
  EXPECT_FALSE(Interval::below(0, 1).contains(1));
  EXPECT_FALSE(Interval::closed(0, 1).contains(std::nan("")));
  EXPECT_EQ(Interval::closed(0, 1).to_string(), "[0, 1]");
  EXPECT_EQ(Interval::above(0, 600).to_string(), "(0, 600]");
  EXPECT_EQ(Interval::below(0.5, 1e-3).to_string(), "[0.5, 0.001)");
}

TEST(FieldCheck, NamesTheFullFieldAndTheRange) {
  const FieldCheck check("control");
  const Error e = error_of([&] { check.in_range("speed", 3.0, Interval::above(0, 1), "m/s"); });
  EXPECT_EQ(e.where().field, "control.speed");
  EXPECT_EQ(e.message(), "must be in (0, 1] m/s, got 3");
  EXPECT_STREQ(e.what(), "control.speed: must be in (0, 1] m/s, got 3");
  EXPECT_NO_THROW(check.in_range("speed", 0.1, Interval::above(0, 1), "m/s"));
}

TEST(FieldCheck, CarriesTheFileLocation) {
  const FieldCheck check("pps", {"scene.toml", 12, 5, "replaced"});
  const Error e = error_of([&] { check.count("d_bins", 4096, 1, 200); });
  EXPECT_STREQ(e.what(), "scene.toml:12:5: pps.d_bins: must be in [1, 200], got 4096");
}

TEST(FieldCheck, NestedTablesJoinTheirPaths) {
  const FieldCheck gaze = FieldCheck("control").nested("gaze");
  EXPECT_EQ(gaze.path("reach_radius"), "control.gaze.reach_radius");
  EXPECT_EQ(gaze.path(""), "control.gaze");
  EXPECT_EQ(FieldCheck().path("x"), "x");
}

TEST(FieldCheck, NonFiniteValuesAreRefusedByEveryCheck) {
  const FieldCheck check("p");
  EXPECT_THROW(check.finite("a", std::nan("")), Error);
  EXPECT_THROW(check.finite("v", Vec3(0, INFINITY, 0)), Error);
  EXPECT_THROW(check.in_range("a", INFINITY, Interval::closed(-INFINITY, INFINITY)), Error);
  EXPECT_THROW(check.in_range("a", std::nan(""), Interval::closed(0, 1)), Error);
  EXPECT_NO_THROW(check.finite("a", 1e308));
}

TEST(FieldCheck, RequireAndFailThrowWithTheField) {
  const FieldCheck check("physics");
  EXPECT_NO_THROW(check.require(true, "gravity", "unused"));
  const Error e = error_of([&] { check.require(false, "gravity", "is absurd"); });
  EXPECT_STREQ(e.what(), "physics.gravity: is absurd");
}

TEST(FormatNumber, IsTheShortestTextThatReadsBack) {
  EXPECT_EQ(format_number(0.2), "0.2");
  EXPECT_EQ(format_number(20.0), "20");
  EXPECT_EQ(format_number(1e-5), "1e-05");
  EXPECT_EQ(std::stod(format_number(0.1 + 0.2)), 0.1 + 0.2);
}

}  // namespace
}  // namespace periskin
