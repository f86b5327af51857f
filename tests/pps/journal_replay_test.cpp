#include "pps/journal_replay.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "pps/receptive_field.h"
#include "support/test_support.h"

namespace periskin {
namespace {

// A straight approach along the normal from 0.25 m at `speed`, 10 Hz, down to z = `end` at
// most (the contact), `lateral` m aside, as the journal's files store it (Pos, Vel, PosRaw
// with the clock, Outcome); the stored velocity is `vel_factor` times the motion's.
std::string trajectory_json(double lateral, double speed, int outcome, double end = 0.002,
                            double vel_factor = 1.0) {
  std::ostringstream pos, vel, raw;
  const int n = static_cast<int>(std::floor((0.25 - end) / speed / 0.1 + 1e-9)) + 1;
  for (int k = 0; k < n; ++k) {
    const double t = 0.1 * k, z = 0.25 - speed * t;
    if (k) pos << ",", vel << ",", raw << ",";
    pos << "[" << lateral << ",0," << z << "]";
    vel << "[0,0," << -speed * vel_factor << "]";
    raw << "[" << 10 + t << "," << lateral << ",0," << z << "]";
  }
  return "{\"Pos\":[" + pos.str() + "],\"Vel\":[" + vel.str() + "],\"PosRaw\":[" + raw.str() +
         "],\"Outcome\":" + std::to_string(outcome) + "}";
}

// Rows given as they are: [x y z] positions and velocities, 10 Hz from t = 10 s.
std::string rows_json(const std::vector<Vec3>& p, const std::vector<Vec3>& v, int outcome) {
  std::ostringstream pos, vel, raw;
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (k) pos << ",", vel << ",", raw << ",";
    pos << "[" << p[k].x() << "," << p[k].y() << "," << p[k].z() << "]";
    vel << "[" << v[k].x() << "," << v[k].y() << "," << v[k].z() << "]";
    raw << "[" << 10 + 0.1 * static_cast<double>(k) << "," << p[k].x() << "," << p[k].y() << ","
        << p[k].z() << "]";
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

std::string taxel_json(int pos_ev, int neg_ev, const std::string& extra = "") {
  return "{\"extX\":[-0.1,0.2],\"extY\":[0,1.2],\"nSamplX\":8,\"nSamplY\":4,\"posH\":" +
         zeros(8, 4) + ",\"negH\":" + zeros(8, 4) + ",\"posEv\":" + std::to_string(pos_ev) +
         ",\"negEv\":" + std::to_string(neg_ev) + extra + "}";
}

// A session of `items` ([events x taxels], column-major: event 1 taxel 1, event 2 taxel 1,
// ...) on taxels with these posEv / negEv.
std::string session_json(int events, const std::vector<std::string>& items,
                         const std::vector<std::pair<int, int>>& outcome_counts,
                         const std::string& extra = "") {
  std::string it, tx;
  for (const auto& i : items) it += (it.empty() ? "" : ",") + i;
  for (const auto& [p, n] : outcome_counts) tx += (tx.empty() ? "" : ",") + taxel_json(p, n, extra);
  return "{\"nEvents\":" + std::to_string(events) + ",\"evnts\":{\"_cell_dims\":[" +
         std::to_string(events) + "," + std::to_string(outcome_counts.size()) +
         "],\"items\":[" + it + "]},\"taxels\":{\"items\":[" + tx + "]}}";
}

std::string shared_session_json(const std::string& owner,
                                const std::vector<std::pair<int, int>>& outcome_counts) {
  std::string tx;
  for (const auto& [p, n] : outcome_counts) tx += (tx.empty() ? "" : ",") + taxel_json(p, n);
  return "{\"nEvents\":1,\"evnts\":\"IDENTICAL_TO_" + owner + " (removed)\",\"taxels\":{\"items\":[" +
         tx + "]}}";
}

// Two events on two taxels: the first touches taxel 1, the second taxel 2.
std::string fixture() {
  return "{\"A\":" +
         session_json(2,
                      {trajectory_json(0.0, 0.08, 1), trajectory_json(0.01, 0.08, -1),
                       trajectory_json(0.03, 0.08, -1), trajectory_json(0.0, 0.08, 1)},
                      {{1, 1}, {1, 1}}, ",\"angl\":41.4096") +
         ",\"B\":" + shared_session_json("A", {{1, 1}, {1, 1}}) + "}";
}

std::uint64_t total(const std::vector<std::uint32_t>& v) {
  std::uint64_t s = 0;
  for (auto c : v) s += c;
  return s;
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
  EXPECT_EQ(sessions[0].events_owner, "A");
  EXPECT_NEAR(sessions[0].field_angle_from_plane, deg2rad(41.4096), 1e-12);  // `angl`
  EXPECT_EQ(sessions[1].events.size(), 2u);  // IDENTICAL_TO_A
  EXPECT_EQ(sessions[1].events_owner, "A");
  EXPECT_NEAR(sessions[1].field_angle_from_plane, deg2rad(40.0), 1e-12);  // no `angl`: 2015's
  // The clock: 10 Hz, ending at the last raw row's time.
  const auto& t = sessions[0].events[0][0].time;
  EXPECT_NEAR(t[1] - t[0], 0.1, 1e-12);
  EXPECT_NEAR(t.back(), 10.0 + 0.1 * (t.size() - 1), 1e-9);
}

// One event on one taxel, replayed in the journal's convention or from the taxel.
std::vector<JournalReplayTaxel> replay_one(const std::string& item,
                                           JournalOrigin origin = JournalOrigin::ContactPoint) {
  const auto sessions = read_journal_sessions(parse_json(
      "{\"S\":" + session_json(1, {item}, {{1, 0}}, ",\"angl\":41.4096") + "}", "one.json"));
  const auto events = learned_events(sessions, select_learned_events(sessions)[0]);
  JournalConvention c = journal_convention(sessions[0]);
  c.origin = origin;
  return replay_journal(events, journal_params(sessions[0], events), c);
}

TEST(JournalReplay, MeasuresFromTheObjectsPositionAtContact) {
  // An approach along the normal 3 cm aside whose last sample (the contact) is 4.2 cm above
  // the skin, 0.8 cm per step, TTC 0.091 s per step (the velocity 1.1 times the motion).
  // From the contact point the last counted sample is one step away: D bin 2 ([-2.5, 1.25)
  // cm), TTC column 0. From the taxel it is 5.2 cm away with TTC 0.72 s: bin (4, 2), and no
  // sample comes nearer than 3 cm.
  const std::string item = trajectory_json(0.03, 0.08, 1, 0.038, 1.1);
  const auto journal = replay_one(item);
  EXPECT_EQ(journal[0].positive[2 * 4 + 0], 1u);
  const auto taxel = replay_one(item, JournalOrigin::Taxel);
  EXPECT_EQ(taxel[0].positive[2 * 4 + 0], 0u);
  EXPECT_GE(taxel[0].positive[4 * 4 + 2], 1u);
}

// One long event ending at the taxel (contact at the origin), built to pin the journal's
// rules: its first sample, 3 cm out and approaching at 0.2 m/s, comes 7.1 s before the
// contact (then 5 s far away); one sample is 49 degrees off the normal (inside the 2015
// code's 40-degree field, outside the file's 41.41 degrees); the approach is d = 0.011 m
// per step at 0.09 m/s (TTC = 0.122 s per step) down to d = 0 at the contact.
std::string long_event_json() {
  std::vector<Vec3> p{Vec3(0, 0, 0.03)}, v{Vec3(0, 0, -0.2)};
  for (int k = 0; k < 50; ++k) p.emplace_back(0, 0, 0.5), v.emplace_back(0, 0, 0);
  const Vec3 off(0.115, 0, 0.1);
  p.push_back(off), v.push_back(-0.2 * off.normalized());
  for (int m = 20; m >= 0; --m) p.emplace_back(0, 0, 0.011 * m), v.emplace_back(0, 0, -0.09);
  return rows_json(p, v, 1);
}

TEST(JournalReplay, CountsEverySampleInTheFileFieldButTheContactOne) {
  const auto r = replay_one(long_event_json());
  // m = 1..9 steps from the contact (TTC 0.122 m s < 1.2 s): D bins 2 (m = 1), 3 (m = 2-4),
  // 4 (m = 5-7), 5 (m = 8, 9); plus the first sample (D 3 cm, TTC 0.15 s).
  EXPECT_EQ(total(r[0].positive), 10u);
  EXPECT_EQ(r[0].positive[2 * 4 + 0], 1u);  // m = 1 only: the contact sample (0/0) is not
  EXPECT_EQ(r[0].positive[3 * 4 + 0], 2u);  // m = 2 and the first sample, 7.1 s earlier
  EXPECT_EQ(r[0].positive[3 * 4 + 1], 2u);
  EXPECT_EQ(r[0].positive[4 * 4 + 2], 3u);
  EXPECT_EQ(r[0].positive[5 * 4 + 3], 2u);
  EXPECT_EQ(r[0].positive[6 * 4 + 2], 0u);  // 15 cm, 49 degrees off: outside the file's field
  // From the taxel with Periskin's own field (40 degrees) and TTC (0 at contact), the
  // off-normal sample and the contact sample count too.
  const auto t = replay_one(long_event_json(), JournalOrigin::Taxel);
  EXPECT_EQ(total(t[0].positive), 12u);
  EXPECT_EQ(t[0].positive[6 * 4 + 2], 1u);
  EXPECT_EQ(t[0].positive[2 * 4 + 0], 2u);
}

TEST(JournalReplay, TheFieldIsThe2015TestWithTheFilesAngle) {
  const double a = deg2rad(41.4096), h = 0.075;  // the file's angle, 2 bins of 3.75 cm
  EXPECT_TRUE(inside_journal_field(Vec3(0, 0, 0.15), a, h));
  EXPECT_TRUE(inside_journal_field(Vec3(0.11, 0, 0.1), a, h));    // 47.7 degrees off the normal
  EXPECT_FALSE(inside_journal_field(Vec3(0.115, 0, 0.1), a, h));  // 49.0 degrees
  EXPECT_TRUE(inside_journal_field(Vec3(0.115, 0, 0.1), deg2rad(40.0), h));
  EXPECT_TRUE(inside_journal_field(Vec3(0, 0.11, -0.1), a, h));   // mirrored below the skin
  // The cylinder: |z| <= 7.5 cm, radius 7.5 cm / tan a = 8.5 cm.
  EXPECT_TRUE(inside_journal_field(Vec3(0.084, 0, 0.02), a, h));
  EXPECT_FALSE(inside_journal_field(Vec3(0.087, 0, 0.02), a, h));
  EXPECT_TRUE(inside_journal_field(Vec3(0.08, 0, 0.074), a, h));
  EXPECT_FALSE(inside_journal_field(Vec3(0.09, 0, 0.078), a, h));  // above it, the cone only
}

TEST(JournalReplay, TheFieldIsTheOriginalPresetsShapeWithTheFilesAngle) {
  // One predicate for both: with the 2015 code's 40 degrees and 2 bins of cylinder, the
  // journal's field is the Original preset's, wherever the preset's reach (the D range)
  // does not end it first.
  PpsParams p = PpsParams::two_dimensional();
  p.d_min = -0.1, p.d_max = 0.2, p.d_bins = 8;
  p.rf.preset = RfPreset::Original;
  const ReceptiveField rf(p);
  int in = 0, out = 0;
  for (double x = -0.15; x <= 0.15; x += 0.0125)
    for (double z = -0.095; z <= 0.19; z += 0.0125) {
      const Vec3 q(x, 0.3 * x, z);
      if (q.norm() > (z >= 0 ? p.d_max : -p.d_min)) continue;
      const bool journal = inside_journal_field(q, deg2rad(40.0), 2 * p.d_bin_width());
      EXPECT_EQ(journal, rf.contains(q)) << q.transpose();
      ++(journal ? in : out);
    }
  EXPECT_GT(in, 50);
  EXPECT_GT(out, 50);
}

// Events whose first row is the filter's start (the object at the taxel) with the contact
// 4 cm above the taxel: d = -p_contact there, D = -4 cm (D bin 1, [-6.25, -2.5) cm).
std::string start_json(const Vec3& first, const Vec3& first_velocity, int outcome) {
  std::vector<Vec3> p{first}, v{first_velocity};
  for (int k = 0; k < 5; ++k) p.emplace_back(0, 0, 0.5), v.emplace_back(0, 0, 0);
  p.emplace_back(0, 0, 0.1), v.emplace_back(0, 0, -0.6);
  p.emplace_back(0, 0, 0.04), v.emplace_back(0, 0, -0.6);
  return rows_json(p, v, outcome);
}

TEST(JournalReplay, TrackStartsAreTheFirstRowsTheReplayLeavesOut) {
  // 1: first row at the taxel moving sideways (TTC infinite): a start the replay leaves out.
  // 2: the same approaching (TTC 0.1 s): counted, so no start is left. 3: the first row
  // 20 cm aside, outside the field. 4: as 1, a negative event.
  const std::vector<std::string> items{
      start_json(Vec3::Zero(), Vec3(0.01, 0, 0), 1), start_json(Vec3::Zero(), Vec3(0, 0, 0.4), 1),
      start_json(Vec3(0.2, 0, 0.04), Vec3(0.01, 0, 0), 1),
      start_json(Vec3::Zero(), Vec3(0.01, 0, 0), -1)};
  const auto sessions = read_journal_sessions(parse_json(
      "{\"S\":" + session_json(4, items, {{3, 1}}, ",\"angl\":41.4096") + "}", "starts.json"));
  const auto events = learned_events(sessions, select_learned_events(sessions)[0]);
  const PpsParams params = journal_params(sessions[0], events);
  const auto starts = journal_track_starts(events, params, journal_convention(sessions[0]));
  ASSERT_EQ(starts.size(), 1u);
  EXPECT_EQ(starts[0].positive, (std::vector<int>{0, 1, 0, 0, 0, 0, 0, 0}));
  EXPECT_EQ(starts[0].negative, (std::vector<int>{0, 1, 0, 0, 0, 0, 0, 0}));
  const auto replayed = replay_journal(events, params, journal_convention(sessions[0]));
  EXPECT_EQ(replayed[0].positive[1 * 4 + 0], 1u);  // event 2's first row, TTC 0.1 s

  // The split: stored counts 2 more in D row 1 (positives; one start there) and 1 more in
  // row 5 (no start): 1 at a track start, 2 between the rows; a bin where the replay has
  // more is no missing sample.
  JournalTaxel stored;
  stored.positive = replayed[0].positive;
  stored.negative = replayed[0].negative;
  stored.positive[1 * 4 + 2] += 2;
  stored.positive[5 * 4 + 1] += 1;
  stored.negative[3 * 4 + 0] = 0;
  JournalReplayTaxel more = replayed[0];
  more.negative[3 * 4 + 0] += 1;
  const JournalMissing m = split_missing(stored, more, starts[0], params);
  EXPECT_EQ(m.track_starts, 1u);
  EXPECT_EQ(m.between_rows, 2u);
}

TEST(JournalReplay, SessionsLearnTheRunsWhoseOutcomesGiveTheirEventCounts) {
  // A stores 5 events on 2 taxels, touched (1), (2), (1), (1, 2), (2). B learned 2 events
  // that touched taxel 1 twice and taxel 2 once: only A's 3rd and 4th. C learned one that
  // touched taxel 1 only: A's 1st or 3rd, and it lies inside B's run: the 3rd. D stores 2
  // events and learned 7: A's 5 and its own. E's counts fit no run.
  const std::vector<std::pair<int, int>> touched{{1, 0}, {0, 1}, {1, 0}, {1, 1}, {0, 1}};
  std::vector<std::string> items;
  for (int k = 0; k < 2; ++k)
    for (const auto& t : touched)
      items.push_back(trajectory_json(0.0, 0.08, (k == 0 ? t.first : t.second) ? 1 : -1));
  const std::string a = session_json(5, items, {{3, 2}, {3, 2}});
  const std::string d = session_json(
      2, {trajectory_json(0, 0.08, 1), trajectory_json(0, 0.08, 1), trajectory_json(0, 0.08, -1),
          trajectory_json(0, 0.08, -1)},
      {{5, 2}, {3, 4}});
  const std::string json = "{\"A\":" + a + ",\"B\":" + shared_session_json("A", {{2, 0}, {1, 1}}) +
                           ",\"C\":" + shared_session_json("A", {{1, 0}, {0, 1}}) +
                           ",\"D\":" + d + ",\"E\":" + shared_session_json("A", {{0, 1}, {0, 1}}) +
                           "}";
  const auto sessions = read_journal_sessions(parse_json(json, "runs.json"));
  ASSERT_EQ(sessions.size(), 5u);
  const auto sel = select_learned_events(sessions);
  EXPECT_EQ(sel[0].describe(), "A #1-5");
  EXPECT_EQ(sel[1].describe(), "A #3-4");
  EXPECT_EQ(sel[1].candidates, 1);
  EXPECT_EQ(sel[2].describe(), "A #3");
  EXPECT_EQ(sel[2].candidates, 1);  // A's 1st would do too, but lies outside B's run
  EXPECT_EQ(sel[3].describe(), "A #1-5, D #1-2");
  EXPECT_EQ(sel[4].candidates, 0);
  const auto events = learned_events(sessions, sel[1]);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_TRUE(events[1][1].touched);  // A's 4th touched taxel 2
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
  bad.replace(bad.find("\"angl\":41.4096"), 14, "\"angl\":95.0000");
  EXPECT_THROW(read_journal_sessions(parse_json(bad, "bad.json")), Error);
  bad = fixture();
  bad.replace(bad.find("\"_cell_dims\":[2,2]"), 18, "\"_cell_dims\":[3,2]");
  EXPECT_THROW(read_journal_sessions(parse_json(bad, "bad.json")), Error);
  bad = fixture();
  bad.replace(bad.find("IDENTICAL_TO_A"), 14, "IDENTICAL_TO_Z");
  EXPECT_THROW(read_journal_sessions(parse_json(bad, "bad.json")), Error);
  // The caps: sessions (each one replays its events) and taxels per session.
  std::string many = "{";
  for (int i = 0; i <= kMaxJournalSessions; ++i)
    many += (i ? ",\"S" : "\"S") + std::to_string(i) + "\":{}";
  EXPECT_THROW(read_journal_sessions(parse_json(many + "}", "many.json")), Error);
  std::string taxels;
  for (int i = 0; i <= kMaxJournalTaxels; ++i) taxels += (i ? "," : "") + taxel_json(1, 1);
  EXPECT_THROW(read_journal_sessions(parse_json(
                   "{\"S\":{\"nEvents\":0,\"evnts\":\"none\",\"taxels\":{\"items\":[" +
                       taxels + "]}}}",
                   "wide.json")),
               Error);
}

// ---- The real data (skipped without ../shared/data) ----
struct RealReplay {
  std::vector<JournalSession> sessions;
  std::vector<JournalSelection> selections;
  std::vector<std::vector<JournalReplayTaxel>> journal, from_taxel;  // [session][taxel]
};

RealReplay replay_real(const std::filesystem::path& path) {
  RealReplay r;
  r.sessions = read_journal_sessions(read_json_file(path.string()));
  r.selections = select_learned_events(r.sessions);
  for (std::size_t i = 0; i < r.sessions.size(); ++i) {
    const auto events = learned_events(r.sessions, r.selections[i]);
    const PpsParams p = journal_params(r.sessions[i], events);
    r.journal.push_back(replay_journal(events, p, journal_convention(r.sessions[i])));
    JournalConvention c;
    c.origin = JournalOrigin::Taxel;
    r.from_taxel.push_back(replay_journal(events, p, c));
  }
  return r;
}

TEST(JournalReplay, TheRealSessionsLearnedTheseStoredEvents) {
  PERISKIN_REQUIRE_SHARED(path, "margin-of-safety/learning_process.json");
  const RealReplay r = replay_real(path);
  ASSERT_EQ(r.sessions.size(), 3u);
  EXPECT_EQ(r.selections[0].describe(), "E1 #18");
  EXPECT_EQ(r.selections[1].describe(), "E1 #15-18");
  EXPECT_EQ(r.selections[2].describe(), "E1 #1-37, E53 #1-16");
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(r.selections[i].candidates, 1) << r.sessions[i].name;
    for (std::size_t k = 0; k < 4; ++k) {  // the outcomes give posEv / negEv exactly
      EXPECT_EQ(r.journal[i][k].positive_events, r.sessions[i].taxels[k].positive_events);
      EXPECT_EQ(r.journal[i][k].negative_events, r.sessions[i].taxels[k].negative_events);
    }
  }
}

TEST(JournalReplay, TheRealCountsDifferOnlyBySamplesTheStoredTracksLack) {
  // Not equal (report.md explains what is left). Per taxel, the sum of differences, the
  // samples the replay misses at track starts and between the rows (split_missing), and
  // the bins where it counts more (E53: the 4th row of E1's 8th track); D measured from the
  // taxel is over twenty times worse.
  PERISKIN_REQUIRE_SHARED(path, "margin-of-safety/learning_process.json");
  const RealReplay r = replay_real(path);
  struct Expected {
    std::uint64_t sum, starts, between;
    int replay_more;
  };
  const Expected expected[3][4] = {
      {{2, 0, 2, 0}, {2, 0, 2, 0}, {2, 0, 2, 0}, {1, 0, 1, 0}},          // E1: E1's 18th event
      {{2, 0, 2, 0}, {2, 1, 1, 0}, {3, 1, 2, 0}, {2, 1, 1, 0}},          // E4
      {{14, 8, 5, 1}, {15, 9, 5, 1}, {14, 8, 5, 1}, {16, 11, 4, 1}}};  // E53
  std::uint64_t journal_sum = 0, taxel_sum = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    const auto events = learned_events(r.sessions, r.selections[i]);
    const PpsParams p = journal_params(r.sessions[i], events);
    const auto starts = journal_track_starts(events, p, journal_convention(r.sessions[i]));
    for (std::size_t k = 0; k < 4; ++k) {
      const JournalTaxel& st = r.sessions[i].taxels[k];
      std::uint64_t diff = 0;
      int replay_more = 0;
      const auto add = [&](const std::vector<std::uint32_t>& a, const std::vector<std::uint32_t>& b,
                           bool count_more) {
        std::uint64_t d = 0;
        for (std::size_t b_ = 0; b_ < a.size(); ++b_) {
          d += a[b_] > b[b_] ? a[b_] - b[b_] : b[b_] - a[b_];
          if (count_more && b[b_] > a[b_]) ++replay_more;
        }
        return d;
      };
      diff += add(st.positive, r.journal[i][k].positive, true);
      diff += add(st.negative, r.journal[i][k].negative, true);
      taxel_sum += add(st.positive, r.from_taxel[i][k].positive, false) +
                   add(st.negative, r.from_taxel[i][k].negative, false);
      journal_sum += diff;
      const JournalMissing m = split_missing(st, r.journal[i][k], starts[k], p);
      const Expected& e = expected[i][k];
      const std::string where = r.sessions[i].name + " taxel " + std::to_string(k + 1);
      EXPECT_EQ(diff, e.sum) << where;
      EXPECT_EQ(m.track_starts, e.starts) << where;
      EXPECT_EQ(m.between_rows, e.between) << where;
      EXPECT_EQ(replay_more, e.replay_more) << where;
    }
  }
  EXPECT_EQ(journal_sum, 75u);
  EXPECT_GT(taxel_sum, 20 * journal_sum);
}

}  // namespace
}  // namespace periskin
