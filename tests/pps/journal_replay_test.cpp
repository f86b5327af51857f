#include "pps/journal_replay.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "support/test_support.h"

namespace periskin {
namespace {

// A straight approach along the normal from 0.25 m to the skin at `speed`, 10 Hz, as the
// journal's files store it (Pos, Vel, PosRaw with the clock, Outcome).
std::string trajectory_json(double lateral, double speed, int outcome) {
  std::ostringstream pos, vel, raw;
  const int n = static_cast<int>(std::floor(0.25 / speed / 0.1 + 1e-9)) + 1;
  for (int k = 0; k < n; ++k) {
    const double t = 0.1 * k, z = 0.25 - speed * t;
    if (k) pos << ",", vel << ",", raw << ",";
    pos << "[" << lateral << ",0," << z << "]";
    vel << "[0,0," << -speed << "]";
    raw << "[" << 10 + t << "," << lateral << ",0," << z << "]";
  }
  return "{\"Pos\":[" + pos.str() + "],\"Vel\":[" + vel.str() + "],\"PosRaw\":[" + raw.str() +
         "],\"Outcome\":" + std::to_string(outcome) + "}";
}

std::string zeros(int rows, int cols) {
  std::string s = "[";
  for (int i = 0; i < rows; ++i) {
    s += i ? ",[" : "[";
    for (int j = 0; j < cols; ++j) s += j ? ",0" : "0";
    s += "]";
  }
  return s + "]";
}

std::string taxel_json() {
  return "{\"extX\":[-0.1,0.2],\"extY\":[0,1.2],\"nSamplX\":8,\"nSamplY\":4,\"posH\":" +
         zeros(8, 4) + ",\"negH\":" + zeros(8, 4) + ",\"posEv\":1,\"negEv\":1}";
  // (posEv + negEv = 2: both events were learned)
}

// Two events on two taxels: the first touches taxel 1, the second taxel 2. Items are
// column-major ([events x taxels]): event 1 taxel 1, event 2 taxel 1, event 1 taxel 2, ...
std::string fixture() {
  const std::string items = trajectory_json(0.0, 0.08, 1) + "," +
                            trajectory_json(0.01, 0.08, -1) + "," +
                            trajectory_json(0.03, 0.08, -1) + "," + trajectory_json(0.0, 0.08, 1);
  const std::string taxels = "{\"items\":[" + taxel_json() + "," + taxel_json() + "]}";
  return "{\"A\":{\"nEvents\":2,\"evnts\":{\"_cell_dims\":[2,2],\"items\":[" + items +
         "]},\"taxels\":" + taxels + "},\"B\":{\"nEvents\":1,\"evnts\":\"IDENTICAL_TO_A (removed)\","
         "\"taxels\":" + taxels + "}}";
}

TEST(JournalReplay, ReadsSessionsAndSharedEvents) {
  const auto sessions = read_journal_sessions(parse_json(fixture(), "fixture.json"));
  ASSERT_EQ(sessions.size(), 2u);
  EXPECT_EQ(sessions[0].name, "A");
  ASSERT_EQ(sessions[0].events.size(), 2u);
  ASSERT_EQ(sessions[0].events[0].size(), 2u);
  EXPECT_TRUE(sessions[0].events[0][0].touched);   // event 1 seen from taxel 1
  EXPECT_FALSE(sessions[0].events[0][1].touched);  // event 1 seen from taxel 2
  EXPECT_NEAR(sessions[0].events[0][1].position[0].x(), 0.03, 1e-12);
  EXPECT_TRUE(sessions[0].events[1][1].touched);
  EXPECT_EQ(sessions[0].layout.d_bins, 8);
  EXPECT_EQ(sessions[0].layout.ttc_bins, 4);
  EXPECT_EQ(sessions[1].events.size(), 2u);  // IDENTICAL_TO_A
  // The clock: 10 Hz, ending at the last raw row's time.
  const auto& t = sessions[0].events[0][0].time;
  EXPECT_NEAR(t[1] - t[0], 0.1, 1e-12);
  EXPECT_NEAR(t.back(), 10.0 + 0.1 * (t.size() - 1), 1e-9);
}

TEST(JournalReplay, CountsEverySampleInTheFieldAndTheRanges) {
  const auto sessions = read_journal_sessions(parse_json(fixture(), "fixture.json"));
  const PpsParams p = journal_params(sessions[0]);
  const auto r = replay_journal(sessions[0].events, p);
  ASSERT_EQ(r.size(), 2u);
  // Taxel 1, event 1 (touched): z = 0.25 - 0.008 k (0.08 m/s, 10 Hz) down to 0.002, D = z,
  // TTC = z / 0.08; in range when TTC <= 1.2 s, i.e. z <= 0.096: z = 0.09 ... 0.002, 12
  // samples, all positive.
  std::uint64_t pos = 0, neg = 0;
  for (auto c : r[0].positive) pos += c;
  for (auto c : r[0].negative) neg += c;
  EXPECT_EQ(pos, 12u);
  EXPECT_EQ(r[0].positive_events, 1);
  // Event 2 seen from taxel 1 (1 cm aside, not touched): TTC = (1e-4 + z^2) / (0.08 z)
  // <= 1.2 s for z in [0.0011, 0.0949]: the same 12 instants, negatives.
  EXPECT_EQ(r[0].negative_events, 1);
  EXPECT_EQ(neg, 12u);
  // The bins: D = 0.01 and 0.002 fall in D bin 2 ([-0.025, 0.0125)), with TTC 0.125 and
  // 0.025 s in column 0; D = 0.09 in bin 5 ([0.0875, 0.125)) with TTC 1.125 s in column 3.
  EXPECT_EQ(r[0].positive[2 * 4 + 0], 2u);
  EXPECT_EQ(r[0].positive[5 * 4 + 3], 1u);
  EXPECT_EQ(r[1].positive_events, 1);
}

TEST(JournalReplay, MalformedFilesAreLocatedErrors) {
  std::string bad = fixture();
  bad.replace(bad.find("\"nSamplX\":8"), 11, "\"nSamplX\":-8");
  try {
    read_journal_sessions(parse_json(bad, "bad.json"));
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_EQ(e.where().file, "bad.json");
    EXPECT_EQ(e.where().field, "A.taxels.items[0].nSamplX");
  }
  bad = fixture();
  bad.replace(bad.find("\"_cell_dims\":[2,2]"), 18, "\"_cell_dims\":[3,2]");
  EXPECT_THROW(read_journal_sessions(parse_json(bad, "bad.json")), Error);
  bad = fixture();
  bad.replace(bad.find("IDENTICAL_TO_A"), 14, "IDENTICAL_TO_Z");
  EXPECT_THROW(read_journal_sessions(parse_json(bad, "bad.json")), Error);
}

TEST(JournalReplay, TheRealE53LearnedFromItsOwnAndE1sEvents) {
  // The 16 events stored with E53 and the 37 stored with E1 carry exactly the outcomes
  // the journal counted for E53 (posEv / negEv) on every taxel.
  PERISKIN_REQUIRE_SHARED(path, "margin-of-safety/learning_process.json");
  const auto sessions = read_journal_sessions(read_json_file(path.string()));
  for (std::size_t k = 0; k < 4; ++k) {
    int pos = 0, neg = 0;
    for (const auto* s : {&sessions[0], &sessions[2]})
      for (const auto& e : s->events) (e[k].touched ? pos : neg) += 1;
    EXPECT_EQ(pos, sessions[2].taxels[k].positive_events) << k;
    EXPECT_EQ(neg, sessions[2].taxels[k].negative_events) << k;
  }
}

TEST(JournalReplay, TheRealSessionsReadAndReplay) {
  PERISKIN_REQUIRE_SHARED(path, "margin-of-safety/learning_process.json");
  const auto sessions = read_journal_sessions(read_json_file(path.string()));
  ASSERT_EQ(sessions.size(), 3u);
  EXPECT_EQ(sessions[0].name, "E1");
  EXPECT_EQ(sessions[0].events.size(), 37u);
  EXPECT_EQ(sessions[1].events.size(), 37u);  // E4: E1's events
  EXPECT_EQ(sessions[2].events.size(), 16u);
  EXPECT_EQ(sessions[0].events_learned, 1);   // posEv + negEv
  EXPECT_EQ(sessions[1].events_learned, 4);
  EXPECT_EQ(sessions[2].events_learned, 53);  // 16 stored + E1's 37
  ASSERT_EQ(sessions[0].taxels.size(), 4u);
  std::uint64_t stored = 0;
  for (auto c : sessions[2].taxels[0].positive) stored += c;
  for (auto c : sessions[2].taxels[0].negative) stored += c;
  EXPECT_EQ(stored, 632u);
  // One event through the learner: every taxel learns something from it.
  const std::vector<std::vector<JournalTrajectory>> first(sessions[0].events.begin(),
                                                          sessions[0].events.begin() + 1);
  const auto r = replay_journal(first, journal_params(sessions[0]));
  for (const auto& t : r) EXPECT_EQ(t.positive_events + t.negative_events, 1);
}

}  // namespace
}  // namespace periskin
