// TaxelProbes: the records the live plots and the CSV logs read (sim/probes.h).
#include "sim/probes.h"

#include <gtest/gtest.h>

namespace periskin {
namespace {

const TaxelRef kA{SkinPartId::LeftForearm, 207};
const TaxelRef kB{SkinPartId::RightHand, 101};

TEST(TaxelProbes, AddsEachTaxelOnceAndRemovesIt) {
  TaxelProbes p;
  EXPECT_EQ(p.add(kA), 0u);
  EXPECT_EQ(p.add(kB), 1u);
  EXPECT_EQ(p.add(kA), 0u) << "no duplicate";
  EXPECT_EQ(p.size(), 2u);
  p.record(1, ProbeSample{0.5, 0.02, 0.3, 0});
  EXPECT_TRUE(p.remove(kA));
  EXPECT_FALSE(p.remove(kA));
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p.taxels()[0], kB);
  ASSERT_EQ(p.samples(0).size(), 1u) << "the samples go with their taxel";
  EXPECT_DOUBLE_EQ(p.samples(0)[0].activation, 0.3);
  p.clear();
  EXPECT_EQ(p.size(), 0u);
}

TEST(TaxelProbes, RecordsOnAFixedClock) {
  TaxelProbes p(0.01);
  EXPECT_DOUBLE_EQ(p.period(), 0.01);
  EXPECT_TRUE(p.due(0.0));
  p.advance(0.0);
  EXPECT_FALSE(p.due(0.009));
  EXPECT_TRUE(p.due(0.01));
  // A late record keeps the clock: the next is due at the next multiple of the period.
  p.advance(0.0137);
  EXPECT_FALSE(p.due(0.0199));
  EXPECT_TRUE(p.due(0.02));
  p.reset_time();
  EXPECT_TRUE(p.due(0.0));
}

TEST(TaxelProbes, KeepsTheMostRecentSamplesUpToItsCapacity) {
  TaxelProbes p(0.01, 3);
  p.add(kA);
  for (int i = 0; i < 5; ++i) p.record(0, ProbeSample{0.01 * i, 0, 0, 0});
  ASSERT_EQ(p.samples(0).size(), 3u);
  EXPECT_DOUBLE_EQ(p.samples(0).front().time, 0.02);
  EXPECT_DOUBLE_EQ(p.samples(0).back().time, 0.04);
  EXPECT_TRUE(std::isnan(ProbeSample{}.distance)) << "no object: no distance";
}

}  // namespace
}  // namespace periskin
