#include "perception/stereo_perception.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/validation.h"

namespace periskin {

void StereoPerceptionParams::validate() const {
  FieldCheck("perception").in_range("rate", rate, Interval::closed(1, 120), "Hz");
  pipeline.validate();
}

namespace {
const StereoPerceptionParams& validated(const StereoPerceptionParams& p) {
  p.validate();
  return p;
}
}  // namespace

StereoPerception::StereoPerception(const StereoPerceptionParams& params, std::uint64_t seed)
    : params_(validated(params)), pipeline_(params.pipeline, seed) {}

void StereoPerception::update(double time, std::span<const TrueObject> /*truth*/, Rng& /*rng*/) {
  // The eyes open at their first tick: plugged in mid-run (a live switch from the
  // oracle), the pairs before it were never due.
  if (!started_) next_due_ = std::max(next_due_, time);
  started_ = true;
  // A pair more than one period overdue is not coming: count it, keep the clock.
  while (time > next_due_ + period() + 1e-9) {
    ++missed_;
    next_due_ += period();
  }
}

void StereoPerception::take_images(const EyeImages& e) {
  if (!e.left || !e.right) throw Error("a stereo pair needs both images");
  pipeline_.process(e.stamp, {e.left, e.believed_left, e.left_intrinsics},
                    {e.right, e.believed_right, e.right_intrinsics});
  ++pairs_;
  // The next camera time after this pair, on the fixed clock (no drift).
  next_due_ = (std::floor(e.stamp / period() + 1e-6) + 1.0) * period();
}

}  // namespace periskin
