// The text form: what `yarp read` prints and `yarp write` parses.
#include <gtest/gtest.h>

#include "core/error.h"
#include "net/bottle.h"

namespace periskin::net {
namespace {

TEST(BottleText, PrintsAsBottleToString) {
  EXPECT_EQ(to_text({Value::float64(3.14)}), "3.14000000000000012434");
  EXPECT_EQ(to_text({Value::float64(3.0), Value::float64(-0.0), Value::float64(1e21)}), "3.0 -0.0 1e+21");
  EXPECT_EQ(to_text({Value::vocab("ok"), Value::vocab(""), Value::vocab("1")}), "[ok] false true");
  EXPECT_EQ(to_text({Value::blob(std::string("\x00\x01\xff", 3))}), "{0 1 255}");
  EXPECT_EQ(to_text({Value::string("plain_word"), Value::string("two words"), Value::string(""),
                     Value::string("3abc"), Value::string("-x"), Value::string("/port:o"), Value::string("a.b-c")}),
            "plain_word \"two words\" \"\" \"3abc\" \"-x\" \"/port:o\" a.b-c");
  EXPECT_EQ(to_text({Value::string("say \"hi\"\\\r\n")}), "\"say \\\"hi\\\"\\\\\\r\\n\"");
  EXPECT_EQ(to_text({Value::list({Value::int32(1), Value::list({})}), Value::int64(5000000000LL)}), "(1 ()) 5000000000");
}

TEST(BottleText, ParsesAsYarpWrite) {
  const Bottle b = parse_text("  1 -2 5000000000 2.5 1e-3 -.5 word \"two words\" [set] {1 2 255} (nested (deep)) ()\r\n");
  ASSERT_EQ(b.size(), 12u);
  EXPECT_EQ(b[0], Value::int32(1));
  EXPECT_EQ(b[1], Value::int32(-2));
  EXPECT_EQ(b[2], Value::int64(5000000000LL));
  EXPECT_EQ(b[3], Value::float64(2.5));
  EXPECT_EQ(b[4], Value::float64(1e-3));
  EXPECT_EQ(b[5], Value::float64(-0.5));
  EXPECT_EQ(b[6], Value::string("word"));
  EXPECT_EQ(b[7], Value::string("two words"));
  EXPECT_EQ(b[8], Value::vocab("set"));
  EXPECT_EQ(b[9], Value::blob(std::string("\x01\x02\xff", 3)));
  EXPECT_EQ(b[10], Value::list({Value::string("nested"), Value::list({Value::string("deep")})}));
  EXPECT_EQ(b[11], Value::list({}));
  EXPECT_EQ(parse_text("0x1F"), Bottle{Value::int32(31)});
  EXPECT_EQ(parse_text("\"a\\\"b\\n\""), Bottle{Value::string("a\"b\n")});
  EXPECT_TRUE(parse_text("").empty());
}

TEST(BottleText, PrintedTextParsesBackToTheSameValues) {
  const Bottle b = {Value::int32(-7), Value::float64(0.1), Value::float64(1e-300), Value::string("hello world"),
                    Value::string("true"), Value::vocab("is"), Value::list({Value::string(""), Value::float64(2.0)}),
                    Value::blob("ab")};
  EXPECT_EQ(parse_text(to_text(b)), b);
}

TEST(BottleText, MalformedTextNamesTheColumn) {
  auto column_of = [](const char* text) {
    try {
      parse_text(text, "typed");
    } catch (const Error& e) {
      EXPECT_EQ(e.where().file, "typed");
      return e.where().column;
    }
    return -1;
  };
  EXPECT_EQ(column_of("1 (2 3"), 3);
  EXPECT_EQ(column_of("1 2)"), 4);
  EXPECT_EQ(column_of("x \"open"), 3);
  EXPECT_EQ(column_of("[toolong]"), 1);
  // A vocab with a NUL inside would print as a shorter one (found by the fuzzer): refused.
  try {
    parse_text(std::string_view("[1\0\1s]", 7), "typed");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.where().field, "vocab");
  }
  EXPECT_EQ(column_of("{1 256}"), 4);
  DecodeLimits shallow;
  shallow.max_depth = 2;
  EXPECT_THROW(parse_text("((((1))))", "typed", shallow), Error);
}

}  // namespace
}  // namespace periskin::net
