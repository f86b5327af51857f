// TrueType text for the figure plotter (stb_truetype), drawn into core Images.
//
// The plotter uses DejaVu Sans from Debian's fonts-dejavu-core (installed by
// scripts/install-deps); loading fails with an Error that names the file and the
// package when it is missing. Glyphs are rasterised with sub-pixel positioning and
// blended as coverage, so text is anti-aliased and deterministic.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string_view>

#include "core/image.h"

namespace periskin::plot {

struct Color {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  // 0xRRGGBB with a separate alpha.
  static constexpr Color hex(std::uint32_t rgb, std::uint8_t alpha = 255) {
    return {static_cast<std::uint8_t>(rgb >> 16), static_cast<std::uint8_t>(rgb >> 8),
            static_cast<std::uint8_t>(rgb), alpha};
  }
  constexpr Color with_alpha(std::uint8_t alpha) const { return {r, g, b, alpha}; }
  bool operator==(const Color&) const = default;
};

// Blends `c` over pixel (x, y) of `image` with coverage in [0, 1] (no bounds check).
void blend_pixel(Image& image, int x, int y, Color c, double coverage);

inline constexpr const char* kDefaultFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

class Font {
 public:
  // Throws Error naming the file (and the Debian package for the default font).
  static Font load(const std::filesystem::path& path);
  // DejaVu Sans, loaded once per process.
  static const Font& default_font();

  Font(Font&&) noexcept;
  Font& operator=(Font&&) noexcept;
  ~Font();

  struct Metrics {
    double ascent = 0;   // above the baseline, px
    double descent = 0;  // below the baseline, px (positive)
  };
  Metrics metrics(double pixel_height) const;
  double text_width(std::string_view utf8, double pixel_height) const;

  // Draws `utf8` with the left end of its baseline at (x, y), clipped to the image.
  // vertical: rotated 90 degrees counter-clockwise (reads bottom to top), the
  // baseline starting at (x, y) and running upwards.
  void draw(Image& image, std::string_view utf8, double x, double y, double pixel_height,
            Color color, bool vertical = false) const;

 private:
  struct Impl;
  explicit Font(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace periskin::plot
