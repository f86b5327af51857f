#include "app/cli/eye_figure.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "plot/font.h"

namespace periskin::app {

plot::Color eye_flow_colour(bool independent) {
  return independent ? plot::Color::hex(0xffd21f) : plot::Color::hex(0xb8c4cc, 150);
}
plot::Color eye_particle_colour() {
  return plot::Color::hex(0xff3b30);
}
plot::Color eye_blob_colour() {
  return plot::Color::hex(0x2ee6ff);
}
plot::Color eye_reprojection_colour() {
  return plot::Color::hex(0xff3df2);
}

std::vector<EyeOverlayShape> eye_overlay_shapes(const EyeOverlay& o) {
  using Kind = EyeOverlayShape::Kind;
  std::vector<EyeOverlayShape> out;
  out.reserve(o.flow.size() + o.particles.size() + 3);
  // The eye's own motion first, so that what moves on its own is drawn over it.
  for (int pass = 0; pass < 2; ++pass)
    for (const EyeOverlay::Flow& f : o.flow) {
      if (f.independent != (pass == 1) || !f.from.allFinite() || !f.to.allFinite()) continue;
      // A dot where the point is now (a still world has flow of zero length), the line from
      // where it was.
      out.push_back({Kind::Dot, f.to, Vec2::Zero(), 1, eye_flow_colour(f.independent), 1});
      if ((f.to - f.from).norm() > 0.25)
        out.push_back({Kind::Line, f.from, f.to, 1, eye_flow_colour(f.independent),
                       f.independent ? 1.6 : 1.0});
    }
  if (o.tracking) {
    double peak = 0;
    for (const Vec3& p : o.particles) peak = std::max(peak, p.z());
    for (const Vec3& p : o.particles) {
      if (!p.allFinite()) continue;
      // Heavier particles are more opaque, the lightest still visible.
      const double w = peak > 0 ? p.z() / peak : 1.0;
      const auto alpha = static_cast<std::uint8_t>(std::lround(70 + 185 * std::clamp(w, 0.0, 1.0)));
      out.push_back({Kind::Dot, p.head<2>(), Vec2::Zero(), 1.0,
                     eye_particle_colour().with_alpha(alpha), 1});
    }
    if (o.seen && o.blob.allFinite())
      out.push_back({Kind::Circle, o.blob, Vec2::Zero(), std::max(o.blob_radius, 2.0),
                     eye_blob_colour(), 2.0});
  }
  if (o.reprojected && o.reprojected->allFinite())
    out.push_back({Kind::Cross, *o.reprojected, Vec2::Zero(), 5, eye_reprojection_colour(), 2.0});
  return out;
}

void draw_eye_overlay(plot::Canvas& canvas, const std::vector<EyeOverlayShape>& shapes, double x0,
                      double y0, double scale) {
  auto at = [&](const Vec2& p) {
    return plot::Point{x0 + (p.x() + 0.5) * scale, y0 + (p.y() + 0.5) * scale};
  };
  for (const EyeOverlayShape& s : shapes) {
    const plot::Point c = at(s.a);
    const double r = s.radius * scale;
    switch (s.kind) {
      case EyeOverlayShape::Kind::Line:
        canvas.line(c, at(s.b), s.width, s.colour);
        break;
      case EyeOverlayShape::Kind::Dot: {
        const double d = std::max(1.0, 0.5 * scale) * std::max(s.radius, 0.5);
        canvas.fill_rect(c.x - d, c.y - d, c.x + d, c.y + d, s.colour);
        break;
      }
      case EyeOverlayShape::Kind::Circle: {
        std::vector<plot::Point> ring;
        const int n = 48;
        for (int k = 0; k <= n; ++k) {
          const double a = 2 * kPi * k / n;
          ring.push_back({c.x + r * std::cos(a), c.y + r * std::sin(a)});
        }
        canvas.stroke_polyline(ring, s.width, s.colour);
        break;
      }
      case EyeOverlayShape::Kind::Cross:
        canvas.line({c.x - r, c.y - r}, {c.x + r, c.y + r}, s.width, s.colour);
        canvas.line({c.x - r, c.y + r}, {c.x + r, c.y - r}, s.width, s.colour);
        break;
    }
  }
}

namespace {
// Nearest-neighbour enlargement of `src` into `dst` at (x0, y0).
void blit_scaled(const Image& src, Image& dst, int x0, int y0, int scale) {
  for (int y = 0; y < src.height * scale; ++y)
    for (int x = 0; x < src.width * scale; ++x) {
      const int dx = x0 + x, dy = y0 + y;
      if (dx < 0 || dy < 0 || dx >= dst.width || dy >= dst.height) continue;
      const std::uint8_t* s = src.pixel(x / scale, y / scale);
      std::uint8_t* d = dst.pixel(dx, dy);
      d[0] = s[0];
      d[1] = s[1];
      d[2] = s[2];
      d[3] = 255;
    }
}
}  // namespace

Image stereo_figure(const Image& left, const Image& right, const EyeOverlay& left_overlay,
                    const EyeOverlay& right_overlay, const std::string& title, int scale) {
  if (left.width != right.width || left.height != right.height || left.width <= 0 ||
      left.height <= 0)
    throw Error("the two eye images must have the same, non-zero size");
  scale = std::clamp(scale, 1, 4);
  const int margin = 16, header = 44, footer = 34, gap = 16;
  const int w = left.width * scale, h = left.height * scale;
  Image out(2 * w + gap + 2 * margin, header + h + footer, 0xf4f4f4ff);
  plot::Canvas canvas(out);
  const plot::Font& font = plot::Font::default_font();
  const plot::Color ink = plot::Color::hex(0x222222);
  canvas.text(font, title, margin, 22, 17, ink);
  const Image* images[2] = {&left, &right};
  const EyeOverlay* overlays[2] = {&left_overlay, &right_overlay};
  const char* names[2] = {"left eye", "right eye"};
  for (int i = 0; i < 2; ++i) {
    const int x0 = margin + i * (w + gap), y0 = header;
    blit_scaled(*images[i], out, x0, y0, scale);
    canvas.set_clip(x0, y0, x0 + w, y0 + h);
    draw_eye_overlay(canvas, eye_overlay_shapes(*overlays[i]), x0, y0, scale);
    canvas.reset_clip();
    canvas.text(font, names[i], x0, header - 6, 13, ink);
  }
  // The legend: a swatch and a word per overlay.
  struct Entry {
    plot::Color colour;
    const char* text;
  };
  const Entry legend[] = {{eye_flow_colour(false), "flow of the eye's own motion"},
                          {eye_flow_colour(true), "independent motion"},
                          {eye_particle_colour(), "particles"},
                          {eye_blob_colour(), "tracked blob"},
                          {eye_reprojection_colour(), "estimate reprojected"}};
  double x = margin;
  const double y = header + h + 22;
  for (const Entry& e : legend) {
    canvas.fill_rect(x, y - 10, x + 14, y + 1, e.colour.with_alpha(255));
    canvas.text(font, e.text, x + 20, y, 13, ink);
    x += 20 + font.text_width(e.text, 13) + 22;
  }
  return out;
}

}  // namespace periskin::app
