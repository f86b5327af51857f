#include "render/image.h"

#include <algorithm>
#include <cstdlib>

namespace periskin {

bool ImageDiff::passes(const ImageTolerance& tol) const {
  return same_size && worst_channel_diff <= tol.max_channel_diff &&
         differing_share <= tol.max_differing_share;
}

ImageDiff compare_images(const Image& actual, const Image& golden, const ImageTolerance& tol) {
  ImageDiff d;
  const std::size_t expected = static_cast<std::size_t>(std::max(golden.width, 0)) *
                               static_cast<std::size_t>(std::max(golden.height, 0)) * 4;
  d.same_size = actual.width == golden.width && actual.height == golden.height &&
                actual.rgba.size() == expected && golden.rgba.size() == expected;
  if (!d.same_size) {
    d.worst_channel_diff = 255;
    d.differing_share = 1.0;
    d.mean_abs_diff = 255.0;
    return d;
  }
  const int w = golden.width, h = golden.height;
  d.diff = Image(w, h, 0x000000ff);
  if (w == 0 || h == 0) return d;
  std::size_t differing = 0;
  double sum = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::uint8_t* a = actual.pixel(x, y);
      const std::uint8_t* g = golden.pixel(x, y);
      int worst = 0;
      for (int c = 0; c < 3; ++c) {
        const int diff = std::abs(int(a[c]) - int(g[c]));
        worst = std::max(worst, diff);
        sum += diff;
      }
      d.worst_channel_diff = std::max(d.worst_channel_diff, worst);
      std::uint8_t* out = d.diff.pixel(x, y);
      // The golden, dimmed to grey, gives context; differences glow red.
      const int grey = (int(g[0]) * 54 + int(g[1]) * 183 + int(g[2]) * 19) / 256 / 4;
      out[0] = out[1] = out[2] = static_cast<std::uint8_t>(grey);
      if (worst > tol.noise_floor) {
        ++differing;
        out[0] = static_cast<std::uint8_t>(std::min(255, 96 + worst * 4));
        out[1] = out[2] = static_cast<std::uint8_t>(grey / 2);
      }
    }
  }
  const double pixels = static_cast<double>(w) * h;
  d.differing_share = static_cast<double>(differing) / pixels;
  d.mean_abs_diff = sum / (pixels * 3);
  return d;
}

}  // namespace periskin
