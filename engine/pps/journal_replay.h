// The journal follow-up's real-robot learning (Roncone et al., PLoS ONE 2016, "Peripersonal
// space and margin of safety around the body"), replayed through Periskin's own learner.
//
// The data (../shared/data/margin-of-safety/learning_process.json, converted from the
// authors' MATLAB file) hold sessions on four taxels of the inner left forearm: per
// event and taxel the object's trajectory in that taxel's frame (Pos, Vel, about 10 Hz,
// ending at the contact) and whether that taxel was touched (Outcome); per taxel the
// D x TTC histograms the journal learned (posH, negH, 8 x 4 bins over [-0.1, 0.2] m x
// [0, 1.2] s) and how many events touched it (posEv) or not (negEv).
//
// What the journal counted (found by comparing the stored histograms with every
// candidate rule, see the README's "The journal's real-robot learning"):
//  - D and TTC of a sample are measured from the object's position at the contact (the
//    event's last filtered sample), not from the taxel: d = p - p_contact in the taxel's
//    frame, D = sgn(d . z)|d|, TTC = -|d|^2 / (d . v). The contact sample itself has
//    d = 0, so its TTC is 0/0 (NaN in MATLAB) and it is not counted;
//  - a sample counts when d is inside the 2015 receptive field with the file's angle
//    (`angl`, 41.41 degrees from the skin plane) and its cylinder of 2 D bins;
//  - every recorded sample of the event counts (no 3 s buffer), the filter's first one
//    included, and out-of-range D or TTC is dropped (not clamped to the edge bins);
//  - the sessions are snapshots of one learning: E53 learned all 53 events (the 37
//    stored with E1 and its own 16), E4 the only run of 4 stored events whose outcomes
//    give its posEv / negEv (E1's 15th to 18th), E1 the one event of that run with its
//    outcomes (E1's 18th).
//
// replay_journal() feeds each taxel's trajectories through PartLearner with the taxel
// placed at the contact point, so that Periskin's own D, TTC, field and binning apply;
// the journal's narrower field and the 0/0 sample are applied as the events are fed.
//
// [SECTION] Data   [SECTION] Learned events   [SECTION] Replay   [SECTION] What is left
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/json.h"
#include "core/math.h"
#include "pps/params.h"

namespace periskin {

// ---- [SECTION] Data ----------------------------------------------------------------------------
struct JournalTrajectory {   // one event seen from one taxel
  std::vector<double> time;  // s (the recorded clock of the raw positions)
  std::vector<Vec3> position, velocity;  // m, m/s, taxel frame (the journal's filtered ones)
  bool touched = false;                  // Outcome +1: this taxel was touched
};

struct JournalTaxel {  // what the journal learned for one taxel
  std::vector<std::uint32_t> positive, negative;  // row-major 8 x 4 (D rows, TTC columns)
  int positive_events = 0, negative_events = 0;
};

struct JournalSession {
  std::string name;                                   // "E1", "E4", "E53"
  int events_learned = 0;  // events its histograms learned from: posEv + negEv (1, 4, 53)
  std::vector<std::vector<JournalTrajectory>> events;  // [event][taxel], as stored
  std::string events_owner;  // the session that stores these events (E4: "E1")
  std::vector<JournalTaxel> taxels;
  PpsParams layout;  // its bins: 2D, D and TTC ranges and counts
  double field_angle_from_plane = 0;  // rad, the taxels' `angl`: the journal's receptive field
};

// Every session of the file (E1, E4, E53, ...). A session whose events are stored with
// another one ("IDENTICAL_TO_E1") gets that session's events. Throws Error naming the
// file, line, column and field on anything malformed; at most kMaxJournalSessions
// sessions of at most kMaxJournalTaxels taxels, kMaxJournalEvents events and
// kMaxJournalSamples samples per trajectory are read.
inline constexpr int kMaxJournalSessions = 64;
inline constexpr int kMaxJournalTaxels = 64;
inline constexpr int kMaxJournalEvents = 10000;
inline constexpr int kMaxJournalSamples = 100000;
std::vector<JournalSession> read_journal_sessions(const JsonValue& root);

// ---- [SECTION] Learned events ------------------------------------------------------------------
struct JournalEventRef {
  std::string owner;  // the session that stores it
  int index = 0;      // 0-based in that session's stored list
};

// Which stored events a session's histograms learned from.
struct JournalSelection {
  std::vector<JournalEventRef> events;
  // How many runs of stored events carry the session's outcome counts (posEv / negEv on
  // every taxel) within the allowed range: 1 when the choice is unique, 0 when none does
  // (then the first events_learned events are taken).
  int candidates = 0;
  std::string describe() const;  // "E1 #18", "E1 #15-18", "E1 #1-37, E53 #1-16" (1-based)
};

// For every session (same order): a session that stores fewer events than it learned
// also learned those of the one other session that makes up the difference (E53: E1's
// 37 first, then its own 16); one that stores more learned a run of consecutive stored
// events whose outcomes give its posEv / negEv on every taxel, and sessions that share
// their stored events are nested snapshots: the smaller one's run lies inside the
// larger one's (E1 inside E4). The first candidate run is taken.
std::vector<JournalSelection> select_learned_events(const std::vector<JournalSession>& sessions);

// The events of `selection`, [event][taxel].
std::vector<std::vector<JournalTrajectory>> learned_events(
    const std::vector<JournalSession>& sessions, const JournalSelection& selection);

// ---- [SECTION] Replay --------------------------------------------------------------------------
struct JournalReplayTaxel {
  std::vector<std::uint32_t> positive, negative;  // Periskin's counts, the journal's layout
  int positive_events = 0, negative_events = 0;   // events fed that touched it, and not
};

// Where D and TTC are measured from.
enum class JournalOrigin {
  ContactPoint,  // the journal's: the object's position at the contact (its last sample)
  Taxel,         // Periskin's: the taxel, with Periskin's own receptive field
};

struct JournalConvention {
  JournalOrigin origin = JournalOrigin::ContactPoint;
  // ContactPoint only: the journal's field, the 2015 test x^2 + y^2 < (z / tan a)^2 or
  // |z| <= 2 D bins and x^2 + y^2 < (2 D bins / tan a)^2 on d = p - p_contact.
  double field_angle_from_plane = deg2rad(41.4096);
};

// The journal's convention with the session's field angle.
JournalConvention journal_convention(const JournalSession& session);

// The journal's receptive field (above) on the displacement d from the contact point: the
// 2015 shape (ConeOrCylinder, pps/receptive_field.h) with the file's angle.
bool inside_journal_field(const Vec3& d, double angle_from_plane, double cylinder_height);

// Feeds `events` (in order) through PartLearner with `params` (its bins should be the
// session's layout), each taxel on its own (its trajectories are in its own frame).
std::vector<JournalReplayTaxel> replay_journal(
    const std::vector<std::vector<JournalTrajectory>>& events, const PpsParams& params,
    const JournalConvention& convention = {});

// ---- [SECTION] What is left -------------------------------------------------------------------
// Where the journal may have counted a track's start with another velocity. A stored track
// begins where the tracker's filter starts from zero: its first filtered position is a
// fraction of the first detection (the object at the taxel), its velocity 25 times that
// position, and the next rows are the filter's transient. At the first row d ~ -p_contact,
// so D is set by the contact point alone and does not depend on the velocity; TTC does.
// Per taxel and D bin (positive and negative events apart): how many of `events`' tracks
// start with a row inside the journal's field, with D in range, that the replay does not
// count (its stored TTC is out of range), i.e. how many samples of that D row a track
// start can account for.
struct JournalTrackStarts {
  std::vector<int> positive, negative;  // per D bin
};
std::vector<JournalTrackStarts> journal_track_starts(
    const std::vector<std::vector<JournalTrajectory>>& events, const PpsParams& params,
    const JournalConvention& convention = {});

// The samples `replayed` lacks against `stored` (summed over the bins where the stored count
// is the larger), by class: those a track start can account for (per outcome and D row, at
// most as many as `starts` holds there; an upper bound, as the D row is all it matches on)
// and the others, samples between the dump's rows.
struct JournalMissing {
  std::uint64_t track_starts = 0, between_rows = 0;
};
JournalMissing split_missing(const JournalTaxel& stored, const JournalReplayTaxel& replayed,
                             const JournalTrackStarts& starts, const PpsParams& params);

// The journal's setting for PartLearner: 2D over the session's bins, the 2015 field,
// every recorded sample (a step below the data's period), and a buffer and idle time as
// long as the longest of `events` (at most kMaxJournalBuffer s: older samples drop out).
inline constexpr double kMaxJournalBuffer = 90.0;
PpsParams journal_params(const JournalSession& session,
                         const std::vector<std::vector<JournalTrajectory>>& events);

}  // namespace periskin
