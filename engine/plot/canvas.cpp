#include "plot/canvas.h"

#include <algorithm>
#include <cmath>

namespace periskin::plot {

Canvas::Canvas(Image& image) : image_(image) {
  reset_clip();
}

void Canvas::set_clip(double x0, double y0, double x1, double y1) {
  clip_.x0 = std::clamp(static_cast<int>(std::floor(x0)), 0, image_.width);
  clip_.y0 = std::clamp(static_cast<int>(std::floor(y0)), 0, image_.height);
  clip_.x1 = std::clamp(static_cast<int>(std::ceil(x1)), 0, image_.width);
  clip_.y1 = std::clamp(static_cast<int>(std::ceil(y1)), 0, image_.height);
}

void Canvas::reset_clip() {
  clip_ = {0, 0, image_.width, image_.height};
}

void Canvas::fill(Color c) {
  for (int y = clip_.y0; y < clip_.y1; ++y)
    for (int x = clip_.x0; x < clip_.x1; ++x) blend_pixel(image_, x, y, c, 1.0);
}

void Canvas::fill_rect(double x0, double y0, double x1, double y1, Color c) {
  if (!(std::isfinite(x0) && std::isfinite(y0) && std::isfinite(x1) && std::isfinite(y1))) return;
  if (x0 > x1) std::swap(x0, x1);
  if (y0 > y1) std::swap(y0, y1);
  x0 = std::max(x0, static_cast<double>(clip_.x0));
  y0 = std::max(y0, static_cast<double>(clip_.y0));
  x1 = std::min(x1, static_cast<double>(clip_.x1));
  y1 = std::min(y1, static_cast<double>(clip_.y1));
  if (x0 >= x1 || y0 >= y1) return;
  const int ix0 = static_cast<int>(std::floor(x0)), ix1 = static_cast<int>(std::ceil(x1));
  const int iy0 = static_cast<int>(std::floor(y0)), iy1 = static_cast<int>(std::ceil(y1));
  for (int y = iy0; y < iy1; ++y) {
    const double cy = std::min(y1, y + 1.0) - std::max(y0, static_cast<double>(y));
    for (int x = ix0; x < ix1; ++x) {
      const double cx = std::min(x1, x + 1.0) - std::max(x0, static_cast<double>(x));
      blend_pixel(image_, x, y, c, cx * cy);
    }
  }
}

void Canvas::stroke_rect(double x0, double y0, double x1, double y1, double w, Color c) {
  fill_rect(x0, y0, x1, y0 + w, c);
  fill_rect(x0, y1 - w, x1, y1, c);
  fill_rect(x0, y0 + w, x0 + w, y1 - w, c);
  fill_rect(x1 - w, y0 + w, x1, y1 - w, c);
}

void Canvas::fill_polygon(std::span<const Point> pts, Color c) {
  if (pts.size() < 3) return;
  double minx = 1e300, miny = 1e300, maxx = -1e300, maxy = -1e300;
  for (const Point& p : pts) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return;
    minx = std::min(minx, p.x);
    maxx = std::max(maxx, p.x);
    miny = std::min(miny, p.y);
    maxy = std::max(maxy, p.y);
  }
  const int bx0 = std::max(clip_.x0, static_cast<int>(std::floor(minx)));
  const int bx1 = std::min(clip_.x1, static_cast<int>(std::ceil(maxx)));
  const int by0 = std::max(clip_.y0, static_cast<int>(std::floor(miny)));
  const int by1 = std::min(clip_.y1, static_cast<int>(std::ceil(maxy)));
  if (bx0 >= bx1 || by0 >= by1) return;
  const int width = bx1 - bx0;
  constexpr int kSub = 5;  // sub-scanlines per pixel row
  std::vector<double> row(width + 1);
  std::vector<double> xs;
  for (int y = by0; y < by1; ++y) {
    std::fill(row.begin(), row.end(), 0.0);
    for (int s = 0; s < kSub; ++s) {
      const double sy = y + (s + 0.5) / kSub;
      xs.clear();
      for (std::size_t i = 0; i < pts.size(); ++i) {
        const Point& a = pts[i];
        const Point& b = pts[(i + 1) % pts.size()];
        if ((a.y <= sy && b.y > sy) || (b.y <= sy && a.y > sy))
          xs.push_back(a.x + (sy - a.y) / (b.y - a.y) * (b.x - a.x));
      }
      std::sort(xs.begin(), xs.end());
      for (std::size_t k = 0; k + 1 < xs.size(); k += 2) {
        const double xa = std::clamp(xs[k], static_cast<double>(bx0), static_cast<double>(bx1));
        const double xb = std::clamp(xs[k + 1], static_cast<double>(bx0), static_cast<double>(bx1));
        if (xb <= xa) continue;
        const int ia = static_cast<int>(std::floor(xa)), ib = static_cast<int>(std::floor(xb));
        if (ia == ib) {
          row[ia - bx0] += (xb - xa) / kSub;
          continue;
        }
        row[ia - bx0] += (ia + 1 - xa) / kSub;
        for (int x = ia + 1; x < ib; ++x) row[x - bx0] += 1.0 / kSub;
        if (ib < bx1) row[ib - bx0] += (xb - ib) / kSub;
      }
    }
    for (int x = bx0; x < bx1; ++x)
      if (row[x - bx0] > 0) blend_pixel(image_, x, y, c, std::min(1.0, row[x - bx0]));
  }
}

namespace {

double distance_to_segment(double px, double py, const Point& a, const Point& b) {
  const double vx = b.x - a.x, vy = b.y - a.y;
  const double len2 = vx * vx + vy * vy;
  double t = len2 > 0 ? ((px - a.x) * vx + (py - a.y) * vy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const double dx = px - (a.x + t * vx), dy = py - (a.y + t * vy);
  return std::sqrt(dx * dx + dy * dy);
}

// Splits a polyline into its "on" pieces for a dash pattern.
std::vector<std::vector<Point>> dash_pieces(std::span<const Point> pts,
                                            std::span<const double> dash) {
  std::vector<std::vector<Point>> out;
  std::size_t k = 0;
  double left = dash[0];
  bool on = true;
  std::vector<Point> cur{pts[0]};
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    Point a = pts[i];
    const Point b = pts[i + 1];
    double seg = std::hypot(b.x - a.x, b.y - a.y);
    while (seg > left) {
      const double t = left / seg;
      const Point m{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
      if (on) {
        cur.push_back(m);
        out.push_back(cur);
        cur.clear();
      } else {
        cur = {m};
      }
      on = !on;
      seg -= left;
      a = m;
      k = (k + 1) % dash.size();
      left = std::max(0.5, dash[k]);
    }
    left -= seg;
    if (on) cur.push_back(b);
  }
  if (on && cur.size() >= 2) out.push_back(cur);
  return out;
}

}  // namespace

void Canvas::stroke_polyline(std::span<const Point> pts, double width, Color c,
                             std::span<const double> dash) {
  // Break at non-finite points, then draw each finite run.
  std::vector<Point> run;
  auto flush = [&](std::vector<Point>& r) {
    if (r.size() == 1) r.push_back(r[0]);
    if (r.size() >= 2) {
      if (!dash.empty()) {
        for (auto& piece : dash_pieces(r, dash)) stroke_polyline(piece, width, c);
      } else {
        double minx = 1e300, miny = 1e300, maxx = -1e300, maxy = -1e300;
        for (const Point& p : r) {
          minx = std::min(minx, p.x);
          maxx = std::max(maxx, p.x);
          miny = std::min(miny, p.y);
          maxy = std::max(maxy, p.y);
        }
        const double half = 0.5 * width;
        const int bx0 = std::max(clip_.x0, static_cast<int>(std::floor(minx - half - 1)));
        const int bx1 = std::min(clip_.x1, static_cast<int>(std::ceil(maxx + half + 1)));
        const int by0 = std::max(clip_.y0, static_cast<int>(std::floor(miny - half - 1)));
        const int by1 = std::min(clip_.y1, static_cast<int>(std::ceil(maxy + half + 1)));
        if (bx0 < bx1 && by0 < by1) {
          const int w = bx1 - bx0;
          coverage_.assign(static_cast<std::size_t>(w) * (by1 - by0), 0.0f);
          for (std::size_t i = 0; i + 1 < r.size(); ++i) {
            const Point& a = r[i];
            const Point& b = r[i + 1];
            const int sx0 =
                std::max(bx0, static_cast<int>(std::floor(std::min(a.x, b.x) - half - 1)));
            const int sx1 =
                std::min(bx1, static_cast<int>(std::ceil(std::max(a.x, b.x) + half + 1)));
            const int sy0 =
                std::max(by0, static_cast<int>(std::floor(std::min(a.y, b.y) - half - 1)));
            const int sy1 =
                std::min(by1, static_cast<int>(std::ceil(std::max(a.y, b.y) + half + 1)));
            for (int y = sy0; y < sy1; ++y)
              for (int x = sx0; x < sx1; ++x) {
                const double d = distance_to_segment(x + 0.5, y + 0.5, a, b);
                // A thin line keeps its darkness proportional to its width.
                const double cov = width >= 1.0 ? std::clamp(half + 0.5 - d, 0.0, 1.0)
                                                : width * std::clamp(1.0 - d, 0.0, 1.0);
                float& slot = coverage_[static_cast<std::size_t>(y - by0) * w + (x - bx0)];
                slot = std::max(slot, static_cast<float>(cov));
              }
          }
          for (int y = by0; y < by1; ++y)
            for (int x = bx0; x < bx1; ++x) {
              const float cov = coverage_[static_cast<std::size_t>(y - by0) * w + (x - bx0)];
              if (cov > 0) blend_pixel(image_, x, y, c, cov);
            }
        }
      }
    }
    r.clear();
  };
  for (const Point& p : pts) {
    if (std::isfinite(p.x) && std::isfinite(p.y))
      run.push_back(p);
    else
      flush(run);
  }
  flush(run);
}

void Canvas::text(const Font& font, std::string_view utf8, double x, double y, double px, Color c,
                  HAlign h, VAlign v, bool vertical) {
  const double w = font.text_width(utf8, px);
  const Font::Metrics m = font.metrics(px);
  double along = 0;  // offset of the baseline start along the reading direction
  if (h == HAlign::Centre) along = -0.5 * w;
  if (h == HAlign::Right) along = -w;
  double across = 0;  // offset of the baseline across the reading direction ("down")
  switch (v) {
    case VAlign::Top:
      across = m.ascent;
      break;
    case VAlign::Middle:
      across = 0.5 * (m.ascent - m.descent);
      break;
    case VAlign::Baseline:
      across = 0;
      break;
    case VAlign::Bottom:
      across = -m.descent;
      break;
  }
  // Clip by drawing into the image only inside the clip: draw into a copy of the
  // region would cost more than it saves; Font::draw clips to the image and the
  // plotter keeps text inside its own areas.
  if (!vertical)
    font.draw(image_, utf8, x + along, y + across, px, c, false);
  else
    font.draw(image_, utf8, x + across, y - along, px, c, true);
}

}  // namespace periskin::plot
