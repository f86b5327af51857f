// The journal follow-up's real-robot learning (Roncone et al., PLoS ONE 2016, "Peripersonal
// space and margin of safety around the body"), replayed through Periskin's own learner.
//
// The data (../shared/data/margin-of-safety/learning_process.json, converted from the
// authors' MATLAB file) hold sessions on four taxels of the inner left forearm: per
// event and taxel the object's trajectory in that taxel's frame (Pos, Vel, about 10 Hz,
// ending at the contact) and whether that taxel was touched (Outcome); per taxel the
// D x TTC histograms the journal learned (posH, negH, 8 x 4 bins over [-0.1, 0.2] m x
// [0, 1.2] s). Session E53 learned from 53 events: the 16 stored with it and the 37 of
// the session stored as E1 (same day; E4 shares E1's events).
//
// replay_journal() feeds the events, one taxel at a time (each taxel's trajectory is in
// its own frame), through PartLearner: a contact on that taxel makes its in-field
// samples positives, a contact elsewhere negatives, exactly as on the simulated skin.
//
// [SECTION] Data   [SECTION] Replay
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
  std::vector<JournalTaxel> taxels;
  PpsParams layout;  // its bins: 2D, D and TTC ranges and counts
};

// Every session of the file (E1, E4, E53, ...). A session whose events are stored with
// another one ("IDENTICAL_TO_E1") gets that session's events. Throws Error naming the
// file, line, column and field on anything malformed; at most kMaxJournalEvents events
// and kMaxJournalSamples samples per trajectory are read.
inline constexpr int kMaxJournalEvents = 10000;
inline constexpr int kMaxJournalSamples = 100000;
std::vector<JournalSession> read_journal_sessions(const JsonValue& root);

// ---- [SECTION] Replay --------------------------------------------------------------------------
struct JournalReplayTaxel {
  std::vector<std::uint32_t> positive, negative;  // Periskin's counts, the journal's layout
  int positive_events = 0, negative_events = 0;   // events fed that touched it, and not
};

// Feeds `events` (in order) through PartLearner with `params` (its bins should be the
// session's layout). Trajectories with non-finite samples are skipped sample by sample.
std::vector<JournalReplayTaxel> replay_journal(
    const std::vector<std::vector<JournalTrajectory>>& events, const PpsParams& params);

// The journal's setting for PartLearner: 2D over the session's bins, Periskin's
// sampling at the data's rate (every recorded sample), the buffer of the paper (3 s).
PpsParams journal_params(const JournalSession& session);

}  // namespace periskin
