// Replaying a dumper log on the tick's clock: speed, pause, seek, every record once and in order.
#include "net/log_playback.h"

#include <gtest/gtest.h>

#include "support/test_support.h"

namespace periskin::net {
namespace {

DumperLog fifty_hertz(int n) {
  std::string data;
  for (int i = 0; i < n; ++i) data += format_dumper_line(i, 100.0 + 0.02 * i, std::to_string(i));
  return parse_dumper_log("Type: Bottle;\n", data, "data.log");
}

TEST(LogPlayback, RealSpeedDeliversEachRecordOnceInOrder) {
  LogPlayback p(fifty_hertz(100));  // 1.98 s
  EXPECT_NEAR(p.duration(), 1.98, 1e-9);
  std::vector<std::int64_t> seen;
  for (int tick = 0; tick < 2000 && !p.finished(); ++tick) {
    for (const auto& r : p.advance(0.001)) seen.push_back(r.sequence);
  }
  ASSERT_EQ(seen.size(), 100u);
  for (std::size_t i = 0; i < seen.size(); ++i) EXPECT_EQ(seen[i], static_cast<std::int64_t>(i));
  EXPECT_TRUE(p.finished());
  EXPECT_EQ(p.current()->sequence, 99);
}

TEST(LogPlayback, FasterPausedAndSought) {
  LogPlayback p(fifty_hertz(100));
  p.set_speed(10);
  EXPECT_EQ(p.advance(0.1).size(), 51u);  // 1 s of log: records 0..50
  p.pause();
  EXPECT_TRUE(p.advance(1.0).empty());
  EXPECT_NEAR(p.position(), 1.0, 1e-9);
  p.resume();
  p.seek(0.5);
  EXPECT_EQ(p.current()->sequence, 25);
  p.set_speed(1);
  const auto next = p.advance(0.025);
  ASSERT_EQ(next.size(), 1u);
  EXPECT_EQ(next[0].sequence, 26);
  p.seek(-5);  // clamped to the start, where the first record is current
  EXPECT_EQ(p.position(), 0.0);
  EXPECT_EQ(p.current()->sequence, 0);
  p.seek(1e9);
  EXPECT_TRUE(p.finished());
  p.set_speed(1e6);
  EXPECT_EQ(p.speed(), 100);
}

TEST(LogPlayback, TheRealSkinEventsLogPlaysAtTenTimesInSevenSeconds) {
  PERISKIN_REQUIRE_SHARED(dir, "skin-events-log");
  LogPlayback p(read_dumper_log(dir));
  p.set_speed(10);
  std::size_t n = 0;
  int ticks = 0;
  while (!p.finished() && ticks < 100000) {
    n += p.advance(0.001).size();
    ++ticks;
  }
  EXPECT_EQ(n, 3479u);
  EXPECT_NEAR(ticks * 0.001, p.duration() / 10, 0.01);
}

}  // namespace
}  // namespace periskin::net
