#include "plot/font.h"

#include <stb_truetype.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/error.h"
#include "core/file_io.h"

namespace periskin::plot {

void blend_pixel(Image& image, int x, int y, Color c, double coverage) {
  const double a = std::clamp(coverage, 0.0, 1.0) * (c.a / 255.0);
  if (a <= 0.0) return;
  std::uint8_t* p = image.pixel(x, y);
  const double keep = 1.0 - a;
  p[0] = static_cast<std::uint8_t>(std::lround(p[0] * keep + c.r * a));
  p[1] = static_cast<std::uint8_t>(std::lround(p[1] * keep + c.g * a));
  p[2] = static_cast<std::uint8_t>(std::lround(p[2] * keep + c.b * a));
  p[3] = static_cast<std::uint8_t>(std::lround(p[3] * keep + 255.0 * a));
}

struct Font::Impl {
  std::string data;
  stbtt_fontinfo info{};
};

namespace {

// Next code point of a UTF-8 string (U+FFFD for malformed bytes).
char32_t next_code_point(std::string_view s, std::size_t& i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = byte(i);
  int extra = 0;
  char32_t cp = 0;
  if (c < 0x80) {
    ++i;
    return c;
  } else if ((c & 0xE0) == 0xC0) {
    extra = 1;
    cp = c & 0x1F;
  } else if ((c & 0xF0) == 0xE0) {
    extra = 2;
    cp = c & 0x0F;
  } else if ((c & 0xF8) == 0xF0) {
    extra = 3;
    cp = c & 0x07;
  } else {
    ++i;
    return 0xFFFD;
  }
  for (int k = 1; k <= extra; ++k) {
    if (i + k >= s.size() || (byte(i + k) & 0xC0) != 0x80) {
      i += k;
      return 0xFFFD;
    }
    cp = (cp << 6) | (byte(i + k) & 0x3F);
  }
  i += extra + 1;
  return cp;
}

}  // namespace

Font::Font(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Font::Font(Font&&) noexcept = default;
Font& Font::operator=(Font&&) noexcept = default;
Font::~Font() = default;

Font Font::load(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    std::string hint = "font file not found";
    if (path == kDefaultFontPath)
      hint += " (install the Debian package fonts-dejavu-core, e.g. with scripts/install-deps)";
    throw Error(hint, {path.string()});
  }
  auto impl = std::make_unique<Impl>();
  impl->data = read_text_file(path);
  const auto* bytes = reinterpret_cast<const unsigned char*>(impl->data.data());
  const int offset = stbtt_GetFontOffsetForIndex(bytes, 0);
  if (offset < 0 || !stbtt_InitFont(&impl->info, bytes, offset))
    throw Error("not a TrueType font that stb_truetype can read", {path.string()});
  return Font(std::move(impl));
}

const Font& Font::default_font() {
  static const Font font = load(kDefaultFontPath);
  return font;
}

Font::Metrics Font::metrics(double pixel_height) const {
  int ascent = 0, descent = 0, gap = 0;
  stbtt_GetFontVMetrics(&impl_->info, &ascent, &descent, &gap);
  const double scale = stbtt_ScaleForPixelHeight(&impl_->info, static_cast<float>(pixel_height));
  return {ascent * scale, -descent * scale};
}

double Font::text_width(std::string_view utf8, double pixel_height) const {
  const double scale = stbtt_ScaleForPixelHeight(&impl_->info, static_cast<float>(pixel_height));
  double w = 0;
  char32_t prev = 0;
  for (std::size_t i = 0; i < utf8.size();) {
    const char32_t cp = next_code_point(utf8, i);
    int advance = 0, lsb = 0;
    stbtt_GetCodepointHMetrics(&impl_->info, static_cast<int>(cp), &advance, &lsb);
    if (prev)
      w += scale * stbtt_GetCodepointKernAdvance(&impl_->info, static_cast<int>(prev),
                                                 static_cast<int>(cp));
    w += scale * advance;
    prev = cp;
  }
  return w;
}

void Font::draw(Image& image, std::string_view utf8, double x, double y, double pixel_height,
                Color color, bool vertical) const {
  const float scale = stbtt_ScaleForPixelHeight(&impl_->info, static_cast<float>(pixel_height));
  double pen = 0;  // along the baseline, px from (x, y)
  char32_t prev = 0;
  std::vector<unsigned char> bitmap;
  for (std::size_t i = 0; i < utf8.size();) {
    const char32_t cp = next_code_point(utf8, i);
    const int glyph = static_cast<int>(cp);
    if (prev)
      pen += scale * stbtt_GetCodepointKernAdvance(&impl_->info, static_cast<int>(prev), glyph);
    int advance = 0, lsb = 0;
    stbtt_GetCodepointHMetrics(&impl_->info, glyph, &advance, &lsb);
    const double origin = vertical ? y - pen : x + pen;  // pen position on the moving axis
    const double whole = std::floor(origin);
    const float shift = static_cast<float>(origin - whole);
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    // Glyph boxes are in "text" coordinates: u along the baseline, v downwards.
    stbtt_GetCodepointBitmapBoxSubpixel(&impl_->info, glyph, scale, scale, vertical ? 0.0f : shift,
                                        0.0f, &x0, &y0, &x1, &y1);
    const int w = x1 - x0, h = y1 - y0;
    if (w > 0 && h > 0) {
      bitmap.assign(static_cast<std::size_t>(w) * h, 0);
      stbtt_MakeCodepointBitmapSubpixel(&impl_->info, bitmap.data(), w, h, w, scale, scale,
                                        vertical ? 0.0f : shift, 0.0f, glyph);
      const int base_u = static_cast<int>(whole);
      const int base_v = static_cast<int>(std::floor(vertical ? x : y));
      for (int v = 0; v < h; ++v)
        for (int u = 0; u < w; ++u) {
          const unsigned char c = bitmap[static_cast<std::size_t>(v) * w + u];
          if (!c) continue;
          int px, py;
          if (!vertical) {
            px = base_u + x0 + u;
            py = base_v + y0 + v;
          } else {  // rotate 90 degrees counter-clockwise: u runs up, v runs right
            px = base_v + y0 + v;
            py = base_u - (x0 + u);
          }
          if (px < 0 || py < 0 || px >= image.width || py >= image.height) continue;
          blend_pixel(image, px, py, color, c / 255.0);
        }
    }
    pen += scale * advance;
    prev = cp;
  }
}

}  // namespace periskin::plot
