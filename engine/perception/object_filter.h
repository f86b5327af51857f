// The Kalman filter of the tracked object in the root frame (cv::KalmanFilter):
// position and velocity (and acceleration, for the constant-acceleration
// model) from triangulated points that arrive at irregular times, each with
// its own covariance (stereo depth is much less certain than direction).
// Measurements whose innovation fails a chi-square gate are rejected and
// counted; after max_outliers of them in a row the filter restarts on the next.
//
// Internal to perception (OpenCV types inside).
#pragma once

#include <memory>

#include "core/math.h"
#include "perception/stereo_params.h"

namespace periskin {

class ObjectFilter {
 public:
  explicit ObjectFilter(const FilterParams& params = {});
  ~ObjectFilter();
  ObjectFilter(ObjectFilter&&) noexcept;
  ObjectFilter& operator=(ObjectFilter&&) noexcept;

  enum class Update { Started, Accepted, Gated, Restarted };
  // A measurement at `time` (s, not earlier than the last one) with its covariance (m^2).
  Update update(double time, const Vec3& position, const Mat3& covariance);
  void reset();

  bool started() const { return started_; }
  double last_update() const { return last_update_; }
  // The state predicted to `time` (no change to the filter).
  Vec3 position(double time) const;
  Vec3 velocity(double time) const;
  Vec3 position() const { return position(last_update_); }
  Vec3 velocity() const { return velocity(last_update_); }
  const FilterParams& params() const { return params_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  FilterParams params_;
  bool started_ = false;
  double last_update_ = 0;
  int outliers_ = 0;
};

}  // namespace periskin
