#include "app/ui/video_recorder.h"

#include <opencv2/videoio.hpp>

#include <cmath>

#include "core/error.h"

namespace periskin::app {

struct VideoRecorder::Impl {
  cv::VideoWriter writer;
  cv::Mat last;  // BGR, the video's size
};

VideoRecorder::VideoRecorder(std::filesystem::path file, int width, int height, double fps)
    : impl_(std::make_unique<Impl>()), file_(std::move(file)), width_(width), height_(height),
      fps_(fps) {
  if (width < 16 || height < 16 || width > 8192 || height > 8192)
    throw Error("video size " + std::to_string(width) + "x" + std::to_string(height) +
                    " is outside 16..8192",
                {file_.string()});
  if (!(fps >= 1 && fps <= 120)) throw Error("video frame rate outside 1..120", {file_.string()});
  const bool mp4 = file_.extension() == ".mp4";
  const int fourcc = mp4 ? cv::VideoWriter::fourcc('m', 'p', '4', 'v')
                         : cv::VideoWriter::fourcc('M', 'J', 'P', 'G');
  if (!impl_->writer.open(file_.string(), fourcc, fps, cv::Size(width, height), true))
    throw Error(std::string("cannot write a video here (") + (mp4 ? "MPEG-4" : "Motion JPEG") + ")",
                {file_.string()});
}

VideoRecorder::~VideoRecorder() {
  finish();
}

void VideoRecorder::add(const Image& picture, double time) {
  if (!impl_->writer.isOpened() || picture.width <= 0 || picture.height <= 0) return;
  // RGBA to the writer's BGR at the video's size (nearest pixel: a window resized while
  // recording; only videoio is the app's part of OpenCV, so no imgproc here).
  cv::Mat bgr(height_, width_, CV_8UC3);
  for (int y = 0; y < height_; ++y) {
    const int sy = static_cast<int>(static_cast<long long>(y) * picture.height / height_);
    std::uint8_t* out = bgr.ptr<std::uint8_t>(y);
    for (int x = 0; x < width_; ++x) {
      const int sx = static_cast<int>(static_cast<long long>(x) * picture.width / width_);
      const std::uint8_t* in =
          &picture.rgba[(static_cast<std::size_t>(sy) * picture.width + sx) * 4];
      out[3 * x] = in[2];
      out[3 * x + 1] = in[1];
      out[3 * x + 2] = in[0];
    }
  }
  if (start_ < 0) start_ = time;
  // Frame k shows the picture of [k / fps, (k + 1) / fps): everything before `time`
  // shows what was on screen until now, then this picture takes over.
  const int due = static_cast<int>(std::floor((time - start_) * fps_ + 1e-9));
  while (frames_ < due && !impl_->last.empty()) {
    impl_->writer.write(impl_->last);
    ++frames_;
  }
  impl_->last = bgr;
  if (frames_ == 0 && due == 0) {
    impl_->writer.write(bgr);
    frames_ = 1;
  }
}

int VideoRecorder::finish() {
  if (impl_ && impl_->writer.isOpened()) impl_->writer.release();
  return frames_;
}

}  // namespace periskin::app
