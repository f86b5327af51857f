#include "perception/object_filter.h"

#include <cmath>
#include <string>

#include <opencv2/video/tracking.hpp>

#include "core/error.h"
#include "core/validation.h"

namespace periskin {

void FilterParams::validate() const {
  const FieldCheck check("perception.stereo.filter");
  check.in_range("process_noise", process_noise, Interval::closed(1e-6, 1000));
  check.in_range("gate", gate, Interval::closed(1, 1e6));
  check.count("max_outliers", max_outliers, 1, 1000);
  check.in_range("max_coast", max_coast, Interval::closed(0, 10), "s");
  check.in_range("radius_smoothing", radius_smoothing, Interval::closed(0.001, 1));
}

namespace {
int order(MotionModel m) {
  return m == MotionModel::ConstantVelocity ? 2 : 3;
}

// Per axis: the transition of (position, velocity[, acceleration]) over dt and the
// process noise of white acceleration (or jerk) of spectral density q^2.
void per_axis(MotionModel m, double dt, double q, cv::Matx33d& f, cv::Matx33d& noise) {
  const double q2 = q * q, t2 = dt * dt, t3 = t2 * dt, t4 = t3 * dt, t5 = t4 * dt;
  f = cv::Matx33d::eye();
  noise = cv::Matx33d::zeros();
  f(0, 1) = dt;
  if (m == MotionModel::ConstantVelocity) {
    noise(0, 0) = t3 / 3 * q2;
    noise(0, 1) = noise(1, 0) = t2 / 2 * q2;
    noise(1, 1) = dt * q2;
    return;
  }
  f(0, 2) = t2 / 2;
  f(1, 2) = dt;
  const double n[3][3] = {{t5 / 20, t4 / 8, t3 / 6}, {t4 / 8, t3 / 3, t2 / 2}, {t3 / 6, t2 / 2, dt}};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) noise(r, c) = n[r][c] * q2;
}
}  // namespace

struct ObjectFilter::Impl {
  cv::KalmanFilter kf;
  int states = 6;
  Vec3 component(int derivative, double dt, MotionModel m) const {
    // statePost predicted by dt (no noise): x_k + v dt (+ a dt^2 / 2).
    const cv::Mat& s = kf.statePost;
    const int n = order(m);
    Vec3 out;
    for (int axis = 0; axis < 3; ++axis) {
      const int b = axis * n;
      double p = s.at<double>(b), v = s.at<double>(b + 1), a = n == 3 ? s.at<double>(b + 2) : 0;
      out[axis] = derivative == 0 ? p + v * dt + 0.5 * a * dt * dt : v + a * dt;
    }
    return out;
  }
};

ObjectFilter::ObjectFilter(const FilterParams& params)
    : impl_(std::make_unique<Impl>()), params_(params) {
  params_.validate();
  impl_->states = 3 * order(params_.model);
  impl_->kf.init(impl_->states, 3, 0, CV_64F);
}

ObjectFilter::~ObjectFilter() = default;
ObjectFilter::ObjectFilter(ObjectFilter&&) noexcept = default;
ObjectFilter& ObjectFilter::operator=(ObjectFilter&&) noexcept = default;

void ObjectFilter::reset() {
  started_ = false;
  outliers_ = 0;
}

Vec3 ObjectFilter::position(double time) const {
  if (!started_) return Vec3::Constant(std::nan(""));
  return impl_->component(0, time - last_update_, params_.model);
}

Vec3 ObjectFilter::velocity(double time) const {
  if (!started_) return Vec3::Constant(std::nan(""));
  return impl_->component(1, time - last_update_, params_.model);
}

ObjectFilter::Update ObjectFilter::update(double time, const Vec3& z, const Mat3& r) {
  if (!std::isfinite(time) || !z.allFinite() || !r.allFinite())
    throw Error("ObjectFilter::update needs finite values");
  cv::KalmanFilter& kf = impl_->kf;
  const int n = order(params_.model), states = impl_->states;
  cv::Mat rm(3, 3, CV_64F);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) rm.at<double>(i, j) = r(i, j);
  kf.measurementNoiseCov = rm;
  kf.measurementMatrix = cv::Mat::zeros(3, states, CV_64F);
  for (int axis = 0; axis < 3; ++axis) kf.measurementMatrix.at<double>(axis, axis * n) = 1;

  const bool restart = started_ && outliers_ >= params_.max_outliers;
  if (!started_ || restart) {
    // At rest where it was seen, with a velocity as uncertain as a thrown object's.
    kf.statePost = cv::Mat::zeros(states, 1, CV_64F);
    kf.errorCovPost = cv::Mat::zeros(states, states, CV_64F);
    for (int axis = 0; axis < 3; ++axis) {
      kf.statePost.at<double>(axis * n) = z[axis];
      for (int b = 0; b < 3; ++b)
        kf.errorCovPost.at<double>(axis * n, b * n) = r(axis, b);
      kf.errorCovPost.at<double>(axis * n + 1, axis * n + 1) = 1.0;  // (1 m/s)^2
      if (n == 3) kf.errorCovPost.at<double>(axis * n + 2, axis * n + 2) = 4.0;
    }
    started_ = true;
    last_update_ = time;
    outliers_ = 0;
    return restart ? Update::Restarted : Update::Started;
  }

  const double dt = std::max(0.0, time - last_update_);
  cv::Matx33d f, q;
  per_axis(params_.model, dt, params_.process_noise, f, q);
  kf.transitionMatrix = cv::Mat::zeros(states, states, CV_64F);
  kf.processNoiseCov = cv::Mat::zeros(states, states, CV_64F);
  for (int axis = 0; axis < 3; ++axis)
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        kf.transitionMatrix.at<double>(axis * n + i, axis * n + j) = f(i, j);
        kf.processNoiseCov.at<double>(axis * n + i, axis * n + j) = q(i, j);
      }
  // predict() also copies the prediction into the posterior, which is what stays when
  // the measurement is gated out.
  const cv::Mat predicted = kf.predict();
  const cv::Mat h = kf.measurementMatrix;
  const cv::Mat s = h * kf.errorCovPre * h.t() + kf.measurementNoiseCov;
  cv::Mat y(3, 1, CV_64F);
  for (int axis = 0; axis < 3; ++axis) y.at<double>(axis) = z[axis] - predicted.at<double>(axis * n);
  const double d2 = cv::Mat(y.t() * s.inv(cv::DECOMP_CHOLESKY) * y).at<double>(0);
  last_update_ = time;
  if (!(d2 <= params_.gate)) {
    ++outliers_;
    return Update::Gated;
  }
  outliers_ = 0;
  cv::Mat measurement(3, 1, CV_64F);
  for (int axis = 0; axis < 3; ++axis) measurement.at<double>(axis) = z[axis];
  kf.correct(measurement);
  return Update::Accepted;
}

}  // namespace periskin
