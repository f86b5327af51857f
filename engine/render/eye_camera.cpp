#include "render/eye_camera.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "render/framebuffer.h"
#include "render/gl.h"

namespace periskin {

CameraFrame pinhole_camera_frame(const Iso3& pose, const CameraIntrinsics& k, double near_clip,
                                 double far_clip) {
  const double w = k.width, h = k.height;
  // OpenCV's pixel (u, v) has its centre at GL window coordinates (u + 0.5, h - v - 0.5):
  // x_ndc = 2 (fx x/z + cx + 0.5) / w - 1 and y_ndc = 1 - 2 (fy y/z + cy + 0.5) / h in the
  // camera frame (y down), which is GL eye space with y and z negated.
  Mat4 p = Mat4::Zero();
  p(0, 0) = 2 * k.fx / w;
  p(0, 2) = 1 - 2 * (k.cx + 0.5) / w;
  p(1, 1) = 2 * k.fy / h;
  p(1, 2) = 2 * (k.cy + 0.5) / h - 1;
  p(2, 2) = -(far_clip + near_clip) / (far_clip - near_clip);
  p(2, 3) = -2 * far_clip * near_clip / (far_clip - near_clip);
  p(3, 2) = -1;
  CameraFrame f;
  f.projection = p;
  Mat4 flip = Mat4::Identity();
  flip(1, 1) = -1;
  flip(2, 2) = -1;
  f.view = flip * pose.inverse().matrix();
  f.eye = pose.translation();
  f.forward = pose.linear().col(2);
  f.right = pose.linear().col(0);
  f.pixels_per_metre_at_unit = k.fy;
  f.detail_distance = 0.5;  // the objects the eyes follow are about half a metre away
  return f;
}

namespace {
// The distortion as a resampling of a wider pinhole image: for every pixel of
// the distorted image, where it falls in the pinhole one.
struct DistortionMap {
  CameraIntrinsics distorted;
  CameraIntrinsics pinhole;      // same focal lengths, no distortion, wider
  std::vector<float> source_xy;  // per output pixel: pinhole pixel (u, v)
};

DistortionMap make_distortion_map(const CameraIntrinsics& k) {
  DistortionMap m;
  m.distorted = k;
  std::vector<Vec2> undistorted(static_cast<std::size_t>(k.width) * std::size_t(k.height));
  double lo_x = 0, hi_x = 0, lo_y = 0, hi_y = 0;
  for (int v = 0; v < k.height; ++v)
    for (int u = 0; u < k.width; ++u) {
      const Vec2 d((u - k.cx) / k.fx, (v - k.cy) / k.fy);
      const Vec2 n = k.undistort(d);
      undistorted[std::size_t(v) * std::size_t(k.width) + std::size_t(u)] = n;
      lo_x = std::min(lo_x, n.x());
      hi_x = std::max(hi_x, n.x());
      lo_y = std::min(lo_y, n.y());
      hi_y = std::max(hi_y, n.y());
    }
  // A pinhole image that holds every source pixel (plus a border for bilinear reads),
  // at most twice the size each way (strong barrel distortion reads the rest as black).
  CameraIntrinsics& p = m.pinhole;
  p = k;
  p.k1 = p.k2 = p.p1 = p.p2 = 0;
  const double left = std::min(k.fx * -lo_x + 2, 1.0 * k.width);
  const double right = std::min(k.fx * hi_x + 2, 1.0 * k.width);
  const double top = std::min(k.fy * -lo_y + 2, 1.0 * k.height);
  const double bottom = std::min(k.fy * hi_y + 2, 1.0 * k.height);
  p.width = static_cast<int>(std::ceil(left + right));
  p.height = static_cast<int>(std::ceil(top + bottom));
  p.cx = std::ceil(left);
  p.cy = std::ceil(top);
  m.source_xy.resize(undistorted.size() * 2);
  for (std::size_t i = 0; i < undistorted.size(); ++i) {
    m.source_xy[2 * i] = float(p.fx * undistorted[i].x() + p.cx);
    m.source_xy[2 * i + 1] = float(p.fy * undistorted[i].y() + p.cy);
  }
  return m;
}

Image resample(const Image& src, const DistortionMap& m) {
  Image out(m.distorted.width, m.distorted.height);
  for (int v = 0; v < out.height; ++v)
    for (int u = 0; u < out.width; ++u) {
      const std::size_t i = std::size_t(v) * std::size_t(out.width) + std::size_t(u);
      const float sx = m.source_xy[2 * i], sy = m.source_xy[2 * i + 1];
      const int x0 = int(std::floor(sx)), y0 = int(std::floor(sy));
      std::uint8_t* o = out.pixel(u, v);
      if (x0 < 0 || y0 < 0 || x0 + 1 >= src.width || y0 + 1 >= src.height) {
        o[0] = o[1] = o[2] = 0;
        o[3] = 255;
        continue;
      }
      const float ax = sx - float(x0), ay = sy - float(y0);
      const std::uint8_t* a = src.pixel(x0, y0);
      const std::uint8_t* b = src.pixel(x0 + 1, y0);
      const std::uint8_t* c = src.pixel(x0, y0 + 1);
      const std::uint8_t* d = src.pixel(x0 + 1, y0 + 1);
      for (int ch = 0; ch < 4; ++ch) {
        const float top = float(a[ch]) + ax * (float(b[ch]) - float(a[ch]));
        const float bot = float(c[ch]) + ax * (float(d[ch]) - float(c[ch]));
        o[ch] = static_cast<std::uint8_t>(std::lround(top + ay * (bot - top)));
      }
    }
  return out;
}
}  // namespace

struct EyeRenderer::Target {
  Target(int w, int h) : framebuffer(w, h, 0) {}
  Framebuffer framebuffer;
  std::unique_ptr<DistortionMap> distortion;  // for the last distorted intrinsics of this size
  Image pinhole_image;                         // read back before the distortion's resampling
};

EyeRenderer::EyeRenderer(Renderer& renderer) : renderer_(renderer) {
  options_.quality = RenderQuality::Fast;
}

EyeRenderer::~EyeRenderer() = default;

EyeRenderer::Target& EyeRenderer::target_for(int width, int height) {
  for (auto& t : targets_)
    if (t->framebuffer.width() == width && t->framebuffer.height() == height) return *t;
  if (targets_.size() >= 4) targets_.erase(targets_.begin());  // stay bounded
  targets_.push_back(std::make_unique<Target>(width, height));
  return *targets_.back();
}

Image EyeRenderer::render(const SceneView& scene, const Iso3& pose,
                          const CameraIntrinsics& intrinsics) {
  Image out;
  render_into(scene, pose, intrinsics, out);
  return out;
}

void EyeRenderer::render_into(const SceneView& scene, const Iso3& pose,
                              const CameraIntrinsics& intrinsics, Image& out) {
  intrinsics.validate("eye");
  if (!pose.matrix().allFinite()) throw Error("eye pose is not finite", {"", 0, 0, "eye.pose"});
  const CameraIntrinsics* pinhole = &intrinsics;
  DistortionMap* map = nullptr;
  if (intrinsics.has_distortion()) {
    Target& distorted = target_for(intrinsics.width, intrinsics.height);
    if (!distorted.distortion || !(distorted.distortion->distorted == intrinsics))
      distorted.distortion = std::make_unique<DistortionMap>(make_distortion_map(intrinsics));
    map = distorted.distortion.get();
    pinhole = &map->pinhole;
  }
  Target& t = target_for(pinhole->width, pinhole->height);
  // The caller's framebuffer and viewport (a window's, mid-frame) are left as they were.
  GLint previous_fbo = 0, viewport[4] = {0, 0, 0, 0};
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous_fbo);
  glGetIntegerv(GL_VIEWPORT, viewport);
  t.framebuffer.bind();
  renderer_.render(scene, pinhole_camera_frame(pose, *pinhole), pinhole->width, pinhole->height,
                   options_);
  if (map) {
    t.framebuffer.read_into(t.pinhole_image);
    out = resample(t.pinhole_image, *map);
  } else {
    t.framebuffer.read_into(out);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, GLuint(previous_fbo));
  glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
}

}  // namespace periskin
