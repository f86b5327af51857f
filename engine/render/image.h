// RGBA8 images, PNG files (stb) and golden-image comparison.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

namespace periskin {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // row 0 is the TOP row
  std::uint8_t* pixel(int x, int y) { return &rgba[(static_cast<size_t>(y) * width + x) * 4]; }
  const std::uint8_t* pixel(int x, int y) const {
    return &rgba[(static_cast<size_t>(y) * width + x) * 4];
  }
};

void write_png(const std::filesystem::path& path, const Image& image);  // atomic; throws Error
Image read_png(const std::filesystem::path& path);                     // throws Error

// Comparison against a golden image with the two tolerances of the screenshot tests.
struct ImageTolerance {
  int max_channel_diff = 48;          // worst-pixel limit: no channel may differ more than this...
  double max_differing_share = 0.01;  // ...and at most this share of pixels may differ at all
  int noise_floor = 8;                // channel differences up to this are "equal"
};

struct ImageDiff {
  bool same_size = false;
  int worst_channel_diff = 0;    // over all pixels and RGB channels
  double differing_share = 0;    // share of pixels with a diff above noise_floor
  double mean_abs_diff = 0;      // mean over all channels
  Image diff;                    // where they differ (red intensity), for humans
  bool passes(const ImageTolerance& tol) const;
};

ImageDiff compare_images(const Image& actual, const Image& golden, const ImageTolerance& tol);

}  // namespace periskin
