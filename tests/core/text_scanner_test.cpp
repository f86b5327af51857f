#include "core/text_scanner.h"

#include <gtest/gtest.h>

namespace periskin {

TEST(TextScanner, TokenizesWordsNumbersListsAndStrings) {
  TextScanner sc("name l_forearm\n\tbinsNum (20 1)  # comment\n\"a b\" -1.5e-2\r\n", "f.ini");
  const auto& L = sc.lines();
  ASSERT_GE(L.size(), 3u);
  ASSERT_EQ(L[0].tokens.size(), 2u);
  EXPECT_TRUE(L[0].tokens[0].is_word("name"));
  EXPECT_EQ(L[1].tokens.size(), 5u);
  EXPECT_EQ(L[1].tokens[1].kind, Token::Kind::Open);
  EXPECT_EQ(L[1].tokens[2].number, 20);
  EXPECT_EQ(L[1].tokens[1].column, 10);
  EXPECT_EQ(L[2].tokens[0].kind, Token::Kind::String);
  EXPECT_EQ(L[2].tokens[0].text, "a b");
  EXPECT_DOUBLE_EQ(L[2].tokens[1].number, -0.015);
}

TEST(TextScanner, NumberListErrorsNameTheToken) {
  TextScanner sc("ext (-0.1 zero)\next (1 2\n", "g.ini");
  std::size_t i = 1;
  try {
    read_number_list(sc, sc.lines()[0], i, "ext");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.where().line, 1);
    EXPECT_EQ(e.where().column, 11);
    EXPECT_NE(std::string(e.what()).find("g.ini:1:11: ext:"), std::string::npos) << e.what();
  }
  i = 1;
  EXPECT_THROW(read_number_list(sc, sc.lines()[1], i, "ext"), Error);
}

TEST(TextScanner, RejectsNonFiniteNumbers) {
  EXPECT_FALSE(TextScanner::parse_number("nan"));
  EXPECT_FALSE(TextScanner::parse_number("inf"));
  EXPECT_FALSE(TextScanner::parse_number("1.2.3"));
  EXPECT_EQ(*TextScanner::parse_number("+3"), 3);
}

}  // namespace periskin
