// The line records both representation readers are built on: typed values, located
// errors, keys given once per block.
#include "core/line_record.h"

#include <gtest/gtest.h>

#include <functional>

#include "core/error.h"
#include "support/test_support.h"

namespace periskin {
namespace {

using testing::error_of;

TEST(LineRecord, ReadsTypedValues) {
  const TextScanner sc("d_bins 8\nname l_hand\next (-0.1 0.2)\nids (3 -1 15)\n7 (1 2) (3 4)\n",
                       "f.pps");
  const auto& L = sc.lines();
  EXPECT_EQ(LineRecord(sc, L[0], "p.d_bins").integer(1, 100), 8);
  EXPECT_EQ(LineRecord(sc, L[1], "p.name").word(), "l_hand");
  std::size_t i = 1;
  EXPECT_EQ(LineRecord(sc, L[2], "p.ext").numbers(i, "p.ext"), (std::vector<double>{-0.1, 0.2}));
  EXPECT_EQ(i, 5u);
  i = 1;
  EXPECT_EQ(LineRecord(sc, L[3], "p.ids").integers(i, -1, 100, "p.ids"),
            (std::vector<long long>{3, -1, 15}));
  const LineRecord taxel(sc, L[4], "p.taxel");
  i = 1;
  EXPECT_EQ(taxel.counts(i, "pos"), (std::vector<std::uint32_t>{1, 2}));
  EXPECT_EQ(taxel.counts(i, "neg"), (std::vector<std::uint32_t>{3, 4}));
  EXPECT_NO_THROW(taxel.expect_end(i, "the counts"));
}

TEST(LineRecord, ErrorsNameTheTokenAndTheField) {
  const TextScanner sc("d_bins 8 9\nd_bins x\nd_bins 2.5\nd_bins 900\nc (1 2\nc (1 -2)\n", "g.pps");
  const auto& L = sc.lines();
  Error e = error_of([&] { LineRecord(sc, L[0], "p.d_bins").integer(1, 100); });
  EXPECT_STREQ(e.what(), "g.pps:1:10: p.d_bins: 'd_bins' takes 1 value(s), got 2");
  e = error_of([&] { LineRecord(sc, L[1], "p.d_bins").integer(1, 100); });
  EXPECT_EQ(e.where().column, 8);
  EXPECT_NE(e.message().find("whole number"), std::string::npos);
  e = error_of([&] { LineRecord(sc, L[2], "p.d_bins").integer(1, 100); });
  EXPECT_NE(e.message().find("whole number"), std::string::npos);
  e = error_of([&] { LineRecord(sc, L[3], "p.d_bins").integer(1, 100); });
  EXPECT_EQ(e.message(), "900 is out of [1, 100]");
  std::size_t i = 1;
  e = error_of([&] { LineRecord(sc, L[4], "p.c").counts(i, "p.c"); });
  EXPECT_EQ(e.where().line, 5);
  EXPECT_NE(e.message().find("never closed"), std::string::npos);
  i = 1;
  e = error_of([&] { LineRecord(sc, L[5], "p.c").counts(i, "p.c"); });
  EXPECT_EQ(e.where().column, 6);  // the -2
}

TEST(KeyLines, AKeyGivenTwiceNamesItsFirstLine) {
  const TextScanner sc("d_bins 8\nsigma 1\nd_bins 9\n", "k.pps");
  KeyLines keys("part");
  keys.add(LineRecord(sc, sc.lines()[0], "p.d_bins"));
  keys.add(LineRecord(sc, sc.lines()[1], "p.sigma"));
  EXPECT_TRUE(keys.has("sigma"));
  EXPECT_EQ(keys.line("d_bins")->number, 1);
  EXPECT_EQ(keys.line("absent"), nullptr);
  const Error e = error_of([&] { keys.add(LineRecord(sc, sc.lines()[2], "p.d_bins")); });
  EXPECT_STREQ(e.what(),
               "k.pps:3:1: p.d_bins: 'd_bins' is given twice in this part (first on line 1)");
}

}  // namespace
}  // namespace periskin
