// dataDumper logs: fixtures written here, the real skin-events log, and write -> read.
#include "net/dumper_log.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "support/test_support.h"

namespace periskin::net {
namespace {

const char* kInfo =
    "Type: Bottle;\n"
    "[1412842921.891635] /skinManager/skin_events:o [connected]\n"
    "[1412842991.697784] /skinManager/skin_events:o [disconnected]\n";

TEST(DumperLog, ParsesSequenceTimeAndBottleLines) {
  const char* data =
      "14716 1412842922.261418 \n"
      "14739 1412842922.723273 ((1848 4 2 6) (0.06 -0.029 0.009) (-0.46 0.0 0.0) (0.0 0.0 0.0) "
      "(0.06 -0.029 0.009) (0.998 -0.005 0.008) (47) 9.303242)\r\n"
      "\n"
      "14740 1412842922.743380 1 2 3\n";
  const DumperLog log = parse_dumper_log(kInfo, data, "dir/data.log");
  EXPECT_EQ(log.port(), "/skinManager/skin_events:o");
  ASSERT_EQ(log.events.size(), 2u);
  EXPECT_EQ(log.events[1].what, "disconnected");
  ASSERT_EQ(log.records.size(), 3u);
  EXPECT_TRUE(log.records[0].bottle.empty());
  EXPECT_EQ(log.records[1].sequence, 14739);
  EXPECT_DOUBLE_EQ(log.records[1].time, 1412842922.723273);
  ASSERT_EQ(log.records[1].bottle.size(), 1u);
  EXPECT_EQ(log.records[1].bottle[0].items[6].items[0].integer, 47);  // the touched taxel
  EXPECT_EQ(log.records[2].line, 4);
}

TEST(DumperLog, MalformedLinesNameFileLineColumnAndField) {
  auto where = [](const char* data) {
    try {
      parse_dumper_log(kInfo, data, "d/data.log");
    } catch (const Error& e) {
      return e.where().file + ":" + std::to_string(e.where().line) + ":" + std::to_string(e.where().column) + ":" +
             e.where().field;
    }
    return std::string("no error");
  };
  EXPECT_EQ(where("1 2.0 ok\nx 2.0 ok\n"), "d/data.log:2:1:sequence");
  EXPECT_EQ(where("1 later ok\n"), "d/data.log:1:3:time");
  EXPECT_EQ(where("1 2.0 (open\n"), "d/data.log:1:7:list");
  EXPECT_EQ(where("1 100.0\n2 10.0\n"), "d/data.log:2:0:time");
  EXPECT_THROW(parse_dumper_log("Type: Image;\n", "", "d/data.log"), Error);
  DumperLimits tight;
  tight.max_line_bytes = 10;
  EXPECT_THROW(parse_dumper_log(kInfo, "1 2.0 0123456789\n", "d/data.log", tight), Error);
}

TEST(DumperLog, WhatIsWrittenReadsBackTheSame) {
  testing::TempDir dir;
  const Bottle contact = parse_text("((7 4 2 6) (0.1 0.2 0.3) (3 4 5 6) 12.5)");
  {
    DumperLogWriter w(dir / "log", "/periskin/skin_events:o", 1000.0);
    w.write(1, 1000.02, {});
    w.write(2, 1000.04, contact);
    w.close(1000.05);
  }
  const DumperLog log = read_dumper_log(dir / "log");
  EXPECT_EQ(log.port(), "/periskin/skin_events:o");
  ASSERT_EQ(log.events.size(), 2u);
  ASSERT_EQ(log.records.size(), 2u);
  EXPECT_TRUE(log.records[0].bottle.empty());
  EXPECT_EQ(log.records[1].bottle, contact);
  EXPECT_DOUBLE_EQ(log.records[1].time, 1000.04);
  EXPECT_EQ(format_dumper_line(3, 1.5, ""), "3 1.500000 \n");
}

TEST(DumperLog, TheRealSkinEventsLogReads) {
  PERISKIN_REQUIRE_SHARED(dir, "skin-events-log");
  const DumperLog log = read_dumper_log(dir);
  EXPECT_EQ(log.records.size(), 3479u);
  EXPECT_EQ(log.port(), "/skinManager/skin_events:o");
  EXPECT_NEAR(log.end_time() - log.start_time(), 69.5, 1.0);
  std::size_t with_contacts = 0, contacts = 0;
  for (const auto& r : log.records) {
    if (!r.bottle.empty()) ++with_contacts;
    contacts += r.bottle.size();
    for (const Value& c : r.bottle) {
      ASSERT_TRUE(c.is_list());
      ASSERT_GE(c.items.size(), 8u);  // (ids) (CoP) (F) (M) (geoCenter) (normal) (taxels) pressure
      const int skin_part = static_cast<int>(c.items[0].items.at(3).integer);
      EXPECT_GE(skin_part, 1);
      EXPECT_LE(skin_part, 7);
    }
  }
  EXPECT_EQ(with_contacts, 3479u - 1002u);
  EXPECT_GT(contacts, with_contacts);
}

}  // namespace
}  // namespace periskin::net
