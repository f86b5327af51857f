// RGBA8 images and PNG files (stb), shared by the renderer (screenshots) and
// the figure plotter (paper-style plots), which must not depend on GL.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <vector>

namespace periskin {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // row 0 is the TOP row

  Image() = default;
  Image(int w, int h, std::uint32_t fill_rgba = 0x000000ff);
  std::uint8_t* pixel(int x, int y) { return &rgba[(static_cast<std::size_t>(y) * width + x) * 4]; }
  const std::uint8_t* pixel(int x, int y) const {
    return &rgba[(static_cast<std::size_t>(y) * width + x) * 4];
  }
};

void write_png(const std::filesystem::path& path, const Image& image);  // atomic; throws Error
Image read_png(const std::filesystem::path& path);                     // throws Error

}  // namespace periskin
