// Video of the window (or of the 3D view alone) with OpenCV's VideoWriter, at a fixed
// frame rate: a frame handed at time t fills the video up to t, repeating the last
// picture when the app drew fewer frames than the video needs and dropping pictures
// when it drew more, so that a 5 s recording is 5 s long whatever the app's frame rate.
//
// OpenCV lives in app/ here, not only in engine/perception: encoding video is the
// host's job, like writing PNGs, and needs the host's framebuffer pixels. The engine
// never sees it.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "core/image.h"

namespace periskin::app {

class VideoRecorder {
 public:
  static constexpr double kDefaultFps = 30.0;
  // Opens `file` (.avi: Motion JPEG, built into OpenCV; .mp4: MPEG-4 through FFmpeg) for
  // frames of width x height. Throws Error naming the file when it cannot be written.
  VideoRecorder(std::filesystem::path file, int width, int height, double fps = kDefaultFps);
  ~VideoRecorder();
  VideoRecorder(const VideoRecorder&) = delete;
  VideoRecorder& operator=(const VideoRecorder&) = delete;

  // The picture the app shows at `time` (s, any clock that starts at the first frame).
  // Pictures of another size are scaled to the video's.
  void add(const Image& picture, double time);
  // Closes the file (also on destruction). Returns the frames written.
  int finish();

  const std::filesystem::path& file() const { return file_; }
  int frames() const { return frames_; }
  double seconds() const { return frames_ / fps_; }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::filesystem::path file_;
  int width_, height_;
  double fps_;
  int frames_ = 0;
  double start_ = -1;
};

}  // namespace periskin::app
