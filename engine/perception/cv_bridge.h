// Inside perception only: the engine's types as OpenCV's (no other layer sees OpenCV).
#pragma once

#include <opencv2/core.hpp>

#include "core/camera_intrinsics.h"
#include "core/image.h"
#include "core/math.h"

namespace periskin {

// The image's pixels as an RGBA cv::Mat header (no copy; `image` must outlive it).
cv::Mat rgba_header(const Image& image);

// The pinhole matrix [fx 0 cx; 0 fy cy; 0 0 1].
cv::Matx33d camera_matrix(const CameraIntrinsics& k);

// A world -> camera projection P = K [R | t] for a camera at `pose` (camera frame in the
// world, x right, y down, z forward), in pixels of the UNDISTORTED image.
cv::Matx34d projection_matrix(const Iso3& pose, const CameraIntrinsics& k);

inline cv::Point2f to_cv(const Vec2& p) { return {float(p.x()), float(p.y())}; }
inline Vec2 to_vec(const cv::Point2f& p) { return {double(p.x), double(p.y)}; }

}  // namespace periskin
