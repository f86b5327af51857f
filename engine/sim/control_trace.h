// A record of the margin of safety at work, for the paper's Figs. 10 and 11:
// at a fixed period, the activation of every activated taxel and the distance D
// of the object it sees, what the controller commands, and the touches.
// `periskin run` draws the figure from it; the scenario tests measure with it.
#pragma once

#include <cstdint>
#include <map>
#include <set>
#include <utility>
#include <vector>

#include "sim/scene.h"

namespace periskin {

class World;

struct ControlTraceSample {
  double time = 0;
  ControlPhase phase = ControlPhase::Idle;
  double commanded_speed = 0;  // |commanded velocity of P|, m/s
  int active_part = -1;        // index into the skin parts, -1 when none
  double max_pressure = 0;     // over every slot of every part (0..255): a touch when > 0
};

// A taxel: (part index, index into SkinPart::taxels).
using TraceTaxel = std::pair<std::size_t, std::size_t>;

class ControlTrace {
 public:
  explicit ControlTrace(double period = 0.01);
  // Records a sample when one is due (call after every World::step).
  void record(const World& world);

  double period() const { return period_; }
  const std::vector<ControlTraceSample>& samples() const { return samples_; }
  // The taxels that voted at least once, and how many samples each voted in.
  const std::map<TraceTaxel, std::uint64_t>& voters() const { return voters_; }
  // One value per sample for a taxel: its activation (0 when not activated) and the
  // D of its most activating object (NaN when it saw none).
  std::vector<double> activation(const TraceTaxel& taxel) const;
  std::vector<double> distance(const TraceTaxel& taxel) const;

 private:
  struct Reading {
    std::uint32_t sample;
    float activation, distance;
  };
  double period_;
  double next_ = 0;
  std::vector<ControlTraceSample> samples_;
  std::map<TraceTaxel, std::vector<Reading>> readings_;  // activated taxels only (sparse)
  std::map<TraceTaxel, std::uint64_t> voters_;
};

}  // namespace periskin
