#include "pps/params.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

namespace periskin {
namespace {

TEST(PpsParams, DefaultsArePapersAndValidate) {
  const PpsParams p;
  EXPECT_NO_THROW(p.validate());
  EXPECT_EQ(p.modality, Modality::D1);
  EXPECT_DOUBLE_EQ(p.d_min, -0.10);
  EXPECT_DOUBLE_EQ(p.d_max, 0.20);
  EXPECT_EQ(p.d_bins, 20);
  EXPECT_NEAR(p.d_bin_width(), 0.015, 1e-15);
  EXPECT_NEAR(rad2deg(p.rf.half_angle), 40.0, 1e-12);
  EXPECT_DOUBLE_EQ(p.rf.extent, 0.20);
  EXPECT_DOUBLE_EQ(p.buffer_length, 3.0);
  EXPECT_DOUBLE_EQ(p.sample_step, 0.05);
  EXPECT_DOUBLE_EQ(p.threshold, 0.4);
  EXPECT_EQ(p.bin_count(), 20);  // 1D ignores the TTC bins
  // The 2015 code's setting: its field on the triangle centres, the curve
  // divided by its own peak, smoothed with one bin width, no bin left out.
  EXPECT_EQ(p.rf.preset, RfPreset::Original);
  EXPECT_EQ(p.fields, TaxelFields::Virtual);
  EXPECT_EQ(p.normalisation, Normalisation::PeakOne);
  EXPECT_DOUBLE_EQ(p.sigma_bins, 1.0);
  EXPECT_EQ(p.min_bin_samples, 0);
}

TEST(PpsParams, TwoDimensionalDefaults) {
  const PpsParams p = PpsParams::two_dimensional();
  EXPECT_NO_THROW(p.validate());
  EXPECT_EQ(p.modality, Modality::D2);
  EXPECT_EQ(p.d_bins, 8);
  EXPECT_EQ(p.ttc_bins, 4);
  EXPECT_EQ(p.bin_count(), 32);
  EXPECT_DOUBLE_EQ(p.ttc_min, 0.0);
  EXPECT_DOUBLE_EQ(p.ttc_max, 1.2);
}

struct BadCase {
  const char* field;
  std::function<void(PpsParams&)> spoil;
};

TEST(PpsParams, AbsurdValuesAreRejectedNamingTheField) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<BadCase> cases = {
      {"pps.rf.half_angle", [](PpsParams& p) { p.rf.half_angle = 0.0; }},
      {"pps.rf.half_angle", [](PpsParams& p) { p.rf.half_angle = deg2rad(90.0); }},
      {"pps.rf.half_angle", [&](PpsParams& p) { p.rf.half_angle = nan; }},
      {"pps.rf.apex_offset", [](PpsParams& p) { p.rf.apex_offset = -0.01; }},
      {"pps.rf.extent", [](PpsParams& p) { p.rf.extent = 0.0; }},
      {"pps.rf.extent", [](PpsParams& p) { p.rf.extent = 20.0; }},
      {"pps.rf.depth", [](PpsParams& p) { p.rf.depth = -1.0; }},
      {"pps.d_min", [](PpsParams& p) { p.d_min = 0.3; }},
      {"pps.d_max", [](PpsParams& p) { p.d_max = std::numeric_limits<double>::infinity(); }},
      {"pps.d_bins", [](PpsParams& p) { p.d_bins = 0; }},
      {"pps.d_bins", [](PpsParams& p) { p.d_bins = 100000; }},
      {"pps.sigma_bins", [](PpsParams& p) { p.sigma_bins = 0.0; }},
      {"pps.sigma_bins", [](PpsParams& p) { p.sigma_bins = -1.0; }},
      {"pps.min_bin_samples", [](PpsParams& p) { p.min_bin_samples = -1; }},
      {"pps.buffer_length", [](PpsParams& p) { p.buffer_length = 0.0; }},
      {"pps.sample_step", [](PpsParams& p) { p.sample_step = 5.0; }},
      {"pps.sample_step", [](PpsParams& p) { p.sample_step = 0.0; }},
      {"pps.idle_clear", [](PpsParams& p) { p.idle_clear = -2.0; }},
      {"pps.threshold", [](PpsParams& p) { p.threshold = 1.5; }},
      {"pps.ttc_bins",
       [](PpsParams& p) {
         p.modality = Modality::D2;
         p.ttc_bins = 0;
       }},
      {"pps.ttc_min",
       [](PpsParams& p) {
         p.modality = Modality::D2;
         p.ttc_min = 2.0;
       }},
  };
  for (const auto& c : cases) {
    PpsParams p;
    c.spoil(p);
    try {
      p.validate();
      ADD_FAILURE() << c.field << " was accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.where().field, c.field) << e.what();
    }
  }
}

TEST(PpsParams, TtcRangeIsOnlyCheckedIn2D) {
  PpsParams p;
  p.ttc_bins = 0;  // unused by the 1D modality
  EXPECT_NO_THROW(p.validate());
}

TEST(PpsParams, ValidationErrorCarriesTheFileLocation) {
  PpsParams p;
  p.d_bins = -3;
  try {
    p.validate({"scene.toml", 12, 5, "ignored"});
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.where().file, "scene.toml");
    EXPECT_EQ(e.where().line, 12);
    EXPECT_EQ(e.where().field, "pps.d_bins");
    EXPECT_NE(std::string(e.what()).find("scene.toml:12:5"), std::string::npos);
  }
}

TEST(PpsParams, EnumNamesRoundTrip) {
  for (Modality m : {Modality::D1, Modality::D2}) EXPECT_EQ(modality_from_string(to_string(m)), m);
  for (RfShape s : {RfShape::Cone, RfShape::SphericalSector})
    EXPECT_EQ(rf_shape_from_string(to_string(s)), s);
  for (Normalisation n : {Normalisation::Probability, Normalisation::PeakOne})
    EXPECT_EQ(normalisation_from_string(to_string(n)), n);
  for (BelowSkin b : {BelowSkin::Cylinder, BelowSkin::Mirrored})
    EXPECT_EQ(below_skin_from_string(to_string(b)), b);
  EXPECT_FALSE(modality_from_string("3D"));
  EXPECT_FALSE(rf_shape_from_string("pyramid"));
  EXPECT_FALSE(normalisation_from_string(""));
  EXPECT_FALSE(below_skin_from_string("sphere"));
}

}  // namespace
}  // namespace periskin

namespace periskin {
namespace {

TEST(PpsParams, LayoutIsTheBinsAndNothingElse) {
  PpsParams a;
  PpsParams b = a;
  b.sigma_bins = 3;
  b.rf.half_angle = deg2rad(30);
  b.threshold = 0.2;
  b.ttc_bins = 9;  // unused in 1D
  EXPECT_TRUE(a.same_layout(b));
  b.d_bins = 10;
  EXPECT_FALSE(a.same_layout(b));
  EXPECT_FALSE(a.same_layout(PpsParams::two_dimensional()));

  const PpsParams c = b.with_layout_of(PpsParams::two_dimensional());
  EXPECT_EQ(c.modality, Modality::D2);
  EXPECT_EQ(c.d_bins, 8);
  EXPECT_EQ(c.ttc_bins, 4);
  EXPECT_DOUBLE_EQ(c.sigma_bins, 3);  // everything else is kept
  EXPECT_DOUBLE_EQ(c.threshold, 0.2);
  EXPECT_TRUE(c.same_layout(PpsParams::two_dimensional()));
}

TEST(PpsParams, CountsThatDriveMemoryAndTimeAreCapped) {
  // A scene with 1,000 D bins and a small sigma once took 3.5 GB and hung.
  PpsParams p;
  p.d_bins = 200;
  EXPECT_NO_THROW(p.validate());
  p.d_bins = 201;
  EXPECT_THROW(p.validate(), Error);
  PpsParams q = PpsParams::two_dimensional();
  q.d_bins = 64;
  q.ttc_bins = 64;
  EXPECT_NO_THROW(q.validate());
  q.ttc_bins = 65;
  EXPECT_THROW(q.validate(), Error);
  PpsParams r;
  r.sample_step = 0.0001;  // 30,000 samples per buffer
  EXPECT_THROW(r.validate(), Error);
}

TEST(PpsParams, ZeroWidthBinsAreRefused) {
  PpsParams p;
  p.d_min = 0.0;
  p.d_max = 4.9e-324;
  try {
    p.validate();
    FAIL() << "accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.where().field, "pps.d_bins");
    EXPECT_NE(e.message().find("wide"), std::string::npos) << e.what();
  }
  PpsParams q = PpsParams::two_dimensional();
  q.ttc_max = q.ttc_min + 1e-9;
  EXPECT_THROW(q.validate(), Error);
}

}  // namespace
}  // namespace periskin
