#include "core/json.h"

#include <gtest/gtest.h>

#include <cmath>

namespace periskin {
namespace {

SourceLocation error_at(const std::string& text) {
  try {
    parse_json(text, "t.json");
  } catch (const Error& e) {
    return e.where();
  }
  ADD_FAILURE() << "parsed: " << text;
  return {};
}

TEST(Json, ReadsEveryKind) {
  const JsonValue v = parse_json(R"({"a": [1, -2.5e-3, 0], "b": {"c": "x\"\u00e9"}, "d": true,
                                     "e": null, "f": false})",
                                 "t.json");
  EXPECT_EQ(v.keys(), (std::vector<std::string>{"a", "b", "d", "e", "f"}));
  EXPECT_EQ(v.at("a").as_numbers(), (std::vector<double>{1, -2.5e-3, 0}));
  EXPECT_EQ(v.at("b").at("c").as_string(), "x\"\xc3\xa9");
  EXPECT_TRUE(v.at("d").as_bool());
  EXPECT_TRUE(std::isnan(v.at("e").as_number()));  // MATLAB's NaN arrives as null
  EXPECT_FALSE(v.at("f").as_bool());
  EXPECT_EQ(v.find("z"), nullptr);
  EXPECT_EQ(v.at("b").at("c").path(), "b.c");
  EXPECT_EQ(v.at("a").as_array()[2].path(), "a[2]");
}

TEST(Json, MatricesHaveRowsOfOneLength) {
  const JsonValue v = parse_json("[[1, 2], [3, 4], [5, 6]]", "m.json");
  EXPECT_EQ(v.as_matrix().size(), 3u);
  try {
    parse_json("{\"m\": [[1, 2],\n [3]]}", "m.json").at("m").as_matrix();
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_EQ(e.where().line, 2);
    EXPECT_EQ(e.where().field, "m[1]");
  }
}

TEST(Json, ErrorsNameLineColumnAndPath) {
  SourceLocation w = error_at("{\n  \"a\": [1, 2,]\n}");
  EXPECT_EQ(w.file, "t.json");
  EXPECT_EQ(w.line, 2);
  EXPECT_EQ(w.column, 14);
  EXPECT_EQ(w.field, "a[2]");
  w = error_at("{\"a\": 1, \"a\": 2}");  // duplicate keys
  EXPECT_EQ(w.field, "a");
  EXPECT_EQ(w.column, 10);
  EXPECT_EQ(error_at("[1] 2").column, 5);        // text after the value
  EXPECT_EQ(error_at("[NaN]").field, "[0]");    // not JSON
  error_at("{\"x\": 01}");  // no leading zeros
  error_at("[1.]");
  error_at("\"abc");
  error_at("\"a\tb\"");  // raw control character
  error_at("\"\\x\"");
  error_at("\"\\ud800\"");
  error_at("[1e999]");
  error_at("");
  error_at("{\"a\" 1}");
  error_at("// comment\n1");
  error_at("[true, nul]");
}

TEST(Json, DepthIsCapped) {
  std::string deep(kMaxJsonDepth + 2, '[');
  deep += std::string(kMaxJsonDepth + 2, ']');
  error_at(deep);
  std::string ok(kMaxJsonDepth, '[');
  ok += std::string(kMaxJsonDepth, ']');
  EXPECT_NO_THROW(parse_json(ok, "ok.json"));
}

TEST(Json, WrongKindsAreLocatedErrors) {
  const JsonValue v = parse_json("{\"a\": \"text\"}", "k.json");
  try {
    (void)v.at("a").as_number();
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_EQ(e.where().field, "a");
    EXPECT_NE(std::string(e.what()).find("expected a number"), std::string::npos);
  }
  EXPECT_THROW((void)v.at("b"), Error);
  EXPECT_THROW((void)v.as_array(), Error);
}

}  // namespace
}  // namespace periskin
