// summary.md's section on the robot's eyes: what a stereo perception saw and how far it was
// off. `periskin run` (and its session replay) and a recorded window session keep the same
// tally, tick by tick, so that a session and its replay write the same section.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sim/world.h"

namespace periskin::app {

class EyesTally {
 public:
  // After every tick of the World. At a new eye pair (the World's own count of the pairs its
  // perception took, World::counters().eye_pairs, not a host's renderer's), the distance of
  // each simulated object to the nearest perceived one is a sample (none perceived: the
  // object counts as not tracked).
  void after_tick(const World& world);

  // The section ("\n## Perception: the robot's eyes\n..."), with the approaches' table;
  // empty unless the World perceives through its eyes now.
  std::string section(const World& world) const;

  std::size_t samples() const { return errors_.size(); }

 private:
  struct Sample {
    double time = 0, error = 0;  // s, m
  };
  std::vector<Sample> errors_;
  std::uint64_t untracked_ = 0, pairs_ = 0;
};

}  // namespace periskin::app
