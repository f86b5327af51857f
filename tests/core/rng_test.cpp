#include "core/rng.h"

#include <gtest/gtest.h>

#include <cmath>

namespace periskin {

TEST(Rng, SameSeedSameSequence) {
  Rng a(42), b(42), c(43);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const auto x = a.next_u64();
    EXPECT_EQ(x, b.next_u64());
    differs |= x != c.next_u64();
  }
  EXPECT_TRUE(differs);
}

TEST(Rng, UniformAndGaussianMoments) {
  Rng r(7);
  const int n = 200000;
  double su = 0, sg = 0, sg2 = 0;
  for (int i = 0; i < n; ++i) {
    const double u = r.uniform(5, 15);
    ASSERT_GE(u, 5);
    ASSERT_LT(u, 15);
    su += u;
    const double g = r.gaussian(1.0, 2.0);
    sg += g;
    sg2 += g * g;
  }
  EXPECT_NEAR(su / n, 10.0, 0.05);
  const double mean = sg / n;
  EXPECT_NEAR(mean, 1.0, 0.02);
  EXPECT_NEAR(std::sqrt(sg2 / n - mean * mean), 2.0, 0.02);
}

TEST(Rng, UniformIntCoversInclusiveRange) {
  Rng r(3);
  int seen[4] = {0, 0, 0, 0};
  for (int i = 0; i < 1000; ++i) {
    const int v = r.uniform_int(0, 3);
    ASSERT_GE(v, 0);
    ASSERT_LE(v, 3);
    ++seen[v];
  }
  for (int s : seen) EXPECT_GT(s, 150);
}

TEST(Rng, ForksAreDeterministicAndIndependent) {
  Rng base(11);
  Rng f1 = base.fork(1), f1b = base.fork(1), f2 = base.fork(2);
  const auto x = f1.next_u64();
  EXPECT_EQ(x, f1b.next_u64());
  EXPECT_NE(x, f2.next_u64());
}

}  // namespace periskin
