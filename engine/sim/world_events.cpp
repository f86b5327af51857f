#include "sim/world_events.h"

namespace periskin {

void EventLog::add(double time, std::string text) {
  events_.push_back({time, std::move(text)});
  ++logged_;
  while (events_.size() > kCapacity) events_.pop_front();
}

}  // namespace periskin
