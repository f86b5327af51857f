#include "perception/cv_bridge.h"

namespace periskin {

cv::Mat rgba_header(const Image& image) {
  // OpenCV headers take a non-const pointer; the pipeline only reads through it.
  return cv::Mat(image.height, image.width, CV_8UC4,
                 const_cast<std::uint8_t*>(image.rgba.data()));
}

cv::Matx33d camera_matrix(const CameraIntrinsics& k) {
  return {k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1};
}

cv::Matx34d projection_matrix(const Iso3& pose, const CameraIntrinsics& k) {
  const Iso3 world_to_camera = pose.inverse();
  cv::Matx34d rt;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) rt(r, c) = world_to_camera.linear()(r, c);
    rt(r, 3) = world_to_camera.translation()(r);
  }
  return camera_matrix(k) * rt;
}

}  // namespace periskin
