// How one frame is drawn: the quality level and the sizes a caller may change,
// passed to Renderer::render by every caller (the window, headless renders, and
// small offscreen views such as the robot's eyes).
//
// [SECTION] Quality   the levels and their names
// [SECTION] Options   what Renderer::render takes
// [SECTION] Profile   the time of each pass, for benchmarks
//
//   Framebuffer eye(320, 240, msaa_samples_for(RenderQuality::Fast));
//   eye.bind();
//   renderer.render(view, camera, 320, 240, RenderOptions{.quality = RenderQuality::Fast});
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

namespace periskin {

// ---- [SECTION] Quality ------------------------------------------------------------------------

// high: 4x multisampling (of the target the caller binds), the key light's
//       shadow map from every opaque shape, two lights with highlights, taxels
//       as lit discs laid on the skin. The goldens and screenshots are high.
// fast: for software GL (Mesa llvmpipe), where every fragment costs: no
//       multisampling, no shadow map, diffuse lighting without highlights,
//       taxels as round points facing the camera (one vertex each) and,
//       optionally, the 3D scene drawn at a lower resolution and upscaled.
enum class RenderQuality { High, Fast };

// "high", "fast".
const char* to_string(RenderQuality q);
std::optional<RenderQuality> parse_render_quality(std::string_view name);

// The samples a Framebuffer for this level should have (4 for high, 0 for fast).
int msaa_samples_for(RenderQuality q);

// ---- [SECTION] Profile ------------------------------------------------------------------------

// The time of each pass, in seconds, measured on the CPU with a glFinish after
// every pass (honest on llvmpipe, where the "GPU" is the CPU; it serialises the
// frame, so a profiled frame is a little slower than an unprofiled one). Wall
// time, or with `process_cpu` the CPU time of the whole process (all of llvmpipe's
// threads): on a machine shared with other work, wall time mostly measures the
// waiting for a core, CPU time what the pass costs.
struct PassTimes {
  bool process_cpu = false;  // set by the caller
  double shadow = 0;         // the key light's shadow map (0 when it was reused or is off)
  double background = 0;     // clearing and the background gradient
  double opaque = 0;         // opaque shapes and arrows
  double floor = 0;          // the floor
  double taxels = 0;         // the taxels and their rings
  double lines = 0;          // trajectories and other lines
  double cones = 0;          // translucent shapes, arrows and the receptive-field cones
  double upscale = 0;        // the low-resolution scene blown up to the target (fast, scale < 1)
  double total() const {
    return shadow + background + opaque + floor + taxels + lines + cones + upscale;
  }
  // The clock these times are read from, in seconds (for callers that time more).
  double clock_now() const;
};

// ---- [SECTION] Options ------------------------------------------------------------------------

// A rectangle of the target in pixels, from the top-left corner (as a window's).
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // [x0, x1) x [y0, y1)
  bool operator==(const PixelRect&) const = default;
};

// The parts of a width x height target outside every covered rectangle, as disjoint
// rectangles (bands between the rectangles' edges, runs merged along each band).
// Only the first kMaxCoveredRects count; the rest are taken as uncovered.
inline constexpr std::size_t kMaxCoveredRects = 32;
std::vector<PixelRect> uncovered_rects(int width, int height, std::span<const PixelRect> covered);

struct RenderOptions {
  RenderQuality quality = RenderQuality::High;
  // Multiplies every taxel's radius (a projector wants larger taxels); in (0, 10].
  float taxel_scale = 1.0f;
  // Width of the lines in pixels (trajectories); in [1, 16]. Wide lines are drawn
  // as quads, so they work on core profiles that cap glLineWidth at 1.
  float line_width = 1.0f;
  // The 3D scene is drawn at this fraction of the target's size and upscaled with
  // linear filtering (fast only; high always draws at full size); in [0.25, 1].
  float resolution_scale = 1.0f;
  // Parts of the target the caller covers with something opaque right after (the
  // GUI's panels): the fast level draws nothing there (high draws everything). Must
  // stay alive during render().
  std::span<const PixelRect> covered;
  // When set, every pass ends with glFinish and its time is written here.
  PassTimes* profile = nullptr;
};

}  // namespace periskin
