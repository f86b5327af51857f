#include "pps/text_support.h"

#include <gtest/gtest.h>

#include <cstdlib>

namespace periskin {
namespace {

TEST(TextSupport, FormatNumberReadsBackExactly) {
  for (double v : {0.2, -0.1, 0.015, 1e-5, 3.0, 0.1 + 0.2, 1.0 / 3.0, -0.0, 123456.789}) {
    const std::string s = pps_text::format_number(v);
    EXPECT_EQ(std::strtod(s.c_str(), nullptr), v) << s;
  }
  EXPECT_EQ(pps_text::format_number(0.2), "0.2");
  EXPECT_EQ(pps_text::format_number(20.0), "20");
}

TEST(TextSupport, CountListsAcceptWholeNonNegativeNumbersOnly) {
  const TextScanner sc("h (1 2 3)\nh (1 -2)\nh (1 2.5)\nh (1 x)\nh (1 2\nh (4294967296)\n",
                       "f.ini");
  const auto& L = sc.lines();
  std::size_t i = 1;
  EXPECT_EQ(pps_text::read_count_list(sc, L[0], i, "h"), (std::vector<std::uint32_t>{1, 2, 3}));
  EXPECT_EQ(i, 6u);  // past ')'
  for (int k = 1; k <= 5; ++k) {
    std::size_t j = 1;
    try {
      pps_text::read_count_list(sc, L[k], j, "h");
      ADD_FAILURE() << "line " << k + 1 << " accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.where().line, k + 1);
      EXPECT_EQ(e.where().file, "f.ini");
      EXPECT_GT(e.where().column, 0);
    }
  }
}

TEST(TextSupport, FormatLists) {
  EXPECT_EQ(pps_text::format_counts({1, 20, 3}), "(1 20 3)");
  EXPECT_EQ(pps_text::format_ints({-1, 3}, "\t"), "(-1\t3)");
  EXPECT_EQ(pps_text::format_list({-0.1, 0.2}), "(-0.1 0.2)");
  EXPECT_EQ(pps_text::format_counts({}), "()");
}

}  // namespace
}  // namespace periskin
