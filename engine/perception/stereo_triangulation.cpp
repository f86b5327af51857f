#include "perception/stereo_triangulation.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <opencv2/calib3d.hpp>

#include "core/validation.h"
#include "perception/cv_bridge.h"

namespace periskin {

void StereoCheckParams::validate() const {
  const FieldCheck check("perception.stereo.stereo");
  check.in_range("min_disparity", min_disparity, Interval::closed(0, 100), "px");
  check.in_range("max_reprojection", max_reprojection, Interval::closed(0.01, 100), "px");
  check.in_range("min_depth", min_depth, Interval::closed(0.001, 1), "m");
  check.in_range("max_range", max_range, Interval::closed(0.1, 100), "m");
  check.in_range("pixel_noise", pixel_noise, Interval::closed(0.01, 20), "px");
  check.in_range("partial_pixel_noise", partial_pixel_noise, Interval::closed(0.01, 20), "px");
  check.in_range("size_tolerance", size_tolerance, Interval::closed(0.01, 1));
  check.in_range("partial_size_tolerance", partial_size_tolerance, Interval::closed(0.01, 1));
  check.in_range("min_partial_fill", min_partial_fill, Interval::closed(0, 1));
}

const char* to_string(StereoReject r) {
  switch (r) {
    case StereoReject::None:
      return "none";
    case StereoReject::NonFinite:
      return "non-finite";
    case StereoReject::OutOfView:
      return "out of view";
    case StereoReject::BehindCamera:
      return "behind the camera";
    case StereoReject::SmallDisparity:
      return "disparity too small";
    case StereoReject::Reprojection:
      return "reprojection";
    case StereoReject::OutOfRange:
      return "out of range";
    case StereoReject::Occluded:
      return "partly hidden";
  }
  return "?";
}

namespace {
// The undistorted pixel of a measured one (the projection matrices are pinhole).
Vec2 undistorted_pixel(const StereoView& v) {
  const CameraIntrinsics& k = v.intrinsics;
  const Vec2 n = k.undistort(Vec2((v.pixel.x() - k.cx) / k.fx, (v.pixel.y() - k.cy) / k.fy));
  return {k.fx * n.x() + k.cx, k.fy * n.y() + k.cy};
}

double reprojection_error(const StereoView& v, const Vec2& undistorted, const Vec3& world) {
  const Vec3 c = v.pose.inverse() * world;
  const CameraIntrinsics& k = v.intrinsics;
  const Vec2 p(k.fx * c.x() / c.z() + k.cx, k.fy * c.y() / c.z() + k.cy);
  return (p - undistorted).norm();
}
}  // namespace

StereoPoint triangulate(const StereoView& left, const StereoView& right,
                        const StereoCheckParams& params) {
  StereoPoint out;
  auto reject = [&](StereoReject r) {
    out.reject = r;
    return out;
  };
  if (!left.pixel.allFinite() || !right.pixel.allFinite() || !left.pose.matrix().allFinite() ||
      !right.pose.matrix().allFinite())
    return reject(StereoReject::NonFinite);
  if (left.touches_border || right.touches_border || !left.intrinsics.in_image(left.pixel) ||
      !right.intrinsics.in_image(right.pixel))
    return reject(StereoReject::OutOfView);

  const Vec2 ul = undistorted_pixel(left), ur = undistorted_pixel(right);
  const cv::Matx34d pl = projection_matrix(left.pose, left.intrinsics);
  const cv::Matx34d pr = projection_matrix(right.pose, right.intrinsics);
  const cv::Mat xl = (cv::Mat_<double>(2, 1) << ul.x(), ul.y());
  const cv::Mat xr = (cv::Mat_<double>(2, 1) << ur.x(), ur.y());
  cv::Mat homogeneous;
  cv::triangulatePoints(pl, pr, xl, xr, homogeneous);
  const double w = homogeneous.at<double>(3, 0);
  const Vec3 x(homogeneous.at<double>(0, 0), homogeneous.at<double>(1, 0),
               homogeneous.at<double>(2, 0));
  if (!std::isfinite(w) || std::abs(w) < 1e-12 || !x.allFinite())
    return reject(StereoReject::SmallDisparity);  // a point at infinity: parallel rays
  out.position = x / w;
  if (!out.position.allFinite()) return reject(StereoReject::NonFinite);

  const Vec3 cl = left.pose.translation(), cr = right.pose.translation();
  out.depth_left = (left.pose.inverse() * out.position).z();
  out.depth_right = (right.pose.inverse() * out.position).z();
  if (out.depth_left < params.min_depth || out.depth_right < params.min_depth)
    return reject(StereoReject::BehindCamera);
  const Vec3 rl = (out.position - cl).normalized(), rr = (out.position - cr).normalized();
  const double parallax = std::acos(std::clamp(rl.dot(rr), -1.0, 1.0));
  const double f = 0.25 * (left.intrinsics.fx + left.intrinsics.fy + right.intrinsics.fx +
                           right.intrinsics.fy);
  out.disparity = parallax * f;
  if (out.disparity < params.min_disparity) return reject(StereoReject::SmallDisparity);
  out.reprojection = std::max(reprojection_error(left, ul, out.position),
                              reprojection_error(right, ur, out.position));
  if (out.reprojection > params.max_reprojection) return reject(StereoReject::Reprojection);
  if (out.position.norm() > params.max_range) return reject(StereoReject::OutOfRange);

  // Measurement covariance: sideways, a pixel's angle at the range; along the line of
  // sight, the depth error of a disparity error (sqrt(2) pixels' worth of noise).
  const Vec3 mid = 0.5 * (cl + cr);
  const double range = (out.position - mid).norm();
  const double baseline = std::max((cl - cr).norm(), 1e-4);
  const double lateral = range * params.pixel_noise / f;
  const double along = range * range * std::sqrt(2.0) * params.pixel_noise / (f * baseline);
  const Mat3 frame = frame_from_z(out.position - mid);
  out.covariance = frame * Vec3(lateral * lateral, lateral * lateral, along * along).asDiagonal() *
                   frame.transpose();
  return out;
}

}  // namespace periskin
