// Taxel probes: fixed-rate records of chosen taxels (the nearest object's
// distance D, the activation, the pressure) in simulated time. The GUI's live
// plots (paper Fig. 10) and the CSV logs of `periskin run` read the same records.
#pragma once

#include <cstddef>
#include <deque>
#include <limits>
#include <vector>

#include "sim/scene.h"

namespace periskin {

struct ProbeSample {
  double time = 0;  // s
  double distance =
      std::numeric_limits<double>::quiet_NaN();  // D of the most activating (else nearest
                                                 // in-RF) object, m; NaN when none
  double activation = 0;                         // 0..1
  double pressure = 0;                           // 0..255
};

class TaxelProbes {
 public:
  explicit TaxelProbes(double period = 0.01, std::size_t capacity = 6000);

  // Adds a probe (no duplicate); returns its index.
  std::size_t add(const TaxelRef& taxel);
  bool remove(const TaxelRef& taxel);
  void clear();
  const std::vector<TaxelRef>& taxels() const { return taxels_; }
  std::size_t size() const { return taxels_.size(); }
  const std::deque<ProbeSample>& samples(std::size_t i) const { return samples_[i]; }

  double period() const { return period_; }
  // True when a record is due at `time` (the World then calls record for each probe).
  bool due(double time) const { return time + 1e-9 >= next_; }
  void record(std::size_t i, const ProbeSample& s);
  void advance(double time);  // after recording: schedules the next record
  void reset_time();          // forget the schedule (after a world reset)

 private:
  double period_;
  std::size_t capacity_;
  double next_ = 0;
  std::vector<TaxelRef> taxels_;
  std::vector<std::deque<ProbeSample>> samples_;
};

}  // namespace periskin
