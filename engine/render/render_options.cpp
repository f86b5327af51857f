#include "render/render_options.h"

#include <algorithm>
#include <chrono>
#include <ctime>

namespace periskin {

const char* to_string(RenderQuality q) {
  switch (q) {
    case RenderQuality::High:
      return "high";
    case RenderQuality::Fast:
      return "fast";
  }
  return "high";
}

std::optional<RenderQuality> parse_render_quality(std::string_view name) {
  if (name == "high") return RenderQuality::High;
  if (name == "fast") return RenderQuality::Fast;
  return std::nullopt;
}

double PassTimes::clock_now() const {
  if (!process_cpu)
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

std::vector<PixelRect> uncovered_rects(int width, int height, std::span<const PixelRect> covered) {
  std::vector<PixelRect> rects;
  for (const PixelRect& c : covered.first(std::min(covered.size(), kMaxCoveredRects))) {
    const PixelRect r{std::max(c.x0, 0), std::max(c.y0, 0), std::min(c.x1, width),
                      std::min(c.y1, height)};
    if (r.x1 > r.x0 && r.y1 > r.y0) rects.push_back(r);
  }
  std::vector<int> xs = {0, width}, ys = {0, height};
  for (const PixelRect& r : rects) {
    xs.insert(xs.end(), {r.x0, r.x1});
    ys.insert(ys.end(), {r.y0, r.y1});
  }
  for (std::vector<int>* v : {&xs, &ys}) {
    std::sort(v->begin(), v->end());
    v->erase(std::unique(v->begin(), v->end()), v->end());
  }
  std::vector<PixelRect> out;
  if (width <= 0 || height <= 0) return out;
  for (std::size_t j = 0; j + 1 < ys.size(); ++j) {
    const int y0 = ys[j], y1 = ys[j + 1];
    int run = -1;  // x where the current uncovered run began
    for (std::size_t i = 0; i + 1 < xs.size(); ++i) {
      const bool hidden = std::any_of(rects.begin(), rects.end(), [&](const PixelRect& r) {
        return r.x0 <= xs[i] && r.x1 >= xs[i + 1] && r.y0 <= y0 && r.y1 >= y1;
      });
      if (!hidden && run < 0) run = xs[i];
      if (hidden && run >= 0) {
        out.push_back({run, y0, xs[i], y1});
        run = -1;
      }
    }
    if (run >= 0) out.push_back({run, y0, width, y1});
  }
  return out;
}

int msaa_samples_for(RenderQuality q) {
  return q == RenderQuality::High ? 4 : 0;
}

}  // namespace periskin
