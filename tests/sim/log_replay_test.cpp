// Replaying dumper logs: fixtures written here, and the real skin-events log lighting the skin
// where the log says.
#include "sim/log_replay.h"

#include <gtest/gtest.h>

#include <set>

#include "core/error.h"
#include "skin/procedural_skin.h"
#include "support/test_support.h"

namespace periskin {
namespace {

struct Skin {
  RobotModel robot = RobotModel::icub_v2();
  SkinModel skin = make_procedural_skin(robot);
};

TEST(LogReplay, SkinEventsTouchTheListedTaxelsUntilTheNextLine) {
  Skin s;
  const SkinPart& forearm = *s.skin.find(SkinPartId::LeftForearm);
  const int a = forearm.taxels[0].slot, b = forearm.taxels[7].slot;
  testing::TempDir dir;
  {
    net::DumperLogWriter w(dir / "events", "/skinManager/skin_events:o", 10.0);
    w.write(1, 10.00, {});
    w.write(2, 10.02, net::parse_text("((5 3 4 2) (0 0 0) (0 0 0) (0 0 0) (0 0 0) (0 0 1) (" + std::to_string(a) + " " +
                                      std::to_string(b) + ") 40.5)"));
    w.write(3, 10.04, {});
  }
  LogReplay r(dir / "events", s.skin);
  JointVector q = JointVector::Zero();
  auto forearm_now = [&](double dt) {
    for (auto& [part, p] : r.advance(dt, q).pressures) {
      if (part == SkinPartId::LeftForearm) return p;
    }
    return std::vector<double>();
  };
  auto lit = [](const std::vector<double>& p) {
    int n = 0;
    for (double v : p) n += v > 0;
    return n;
  };
  EXPECT_EQ(lit(forearm_now(0.01)), 0);
  const auto touched = forearm_now(0.015);  // t = 10.025: the second line
  EXPECT_EQ(lit(touched), 2);
  EXPECT_EQ(touched[0], 40.5);
  EXPECT_EQ(touched[7], 40.5);
  EXPECT_EQ(lit(forearm_now(0.02)), 0);  // the third line: nothing
  r.seek(0.03);
  EXPECT_EQ(lit(forearm_now(0.0)), 2);
}

TEST(LogReplay, APortItCannotReplayIsAnErrorNamingTheFile) {
  Skin s;
  testing::TempDir dir;
  { net::DumperLogWriter w(dir / "x", "/camera/left:o", 1.0); }
  try {
    LogReplay r(dir / "x", s.skin);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(e.where().file.find("info.log"), std::string::npos);
    EXPECT_EQ(e.where().field, "port");
  }
  EXPECT_THROW(LogReplay(dir / "nothing", s.skin), Error);
}

TEST(LogReplay, TheRealSkinEventsLogLightsTheSkinWhereTheLogSays) {
  PERISKIN_REQUIRE_SHARED(dir, "skin-events-log");
  Skin s;
  const net::DumperLog log = net::read_dumper_log(dir);
  LogReplay r(dir, s.skin);
  JointVector q = JointVector::Zero();
  std::size_t checked = 0, lit_lines = 0;
  // Step line by line (the log's own times), at the speed of the robot.
  double previous = log.start_time();
  for (std::size_t i = 0; i < log.records.size(); ++i) {
    const auto& rec = log.records[i];
    const RobotSample sample = r.advance(rec.time - previous, q);
    previous = rec.time;
    // Two lines with the same time (the dumper wrote some): the later one is the state.
    if (i + 1 < log.records.size() && log.records[i + 1].time == rec.time) {
      ++checked;
      continue;
    }
    std::map<SkinPartId, std::set<int>> expected;
    for (const SkinEventContact& c : parse_skin_events(rec.bottle, "log")) {
      const SkinPart& part = *s.skin.find(c.skin_part);
      for (int slot : c.taxels) {
        if (part.slot_to_taxel[static_cast<std::size_t>(slot)] >= 0) expected[c.skin_part].insert(slot);
      }
    }
    for (const auto& [id, p] : sample.pressures) {
      const SkinPart& part = *s.skin.find(id);
      std::set<int> lit;
      for (std::size_t k = 0; k < p.size(); ++k) {
        if (p[k] > 0) lit.insert(part.taxels[k].slot);
      }
      ASSERT_EQ(lit, expected[id]) << "line " << rec.line << " " << skin_part_name(id);
      if (!lit.empty()) ++lit_lines;
    }
    ++checked;
  }
  EXPECT_EQ(checked, 3479u);
  EXPECT_GT(lit_lines, 2000u);
  EXPECT_TRUE(r.finished());
}

}  // namespace
}  // namespace periskin
