// What the world tells its readers besides its state: the event log (contacts,
// learning, showers, refusals) and the counters the panels and run summaries show.
#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <string>

#include "skin/skin_model.h"

namespace periskin {

// One line of the world's event log.
struct WorldEvent {
  double time = 0;
  std::string text;
};

// The most recent events (at most kCapacity) and how many were ever logged, so that a
// reader polling now and then can tell which ones are new.
class EventLog {
 public:
  static constexpr std::size_t kCapacity = 200;
  void add(double time, std::string text);
  const std::deque<WorldEvent>& events() const { return events_; }
  std::uint64_t logged() const { return logged_; }

 private:
  std::deque<WorldEvent> events_;
  std::uint64_t logged_ = 0;
};

struct WorldCounters {
  std::uint64_t contacts = 0;                         // contact onsets (object x part)
  std::map<SkinPartId, std::uint64_t> part_contacts;  // contact onsets per part
  std::uint64_t learned_events = 0;                   // contacts that produced examples
  std::uint64_t approaches = 0, approach_touches = 0, approach_misses = 0;
  std::uint64_t throws = 0;
  std::uint64_t refusals = 0;
};

}  // namespace periskin
