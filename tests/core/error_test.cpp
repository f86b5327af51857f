#include "core/error.h"

#include <gtest/gtest.h>

namespace periskin {

TEST(Error, FormatsFileLineColumnAndField) {
  Error e("expected a number", {"scene.toml", 12, 7, "robot.posture.l_elbow"});
  EXPECT_STREQ(e.what(), "scene.toml:12:7: robot.posture.l_elbow: expected a number");
  EXPECT_EQ(e.message(), "expected a number");
  EXPECT_EQ(e.where().line, 12);
}

TEST(Error, LeavesOutUnknownParts) {
  EXPECT_STREQ(Error("boom").what(), "boom");
  EXPECT_STREQ(Error("boom", {"f.txt"}).what(), "f.txt: boom");
  EXPECT_STREQ(Error("boom", {"", 3}).what(), "line 3: boom");
}

TEST(Error, WithFileFillsOnlyAMissingFile) {
  Error e("bad", {"", 4, 2});
  EXPECT_STREQ(e.with_file("a.ini").what(), "a.ini:4:2: bad");
  Error f("bad", {"b.ini", 1});
  EXPECT_STREQ(f.with_file("a.ini").what(), "b.ini:1: bad");
}

}  // namespace periskin
