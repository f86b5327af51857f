#include "perception/independent_motion.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include "core/validation.h"
#include "perception/cv_bridge.h"

namespace periskin {

void MotionParams::validate() const {
  const FieldCheck check("perception.stereo.motion");
  check.count("grid_step", grid_step, 2, 64);
  check.count("window", window, 5, 61);
  check.require(window % 2 == 1, "window", "must be odd, got " + std::to_string(window));
  check.count("pyramid_levels", pyramid_levels, 0, 6);
  check.in_range("min_eigen", min_eigen, Interval{0, 1, true, true});
  check.in_range("min_corner", min_corner, Interval::below(0, 1));
  check.in_range("max_round_trip", max_round_trip, Interval::above(0, 10), "px");
  check.count("lag", lag, 1, 30);
  check.in_range("residual", residual, Interval::above(0, 100), "px");
  check.count("min_points", min_points, 1, 1000);
  check.in_range("cluster_distance", cluster_distance, Interval::above(0, 320), "px");
}

IndependentMotion::IndependentMotion(const MotionParams& params) : params_(params) {
  params_.validate();
}

void IndependentMotion::reset() {
  history_.clear();
  flow_.clear();
  blobs_.clear();
}

void IndependentMotion::remember(const cv::Mat& gray, const Mat3& eye_rotation) {
  flow_.clear();
  blobs_.clear();
  // The oldest image's buffer is reused: a copy into it allocates nothing.
  Frame frame;
  if (static_cast<int>(history_.size()) == params_.lag + 1) {
    frame = std::move(history_.front());
    history_.pop_front();
  }
  gray.copyTo(frame.gray);
  frame.rotation = eye_rotation;
  history_.push_back(std::move(frame));
}

void IndependentMotion::process(const cv::Mat& gray, const CameraIntrinsics& k,
                                const Mat3& eye_rotation) {
  remember(gray, eye_rotation);
  follow(k);
}

void IndependentMotion::follow(const CameraIntrinsics& k) {
  flow_.clear();
  blobs_.clear();
  if (static_cast<int>(history_.size()) < params_.lag + 1) return;
  const Frame& old = history_.front();
  const cv::Mat& gray = history_.back().gray;
  const Mat3& eye_rotation = history_.back().rotation;
  if (old.gray.size() != gray.size()) {  // the intrinsics changed size: start over
    history_.erase(history_.begin(), history_.end() - 1);
    return;
  }

  // A static point seen along direction d (old camera frame) is now along R_new^T R_old d.
  const Mat3 turn = eye_rotation.transpose() * old.rotation;
  std::vector<cv::Point2f> from, to;
  std::vector<Vec2> predicted;
  // Only corners can be followed: along an edge (the floor's lines, an arm's outline) the
  // flow is undetermined (the aperture problem) and LK slides along it, the more so as
  // the coarse pyramid levels see the moving object too. Grid points whose smaller
  // structure-tensor eigenvalue (5 x 5 block) is below min_corner are dropped.
  cv::cornerMinEigenVal(old.gray, corner_, 5, 3);
  const float floor = float(params_.min_corner);
  // LK cannot follow a point whose window leaves the image: the grid keeps clear of
  // the edges, and flow that ends near them is not trusted.
  const int s = params_.grid_step;
  const int margin = params_.window / 2 + 1;
  for (int v = margin; v < gray.rows - margin; v += s)
    for (int u = margin; u < gray.cols - margin; u += s) {
      if (corner_.at<float>(v, u) < floor) continue;
      const Vec2 n = k.undistort(Vec2((u - k.cx) / k.fx, (v - k.cy) / k.fy));
      const auto p = k.project(turn * Vec3(n.x(), n.y(), 1.0));
      if (!p) continue;  // turned behind the eye: nothing to compare
      from.emplace_back(float(u), float(v));
      predicted.push_back(*p);
    }
  if (from.empty()) return;
  std::vector<unsigned char> status, back_status;
  std::vector<float> error;
  std::vector<cv::Point2f> back;
  const cv::TermCriteria stop(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 20, 0.03);
  const cv::Size window(params_.window, params_.window);
  cv::calcOpticalFlowPyrLK(old.gray, gray, from, to, status, error, window,
                           params_.pyramid_levels, stop, 0, params_.min_eigen);
  // Forward-backward check: a point followed back must return where it started; where it
  // does not, LK was fooled (an edge, a region the object uncovered, the coarse levels
  // seeing something else move).
  cv::calcOpticalFlowPyrLK(gray, old.gray, to, back, back_status, error, window,
                           params_.pyramid_levels, stop, 0, params_.min_eigen);

  std::vector<cv::Point2f> moving;
  for (std::size_t i = 0; i < from.size(); ++i) {
    if (!status[i] || !back_status[i]) continue;
    if (cv::norm(back[i] - from[i]) > params_.max_round_trip) continue;
    FlowVector f;
    f.from = to_vec(from[i]);
    f.to = to_vec(to[i]);
    f.predicted = predicted[i];
    if (!f.to.allFinite() || !k.in_image(f.to, margin) || !k.in_image(f.predicted, margin))
      continue;
    f.independent = (f.to - f.predicted).norm() > params_.residual;
    if (f.independent) moving.push_back(to[i]);
    flow_.push_back(f);
  }
  if (static_cast<int>(moving.size()) < params_.min_points) return;

  const float d2 = float(params_.cluster_distance * params_.cluster_distance);
  std::vector<int> labels;
  const int n = cv::partition(moving, labels, [d2](const cv::Point2f& a, const cv::Point2f& b) {
    const cv::Point2f d = a - b;
    return d.dot(d) <= d2;
  });
  std::vector<std::vector<cv::Point2f>> clusters(static_cast<std::size_t>(n));
  for (std::size_t i = 0; i < moving.size(); ++i)
    clusters[static_cast<std::size_t>(labels[i])].push_back(moving[i]);
  for (const auto& c : clusters) {
    if (static_cast<int>(c.size()) < params_.min_points) continue;
    MotionBlob b;
    b.points = static_cast<int>(c.size());
    Vec2 sum = Vec2::Zero();
    for (const auto& p : c) sum += to_vec(p);
    b.centre = sum / double(c.size());
    b.box = cv::boundingRect(c);
    blobs_.push_back(b);
  }
  // Largest first; ties by position so that the order never depends on the labels.
  std::sort(blobs_.begin(), blobs_.end(), [](const MotionBlob& a, const MotionBlob& b) {
    if (a.points != b.points) return a.points > b.points;
    if (a.centre.x() != b.centre.x()) return a.centre.x() < b.centre.x();
    return a.centre.y() < b.centre.y();
  });
}

}  // namespace periskin
