// A record of the margin of safety at work, for the paper's Figs. 10 and 11: at
// a fixed period, for every triangle module (virtual taxel) the activation of its
// most activated taxel and the distance D of the nearest object in its field,
// what the controller commands, and the touches. The taxels vote one by one; the
// record groups them by module so that a figure shows a handful of lines, as the
// paper's do. `periskin run` draws the figure; the scenario tests measure with it.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "sim/object_movers.h"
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

// A module: (part index, index into SkinPps::virtual_ids of that part).
using TraceModule = std::pair<std::size_t, std::size_t>;

// How one approach looked to the module that reacted first (the paper's Figs. 10/11
// read per approach): the module whose activation crossed the threshold first or, when
// none did, the one whose field the object entered first. "Entered": the first sample of
// the unbroken stretch in the module's field that leads to the crossing (or of the
// first stretch); with the paper's setting the activation there is small and rises as
// the object comes closer, with a probability-normalised curve it steps up on entry.
struct ApproachActivation {
  static constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
  std::optional<TraceModule> module;  // none: the object entered no field
  double entry_time = kNone;          // s
  double entry_distance = kNone;      // D on entry, m
  double entry_activation = kNone;
  double crossing_time = kNone;  // s; NaN: the threshold was never crossed
  double crossing_distance = kNone;  // D when the activation reached the threshold, m
  double peak_activation = 0;        // the module's highest during the approach
  // Its activation once the object was kRiseDepth inside the entry (NaN when it never got
  // that far in the unbroken stretch): how much of the way to the threshold the activation
  // went at once. A curve with a far plateau jumps to the plateau within that depth.
  double activation_inside = kNone;
  bool crossed() const { return !std::isnan(crossing_time); }
  // The paper's Figs. 10/11: the activation ROSE as the object came closer when it was
  // below the threshold on entry and reached it at least kRiseDepth further in. Two
  // kernel widths (sigma is one 1.5 cm bin): a curve that steps up at the edge of the
  // field, once smoothed, still crosses within about one kernel width of the entry.
  static constexpr double kRiseDepth = 0.03;  // m
  bool rose(double threshold) const {
    return crossed() && entry_activation < threshold &&
           entry_distance - crossing_distance >= kRiseDepth;
  }
};

class ControlTrace {
 public:
  explicit ControlTrace(double period = 0.01);
  // Records a sample when one is due (call after every World::step).
  void record(const World& world);

  double period() const { return period_; }
  const std::vector<ControlTraceSample>& samples() const { return samples_; }
  // The modules one of whose taxels voted, with the number of samples they voted in.
  const std::map<TraceModule, std::uint64_t>& voters() const { return voters_; }
  // One value per sample: the module's activation (its most activated taxel; 0 when
  // none) and D of the nearest object in its virtual taxel's field (NaN when none).
  std::vector<double> activation(const TraceModule& m) const;
  std::vector<double> distance(const TraceModule& m) const;
  // One per approach, read over [start, end] of each (see ApproachActivation).
  std::vector<ApproachActivation> approach_activations(std::span<const ApproachOutcome> approaches,
                                                       double threshold) const;

 private:
  struct Reading {
    std::uint32_t sample;
    float activation, distance;
  };
  double period_;
  double next_ = 0;
  std::vector<ControlTraceSample> samples_;
  std::map<TraceModule, std::vector<Reading>> readings_;  // modules with something to show (sparse)
  std::map<TraceModule, std::uint64_t> voters_;
  std::vector<std::vector<int>>
      module_of_taxel_;  // per part, per taxel: index into virtual_ids, -1
};

}  // namespace periskin
