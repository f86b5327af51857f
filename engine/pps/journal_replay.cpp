#include "pps/journal_replay.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>

#include "core/error.h"
#include "core/validation.h"
#include "pps/event_learner.h"
#include "pps/part_representation.h"
#include "pps/receptive_field.h"
#include "pps/representation.h"

namespace periskin {

// ---- [SECTION] Data ----------------------------------------------------------------------------
namespace {

int integer(const JsonValue& v, int lo, int hi) {
  const double x = v.as_number();
  if (!(x >= lo && x <= hi) || x != std::floor(x))
    v.fail("expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
           "], got " + format_number(x));
  return static_cast<int>(x);
}

std::vector<Vec3> rows3(const JsonValue& v) {
  const auto& rows = v.as_array();
  if (rows.size() > static_cast<std::size_t>(kMaxJournalSamples))
    v.fail("more than " + std::to_string(kMaxJournalSamples) + " samples");
  std::vector<Vec3> out;
  for (const JsonValue& r : rows) {
    const std::vector<double> x = r.as_numbers();
    if (x.size() != 3) r.fail("expected 3 numbers (x y z), got " + std::to_string(x.size()));
    out.emplace_back(x[0], x[1], x[2]);
  }
  return out;
}

// Counts of an 8 x 4 (rows x columns) matrix, row-major, non-negative integers.
std::vector<std::uint32_t> counts(const JsonValue& v, int rows, int cols) {
  const auto m = v.as_matrix();
  if (static_cast<int>(m.size()) != rows || (rows > 0 && static_cast<int>(m[0].size()) != cols))
    v.fail("expected " + std::to_string(rows) + " x " + std::to_string(cols) + " counts");
  std::vector<std::uint32_t> out;
  for (const auto& row : m)
    for (double x : row) {
      if (!(x >= 0 && x <= 1e9) || x != std::floor(x)) v.fail("counts are non-negative integers");
      out.push_back(static_cast<std::uint32_t>(x));
    }
  return out;
}

JournalTrajectory trajectory(const JsonValue& item) {
  JournalTrajectory t;
  t.position = rows3(item.at("Pos"));
  t.velocity = rows3(item.at("Vel"));
  if (t.position.size() != t.velocity.size())
    item.at("Vel").fail("Vel has " + std::to_string(t.velocity.size()) + " rows, Pos " +
                        std::to_string(t.position.size()));
  t.touched = integer(item.at("Outcome"), -1, 1) > 0;
  // The recorded clock: the raw rows' first column. The filtered rows may hold a couple
  // more samples than the raw ones; they end at the contact, a sample period apart.
  const auto raw = item.at("PosRaw").as_matrix();
  double period = 0.1;
  if (raw.size() >= 2 && raw.front().size() >= 1) {
    const double span = raw.back()[0] - raw.front()[0];
    if (std::isfinite(span) && span > 0) period = span / static_cast<double>(raw.size() - 1);
  }
  const double end = raw.empty() || raw.back().empty() ? 0.0 : raw.back()[0];
  const std::size_t n = t.position.size();
  for (std::size_t k = 0; k < n; ++k)
    t.time.push_back(end - static_cast<double>(n - 1 - k) * period);
  return t;
}

// A MATLAB cell array [events x taxels], items in column-major order.
std::vector<std::vector<JournalTrajectory>> cell_events(const JsonValue& cell) {
  const std::vector<double> dims = cell.at("_cell_dims").as_numbers();
  if (dims.size() != 2) cell.at("_cell_dims").fail("expected [events, taxels]");
  const int events = integer(cell.at("_cell_dims").as_array()[0], 0, kMaxJournalEvents);
  const int taxels = integer(cell.at("_cell_dims").as_array()[1], 1, kMaxJournalTaxels);
  const auto& items = cell.at("items").as_array();
  if (items.size() != static_cast<std::size_t>(events) * taxels)
    cell.at("items").fail("expected " + std::to_string(events * taxels) + " items (" +
                          std::to_string(events) + " x " + std::to_string(taxels) + "), got " +
                          std::to_string(items.size()));
  std::vector<std::vector<JournalTrajectory>> out(static_cast<std::size_t>(events));
  for (int e = 0; e < events; ++e)
    for (int k = 0; k < taxels; ++k)
      out[static_cast<std::size_t>(e)].push_back(
          trajectory(items[static_cast<std::size_t>(k) * events + e]));
  return out;
}

}  // namespace

std::vector<JournalSession> read_journal_sessions(const JsonValue& root) {
  std::vector<JournalSession> sessions;
  if (root.keys().size() > static_cast<std::size_t>(kMaxJournalSessions))
    root.fail("more than " + std::to_string(kMaxJournalSessions) + " sessions");
  for (const std::string& name : root.keys()) {
    const JsonValue& s = root.at(name);
    JournalSession js;
    js.name = name;
    (void)integer(s.at("nEvents"), 0, kMaxJournalEvents);  // the session's, not the learned
    const auto& taxels = s.at("taxels").at("items").as_array();
    if (taxels.empty()) s.at("taxels").fail("a session needs at least one taxel");
    if (taxels.size() > static_cast<std::size_t>(kMaxJournalTaxels))
      s.at("taxels").fail("more than " + std::to_string(kMaxJournalTaxels) + " taxels");
    const JsonValue& t0 = taxels.front();
    js.layout = PpsParams::two_dimensional();
    const std::vector<double> ext_d = t0.at("extX").as_numbers(), ext_t = t0.at("extY").as_numbers();
    if (ext_d.size() != 2 || ext_t.size() != 2) t0.fail("extX and extY are [min max]");
    js.layout.d_min = ext_d[0];
    js.layout.d_max = ext_d[1];
    js.layout.ttc_min = ext_t[0];
    js.layout.ttc_max = ext_t[1];
    js.layout.d_bins = integer(t0.at("nSamplX"), 1, 1000);
    js.layout.ttc_bins = integer(t0.at("nSamplY"), 1, 1000);
    js.layout.validate(t0.where());
    // The journal's receptive field angle (from the skin plane); the 2015 code's 40
    // degrees when the file does not give it.
    js.field_angle_from_plane = deg2rad(40.0);
    if (const JsonValue* a = t0.find("angl")) {
      const double deg = a->as_number();
      if (!(deg > 0.0 && deg < 90.0)) a->fail("expected an angle in (0, 90) degrees");
      js.field_angle_from_plane = deg2rad(deg);
    }
    for (const JsonValue& t : taxels) {
      JournalTaxel jt;
      jt.positive = counts(t.at("posH"), js.layout.d_bins, js.layout.ttc_bins);
      jt.negative = counts(t.at("negH"), js.layout.d_bins, js.layout.ttc_bins);
      jt.positive_events = integer(t.at("posEv"), 0, kMaxJournalEvents);
      jt.negative_events = integer(t.at("negEv"), 0, kMaxJournalEvents);
      js.events_learned = std::max(js.events_learned, jt.positive_events + jt.negative_events);
      js.taxels.push_back(std::move(jt));
    }
    const JsonValue& ev = s.at("evnts");
    if (ev.is_object()) {
      js.events = cell_events(ev);
      js.events_owner = js.name;
      for (const auto& e : js.events)
        if (e.size() != js.taxels.size())
          ev.fail("events of " + std::to_string(e.size()) + " taxels for " +
                  std::to_string(js.taxels.size()) + " taxels");
    }
    sessions.push_back(std::move(js));
  }
  // "IDENTICAL_TO_E1 (removed to save space)": the events of the session named there.
  for (JournalSession& js : sessions) {
    const JsonValue& ev = root.at(js.name).at("evnts");
    if (!ev.is_string()) continue;
    const std::string& note = ev.as_string();
    const std::string prefix = "IDENTICAL_TO_";
    if (note.rfind(prefix, 0) != 0) ev.fail("expected the events or 'IDENTICAL_TO_<session>'");
    const std::string other = note.substr(prefix.size(), note.find(' ') - prefix.size());
    const auto it = std::find_if(sessions.begin(), sessions.end(),
                                 [&](const JournalSession& o) { return o.name == other; });
    if (it == sessions.end() || it->events.empty())
      ev.fail("refers to session '" + other + "', which stores no events");
    js.events = it->events;
    js.events_owner = it->name;
  }
  return sessions;
}

// ---- [SECTION] Learned events ------------------------------------------------------------------
std::string JournalSelection::describe() const {
  std::string out;
  std::size_t i = 0;
  while (i < events.size()) {
    std::size_t j = i;  // the run of consecutive indices of one owner starting at i
    while (j + 1 < events.size() && events[j + 1].owner == events[i].owner &&
           events[j + 1].index == events[j].index + 1)
      ++j;
    if (!out.empty()) out += ", ";
    out += events[i].owner + " #" + std::to_string(events[i].index + 1);
    if (j > i) out += "-" + std::to_string(events[j].index + 1);
    i = j + 1;
  }
  return out.empty() ? "none" : out;
}

namespace {

// The stored events a session can have learned from, in order.
std::vector<JournalEventRef> event_pool(const std::vector<JournalSession>& sessions,
                                        const JournalSession& s) {
  const auto refs = [](const JournalSession& owner) {
    std::vector<JournalEventRef> r;
    for (std::size_t i = 0; i < owner.events.size(); ++i)
      r.push_back({owner.events_owner, static_cast<int>(i)});
    return r;
  };
  std::vector<JournalEventRef> pool = refs(s);
  if (static_cast<int>(pool.size()) >= s.events_learned) return pool;
  // Fewer stored than learned: the one other recording that makes up the difference
  // (its events first: the order does not change the counts).
  for (const JournalSession& o : sessions)
    if (o.events_owner != s.events_owner && o.name == o.events_owner && !o.events.empty() &&
        o.events.front().size() == s.taxels.size() &&
        pool.size() + o.events.size() == static_cast<std::size_t>(s.events_learned)) {
      std::vector<JournalEventRef> both = refs(o);
      both.insert(both.end(), pool.begin(), pool.end());
      return both;
    }
  return pool;
}

const JournalTrajectory& trajectory_of(const std::vector<JournalSession>& sessions,
                                       const JournalEventRef& ref, std::size_t taxel) {
  for (const JournalSession& s : sessions)
    if (s.name == ref.owner) return s.events.at(static_cast<std::size_t>(ref.index)).at(taxel);
  throw Error("no session '" + ref.owner + "' stores events");
}

// Per taxel, how many of pool[0, i) touched it: touched[k][i] (a run's counts in O(1), so
// that choosing among all runs of a long session stays linear).
std::vector<std::vector<int>> touched_prefix(const std::vector<JournalSession>& sessions,
                                             const JournalSession& s,
                                             const std::vector<JournalEventRef>& pool) {
  std::vector<std::vector<int>> prefix(s.taxels.size(), std::vector<int>(pool.size() + 1, 0));
  for (std::size_t k = 0; k < s.taxels.size(); ++k)
    for (std::size_t e = 0; e < pool.size(); ++e)
      prefix[k][e + 1] = prefix[k][e] + (trajectory_of(sessions, pool[e], k).touched ? 1 : 0);
  return prefix;
}

// The run pool[start, start + n) carries the session's posEv / negEv on every taxel.
bool outcomes_match(const JournalSession& s, const std::vector<std::vector<int>>& prefix,
                    std::size_t start, std::size_t n) {
  for (std::size_t k = 0; k < s.taxels.size(); ++k) {
    const int pos = prefix[k][start + n] - prefix[k][start];
    const int neg = static_cast<int>(n) - pos;
    if (pos != s.taxels[k].positive_events || neg != s.taxels[k].negative_events) return false;
  }
  return true;
}

}  // namespace

std::vector<JournalSelection> select_learned_events(const std::vector<JournalSession>& sessions) {
  std::vector<JournalSelection> out(sessions.size());
  // Larger snapshots first, so that a smaller one sharing their events lies inside them.
  std::vector<std::size_t> order(sessions.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return sessions[a].events_learned > sessions[b].events_learned;
  });
  // The runs chosen so far: a smaller snapshot of the same stored events lies inside the
  // run of the nearest larger one.
  struct Chosen {
    std::string owner;
    int learned = 0;
    std::size_t first = 0, last = 0;  // [first, last) in the pool
  };
  std::vector<Chosen> chosen_runs;
  for (std::size_t i : order) {
    const JournalSession& s = sessions[i];
    const std::vector<JournalEventRef> pool = event_pool(sessions, s);
    const std::size_t n = static_cast<std::size_t>(std::max(0, s.events_learned));
    JournalSelection& sel = out[i];
    if (pool.size() <= n) {
      sel.events = pool;
      sel.candidates = 1;
      continue;
    }
    std::size_t lo = 0, hi = pool.size();
    const Chosen* enclosing = nullptr;
    for (const Chosen& c : chosen_runs)
      if (c.owner == s.events_owner && c.learned > s.events_learned &&
          (!enclosing || c.learned < enclosing->learned))
        enclosing = &c;
    if (enclosing) std::tie(lo, hi) = std::pair{enclosing->first, enclosing->last};
    const auto prefix = touched_prefix(sessions, s, pool);
    std::size_t chosen = lo;
    for (std::size_t start = lo; start + n <= hi; ++start)
      if (outcomes_match(s, prefix, start, n)) {
        if (sel.candidates == 0) chosen = start;
        ++sel.candidates;
      }
    sel.events.assign(pool.begin() + static_cast<std::ptrdiff_t>(chosen),
                      pool.begin() + static_cast<std::ptrdiff_t>(chosen + n));
    chosen_runs.push_back({s.events_owner, s.events_learned, chosen, chosen + n});
  }
  return out;
}

std::vector<std::vector<JournalTrajectory>> learned_events(
    const std::vector<JournalSession>& sessions, const JournalSelection& selection) {
  std::vector<std::vector<JournalTrajectory>> events;
  for (const JournalEventRef& ref : selection.events) {
    for (const JournalSession& s : sessions)
      if (s.name == ref.owner) {
        events.push_back(s.events.at(static_cast<std::size_t>(ref.index)));
        break;
      }
  }
  return events;
}

// ---- [SECTION] Replay --------------------------------------------------------------------------
JournalConvention journal_convention(const JournalSession& session) {
  JournalConvention c;
  c.field_angle_from_plane = session.field_angle_from_plane;
  return c;
}

bool inside_journal_field(const Vec3& d, double angle_from_plane, double cylinder_height) {
  return ConeOrCylinder::from_angle(angle_from_plane, cylinder_height)
      .contains(d.x() * d.x() + d.y() * d.y(), d.z());
}

PpsParams journal_params(const JournalSession& session,
                         const std::vector<std::vector<JournalTrajectory>>& events) {
  PpsParams p = session.layout;
  p.modality = Modality::D2;
  p.rf.preset = RfPreset::Original;
  p.sample_step = 0.01;  // below the data's period: every recorded sample is taken
  double longest = 0.0;
  for (const auto& e : events)
    for (const JournalTrajectory& t : e)
      if (t.time.size() >= 2) longest = std::max(longest, t.time.back() - t.time.front());
  // The journal counted the whole event: the buffer holds it, and the object may stay
  // out of every field that long (filter start near the skin, then far away).
  p.buffer_length = std::clamp(longest + 1.0, 3.0, kMaxJournalBuffer);
  p.idle_clear = p.buffer_length;
  p.sigma_bins = 0.75;  // the journal's plots
  p.use_object_radius = false;  // the data give the object's centre only
  return p;
}

std::vector<JournalReplayTaxel> replay_journal(
    const std::vector<std::vector<JournalTrajectory>>& events, const PpsParams& params,
    const JournalConvention& convention) {
  const std::size_t taxels = events.empty() ? 0 : events.front().size();
  std::vector<JournalReplayTaxel> out(taxels);
  const bool from_contact = convention.origin == JournalOrigin::ContactPoint;
  // The journal's field: the 2015 shape with the file's angle and 2 bins of cylinder.
  const ConeOrCylinder field =
      ConeOrCylinder::from_angle(convention.field_angle_from_plane, 2.0 * params.d_bin_width());
  // Each taxel alone (its trajectory is in its own frame), with a second taxel far away
  // that stands for "the rest of the part": touched when this one is not.
  const std::vector<int> mapping{0, 1};
  for (std::size_t k = 0; k < taxels; ++k) {
    PartRepresentation part("journal", params, mapping, {0, 1});
    PartLearner learner(part);
    double clock = 0.0;  // events one after the other on one clock, apart by more than the buffer
    int object = 0;
    for (const auto& event : events) {
      if (event.size() != taxels) throw Error("an event holds another number of taxels");
      const JournalTrajectory& t = event[k];
      ++object;
      learner.clear();
      // The taxel at the contact point (the journal's origin of D and TTC) or where it is.
      const Vec3 origin = from_contact && !t.position.empty() ? t.position.back() : Vec3::Zero();
      const TaxelPose poses[2] = {{origin, Vec3::UnitZ()},
                                  {origin + Vec3(100, 0, 0), Vec3::UnitZ()}};
      const double start = clock - (t.time.empty() ? 0.0 : t.time.front());
      for (std::size_t i = 0; i < t.position.size(); ++i) {
        if (from_contact) {
          const Vec3 d = t.position[i] - origin;
          if (d.isZero(0.0)) continue;  // the contact sample: TTC 0/0, not counted
          if (!field.contains(d.x() * d.x() + d.y() * d.y(), d.z())) continue;
        }
        const PerceivedObject o(object, t.position[i], t.velocity[i], -1.0);
        learner.observe(start + t.time[i], poses, std::span(&o, 1));
      }
      const double contact = start + (t.time.empty() ? 0.0 : t.time.back());
      const int touched[1] = {t.touched ? 0 : 1};
      learner.learn_contact(contact, object, touched, part);
      (t.touched ? out[k].positive_events : out[k].negative_events) += 1;
      clock = contact + params.buffer_length + params.idle_clear + 10.0;
    }
    out[k].positive = part.representation(0).positive_counts();
    out[k].negative = part.representation(0).negative_counts();
  }
  return out;
}

// ---- [SECTION] What is left -------------------------------------------------------------------
std::vector<JournalTrackStarts> journal_track_starts(
    const std::vector<std::vector<JournalTrajectory>>& events, const PpsParams& params,
    const JournalConvention& convention) {
  const std::size_t taxels = events.empty() ? 0 : events.front().size();
  const ConeOrCylinder field =
      ConeOrCylinder::from_angle(convention.field_angle_from_plane, 2.0 * params.d_bin_width());
  const BinAxis d_axis{params.d_min, params.d_max, params.d_bins};
  const BinAxis ttc_axis{params.ttc_min, params.ttc_max, params.ttc_bins};
  std::vector<JournalTrackStarts> out(taxels);
  for (std::size_t k = 0; k < taxels; ++k) {
    out[k].positive.assign(static_cast<std::size_t>(params.d_bins), 0);
    out[k].negative.assign(static_cast<std::size_t>(params.d_bins), 0);
    for (const auto& event : events) {
      if (event.size() != taxels) throw Error("an event holds another number of taxels");
      const JournalTrajectory& t = event[k];
      if (t.position.size() < 2) continue;
      const Vec3 d = t.position.front() - t.position.back();
      if (d.isZero(0.0) || !field.contains(d.x() * d.x() + d.y() * d.y(), d.z())) continue;
      const int i = d_axis.index_of(signed_distance(d));
      if (i < 0 || ttc_axis.index_of(time_to_contact(d, t.velocity.front())) >= 0) continue;
      ++(t.touched ? out[k].positive : out[k].negative)[static_cast<std::size_t>(i)];
    }
  }
  return out;
}

JournalMissing split_missing(const JournalTaxel& stored, const JournalReplayTaxel& replayed,
                             const JournalTrackStarts& starts, const PpsParams& params) {
  JournalMissing m;
  const auto add = [&](const std::vector<std::uint32_t>& st, const std::vector<std::uint32_t>& rp,
                       const std::vector<int>& start) {
    for (int i = 0; i < params.d_bins; ++i) {
      std::uint64_t missing = 0;
      for (int j = 0; j < params.ttc_bins; ++j) {
        const std::size_t b = static_cast<std::size_t>(i * params.ttc_bins + j);
        if (b < st.size() && b < rp.size() && st[b] > rp[b]) missing += st[b] - rp[b];
      }
      const std::size_t row = static_cast<std::size_t>(i);
      const std::uint64_t can =
          static_cast<std::uint64_t>(std::max(0, row < start.size() ? start[row] : 0));
      m.track_starts += std::min(missing, can);
      m.between_rows += missing - std::min(missing, can);
    }
  };
  add(stored.positive, replayed.positive, starts.positive);
  add(stored.negative, replayed.negative, starts.negative);
  return m;
}

}  // namespace periskin
