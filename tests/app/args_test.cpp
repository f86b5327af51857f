#include "app/cli/args.h"

#include <gtest/gtest.h>

namespace periskin::app {
namespace {

const std::vector<Args::Spec> kSpecs = {{"scene", true, "scene"},
                                        {"size", true, "size"},
                                        {"ui", false, "ui"},
                                        {"offset", true, "offset"}};

TEST(Args, ReadsValuesFlagsAndPositionals) {
  Args a({"--scene", "s.toml", "--ui", "--size=640x480", "--offset", "-0.08", "extra"}, kSpecs);
  EXPECT_EQ(*a.value("scene"), "s.toml");
  EXPECT_TRUE(a.flag("ui"));
  EXPECT_EQ(*a.size("size"), std::make_pair(640, 480));
  EXPECT_DOUBLE_EQ(*a.number("offset", -1, 1), -0.08);  // a negative number is a value
  EXPECT_EQ(a.positional(), std::vector<std::string>{"extra"});
  EXPECT_FALSE(a.help());
  EXPECT_TRUE(Args({"-h"}, kSpecs).help());
}

TEST(Args, RejectsWhatIsWrong) {
  EXPECT_THROW(Args({"--sceen", "x"}, kSpecs), UsageError);
  EXPECT_THROW(Args({"--scene"}, kSpecs), UsageError);
  EXPECT_THROW(Args({"--scene", "--ui"}, kSpecs), UsageError);
  EXPECT_THROW(Args({"--ui=yes"}, kSpecs), UsageError);
  EXPECT_THROW(Args({"--scene", "a", "--scene", "b"}, kSpecs), UsageError);
  EXPECT_THROW(Args({"loose"}, kSpecs, /*allow_positional=*/false), UsageError);
  EXPECT_THROW(Args({"--size", "640x"}, kSpecs).size("size"), UsageError);
  EXPECT_THROW(Args({"--size", "9x9"}, kSpecs).size("size"), UsageError);
  EXPECT_THROW(Args({"--offset", "1e9"}, kSpecs).number("offset", -1, 1), UsageError);
  EXPECT_THROW(Args({"--offset", "nan"}, kSpecs).number("offset", -1, 1), UsageError);
  EXPECT_THROW(Args({"--offset", "2x"}, kSpecs).integer("offset", 0, 9), UsageError);
  try {
    Args({"--size", "12by7"}, kSpecs).size("size");
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("--size"), std::string::npos);
  }
}

TEST(Args, UsageListsEveryOption) {
  const std::string u = Args({}, kSpecs).usage();
  for (const char* name : {"--scene", "--size", "--ui", "--offset", "--help"})
    EXPECT_NE(u.find(name), std::string::npos) << name;
}

}  // namespace
}  // namespace periskin::app
