// summary.md of a run: what ran, how fast, what was learned, how each approach ended.
// `periskin run`, its session replay and a recorded window session write it alike, so
// that a session and its replay can be compared (all but the wall-clock figures of the
// "simulated" line).
#pragma once

#include <cstdint>
#include <string>

#include "sim/world.h"

namespace periskin::app {

struct RunDescription {
  std::string name;        // the scene's
  std::string scene_file;  // as given
  std::uint64_t seed = 1;
  double wall = 0;          // s the run took (wall clock)
  bool controlled = false;  // a controller ran: the summary shows control.png
  std::string perception;   // markdown after the approaches (the eyes' section; empty: none)
};

std::string run_summary(const World& world, const RunDescription& run);

}  // namespace periskin::app
