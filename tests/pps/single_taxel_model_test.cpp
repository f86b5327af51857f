#include "pps/single_taxel_model.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace periskin {
namespace {

double mean_f(const SingleTaxelResult& r, double lo, double hi) {
  double s = 0;
  int n = 0;
  for (std::size_t b = 0; b < r.bin_centres.size(); ++b)
    if (r.bin_centres[b] >= lo && r.bin_centres[b] <= hi) {
      s += r.mean_frequency[b];
      ++n;
    }
  return n ? s / n : 0.0;
}

TEST(SingleTaxelModel, DeterministicForASeed) {
  SingleTaxelConfig c;
  c.events = 200;
  c.trials = 2;
  const SingleTaxelResult a = run_single_taxel(c), b = run_single_taxel(c);
  ASSERT_EQ(a.trials.size(), 2u);
  for (int t = 0; t < 2; ++t) {
    EXPECT_EQ(a.trials[t].positive, b.trials[t].positive);
    EXPECT_EQ(a.trials[t].negative, b.trials[t].negative);
    EXPECT_EQ(a.trials[t].curve, b.trials[t].curve);
  }
  EXPECT_NE(a.trials[0].positive, a.trials[1].positive);  // trials are independent
  c.seed = 2;
  EXPECT_NE(run_single_taxel(c).trials[0].positive, a.trials[0].positive);
}

TEST(SingleTaxelModel, EventBookkeeping) {
  SingleTaxelConfig c;
  c.events = 300;
  const SingleTaxelTrial t = run_single_taxel(c).trials[0];
  EXPECT_EQ(t.fired, 300);
  EXPECT_LE(t.central_contacts, t.contacts);
  EXPECT_LE(t.contacts, t.fired);
  EXPECT_GT(t.central_contacts, 0);
  // With a 5 cm landing spread, about 8% land within 2 cm of the taxel (1 - exp(-0.08)).
  EXPECT_NEAR(t.central_contacts / 300.0, 1.0 - std::exp(-0.5 * 0.4 * 0.4), 0.05);
  c.count_contacts_only = true;
  const SingleTaxelTrial u = run_single_taxel(c).trials[0];
  EXPECT_EQ(u.contacts, 300);
  EXPECT_GT(u.fired, 300);
}

TEST(SingleTaxelModel, ContactIsLikelierNearTheSkin) {
  SingleTaxelConfig c;
  c.events = 1000;
  c.trials = 3;
  const SingleTaxelResult r = run_single_taxel(c);
  EXPECT_GT(mean_f(r, 0.0, 0.03), mean_f(r, 0.1, 0.2) + 0.3);
  // Without measurement errors nothing is seen below the skin.
  for (const auto& t : r.trials)
    for (std::size_t b = 0; b < r.bin_centres.size(); ++b)
      if (r.bin_centres[b] < -0.01) {
        EXPECT_EQ(t.positive[b] + t.negative[b], 0u);
      }
  const double peak = peak_position(r.grid, r.mean_curve);
  EXPECT_GT(peak, -0.01);
  EXPECT_LT(peak, 0.04);
  for (double v : r.mean_curve) {
    EXPECT_GE(v, 0.0);
    EXPECT_LE(v, 1.0);
  }
}

TEST(SingleTaxelModel, SystematicOffsetMovesThePeakWithIt) {
  for (double offset : {-0.08, 0.08}) {
    SingleTaxelConfig c;
    c.events = 1000;
    c.trials = 2;
    c.offset = offset;
    const SingleTaxelResult r = run_single_taxel(c);
    EXPECT_NEAR(peak_position(r.grid, r.mean_curve), offset, 0.03) << offset;
  }
}

// Fig. 7 as report.md checks it: with the experiments' own configurations, both peaks
// lie within one bin (1.5 cm) of the offset.
TEST(PaperConfigurations, Figure7PeaksWithinOneBinOfTheOffset) {
  int checked = 0;
  for (const PaperConfiguration& c : paper_configurations(1)) {
    if (c.figure != "7") continue;
    ++checked;
    const SingleTaxelResult r = run_single_taxel(c.config);
    EXPECT_NEAR(peak_position(r.grid, r.mean_curve), c.config.offset, 0.015) << c.key;
  }
  EXPECT_EQ(checked, 2);
}

// Fig. 6 with sigma = 4 bin widths, under the default normalisation (peak one): the
// paper's broad bump. It peaks at 1 near the skin, is over 8 cm wide at half its height,
// falls below 80% of its height at both ends of the range, and is smoother (less total
// variation) than the sigma = 0.25 curve of the same bins.
double total_variation(const std::vector<double>& y) {
  double v = 0;
  for (std::size_t i = 1; i < y.size(); ++i) v += std::abs(y[i] - y[i - 1]);
  return v;
}

TEST(PaperConfigurations, Figure6WithSigma4IsABroadBump) {
  EXPECT_EQ(PpsParams{}.normalisation, Normalisation::PeakOne);
  int checked = 0;
  for (const PaperConfiguration& c : paper_configurations(1)) {
    if (c.figure != "6" || c.config.sigma_bins != 4.0) continue;
    ++checked;
    EXPECT_EQ(c.config.pps.normalisation, PpsParams{}.normalisation) << c.key;
    const SingleTaxelResult r = run_single_taxel(c.config);
    const std::vector<double>& g = r.grid;
    const std::vector<double>& y = r.mean_curve;
    ASSERT_EQ(g.size(), y.size());
    const double peak = *std::max_element(y.begin(), y.end());
    EXPECT_NEAR(peak, 1.0, 0.05) << c.key;  // every trial's curve peaks at 1
    const double at = peak_position(g, y);
    EXPECT_GT(at, -0.02) << c.key;
    EXPECT_LT(at, 0.06) << c.key;
    double lo = 1e9, hi = -1e9;
    for (std::size_t i = 0; i < g.size(); ++i)
      if (y[i] >= 0.5 * peak) {
        lo = std::min(lo, g[i]);
        hi = std::max(hi, g[i]);
      }
    EXPECT_GT(hi - lo, 0.08) << c.key;
    EXPECT_LT(y.front(), 0.8 * peak) << c.key;
    EXPECT_LT(y.back(), 0.8 * peak) << c.key;
    SingleTaxelConfig narrow = c.config;
    narrow.sigma_bins = 0.25;
    EXPECT_LT(total_variation(y), total_variation(run_single_taxel(narrow).mean_curve)) << c.key;
  }
  EXPECT_EQ(checked, 2);
}

TEST(SingleTaxelModel, FewEventsSpreadMoreAcrossTrials) {
  SingleTaxelConfig many;
  many.events = 1000;
  many.trials = 6;
  SingleTaxelConfig few = many;
  few.events = 10;
  EXPECT_GT(mean_spread(run_single_taxel(few)), 2.0 * mean_spread(run_single_taxel(many)));
}

TEST(SingleTaxelModel, NoiseChangesTheCurveButNotTheTrajectories) {
  SingleTaxelConfig clean;
  clean.events = 400;
  SingleTaxelConfig noisy = clean;
  noisy.position_noise = 0.02;
  noisy.velocity_noise = 0.05;
  const SingleTaxelResult a = run_single_taxel(clean), b = run_single_taxel(noisy);
  EXPECT_EQ(a.trials[0].contacts, b.trials[0].contacts);  // same objects fired
  EXPECT_EQ(a.trials[0].central_contacts, b.trials[0].central_contacts);
  EXPECT_GT(rms_difference(a.mean_curve, b.mean_curve), 0.0);
  // Noise spreads samples below the skin.
  std::uint32_t below = 0;
  for (std::size_t k = 0; k < b.bin_centres.size(); ++k)
    if (b.bin_centres[k] < -0.01) below += b.trials[0].positive[k] + b.trials[0].negative[k];
  EXPECT_GT(below, 0u);
}

TEST(SingleTaxelModel, ProgressIsReportedPerTrial) {
  SingleTaxelConfig c;
  c.events = 5;
  c.trials = 4;
  std::vector<int> seen;
  run_single_taxel(c, [&](int done, int total) {
    EXPECT_EQ(total, 4);
    seen.push_back(done);
  });
  EXPECT_EQ(seen, (std::vector<int>{1, 2, 3, 4}));
}

TEST(SingleTaxelModel, BadConfigurationsNameTheField) {
  const auto field_of = [](SingleTaxelConfig c) -> std::string {
    try {
      c.validate();
    } catch (const Error& e) {
      return e.where().field;
    }
    return "";
  };
  SingleTaxelConfig c;
  EXPECT_EQ(field_of(c), "");
  c.events = 0;
  EXPECT_EQ(field_of(c), "experiment.events");
  c = {};
  c.position_noise = -0.1;
  EXPECT_EQ(field_of(c), "experiment.pos_noise");
  c = {};
  c.sigma_bins = std::nan("");
  EXPECT_EQ(field_of(c), "experiment.sigma");
  c = {};
  c.speed_max = 0.01;  // below speed_min
  EXPECT_EQ(field_of(c), "experiment.speed_max");
  c = {};
  c.bins = 5000;
  EXPECT_EQ(field_of(c), "experiment.bins");
  c = {};
  c.pps.sample_step = -1;
  EXPECT_EQ(field_of(c), "pps.sample_step");
  EXPECT_THROW(run_single_taxel(c), Error);
}

TEST(CurveChecks, PeakRmsSpread) {
  const std::vector<double> grid = {0, 1, 2, 3};
  EXPECT_EQ(peak_position(grid, {0.1, 0.5, 0.5, 0.2}), 1.0);  // the first maximum
  EXPECT_TRUE(std::isnan(peak_position(grid, {1.0})));
  EXPECT_DOUBLE_EQ(rms_difference({0, 0, 0, 0}, {1, 1, -1, -1}), 1.0);
  EXPECT_DOUBLE_EQ(rms_difference({1, 2}, {1, 2}), 0.0);
  EXPECT_TRUE(std::isnan(rms_difference({1}, {1, 2})));
  SingleTaxelResult r;
  r.std_curve = {0.1, 0.3};
  EXPECT_DOUBLE_EQ(mean_spread(r), 0.2);
  EXPECT_DOUBLE_EQ(max_spread(r), 0.3);
}

TEST(PaperConfigurations, CoverFigures678) {
  const auto cs = paper_configurations(1);
  std::vector<std::string> keys;
  for (const auto& c : cs) {
    keys.push_back(c.key);
    EXPECT_NO_THROW(c.config.validate()) << c.key;
  }
  EXPECT_EQ(keys, (std::vector<std::string>{
                      "fig6_bins8_sigma4", "fig6_bins8_sigma0.25", "fig6_bins48_sigma4",
                      "fig6_bins48_sigma0.25", "fig7_offset_minus8cm",
                      "fig7_offset_minus8cm_original_rf", "fig7_offset_plus8cm",
                      "fig7_offset_plus8cm_original_rf", "fig8a_1000_events", "fig8b_10_events",
                      "fig8c_1000_events_noise"}));
  EXPECT_EQ(cs[0].config.events, 100);
  EXPECT_EQ(cs[2].config.bins, 48);
  EXPECT_EQ(cs[1].config.sigma_bins, 0.25);
  EXPECT_EQ(cs[4].config.offset, -0.08);
  EXPECT_EQ(cs[5].config.pps.rf.preset, RfPreset::Original);
  EXPECT_EQ(cs[8].config.trials, 10);
  EXPECT_EQ(cs[9].config.events, 10);
  EXPECT_EQ(cs[10].config.position_noise, 0.02);
  EXPECT_EQ(cs[10].config.velocity_noise, 0.05);
  EXPECT_EQ(cs[10].config.seed, cs[8].config.seed);  // 8c = 8a's trajectories plus noise
  for (const auto& c : cs) EXPECT_EQ(c.config.pps.normalisation, Normalisation::PeakOne) << c.key;
}

}  // namespace
}  // namespace periskin
