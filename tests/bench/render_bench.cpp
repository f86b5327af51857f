// One headless frame of the renderer (EGL, offscreen framebuffer with the level's
// samples), at <q> = 0: high, 1: fast, 2: fast at half resolution:
//   BM_Frame/<w>/<h>/<q>            render + glFinish (what a GUI frame costs before ImGui)
//   BM_FrameMovingBody/<w>/<h>/<q>  the same with the shadow map redrawn every frame
//   BM_FrameAndReadback/<w>/<h>/<q> render + resolve + read the pixels (a screenshot)
// on the mannequin scene of tests/render (41 body shapes, ~3,000 taxels, 4
// receptive-field cones, an object, an arrow, a trajectory), and, when the robot
// and skin layers are built, on the procedural iCub (BM_IcubFrame).
//
// Run: build-*/tests/bench/render_bench [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <cstdio>
#include <memory>

#include "render/framebuffer.h"
#include "render/gl.h"
#include "render/gl_context.h"
#include "render/renderer.h"
#include "test_scenes.h"

#ifdef PERISKIN_BENCH_ICUB
#include "robot/robot_model.h"
#include "skin/procedural_skin.h"
#endif

namespace periskin {
namespace {

struct Gl {
  std::unique_ptr<GlContext> context = create_headless_context();
  Renderer renderer;
  Gl() { std::fprintf(stderr, "render_bench: %s\n", context->description().c_str()); }
};

Gl& gl_state() {
  static Gl g;
  g.context->make_current();
  return g;
}

// The mannequin with the back of the chest covered too: about 3,000 taxels.
const SceneView& bench_scene() {
  static const SceneView scene = [] {
    SceneView s = testing::mannequin_scene();
    testing::add_skin_on_plane(s, Vec3(0.0548, 0, 0.15), Vec3::UnitX(), -Vec3::UnitY(), 0.132,
                               0.116);
    return s;
  }();
  return scene;
}

void count(benchmark::State& state, const SceneView& s) {
  state.counters["shapes"] = double(s.shapes.size());
  state.counters["taxels"] = double(s.taxels.size());
  state.counters["cones"] = double(s.cones.size());
}

RenderOptions options_of(benchmark::State& state) {
  RenderOptions o;
  o.quality = state.range(2) == 0 ? RenderQuality::High : RenderQuality::Fast;
  o.resolution_scale = state.range(2) == 2 ? 0.5f : 1.0f;
  state.SetLabel(state.range(2) == 0 ? "high" : state.range(2) == 1 ? "fast" : "fast, 1/2 res");
  return o;
}

void frame(benchmark::State& state, const SceneView& scene, bool readback) {
  Gl& g = gl_state();
  const int w = int(state.range(0)), h = int(state.range(1));
  const RenderOptions o = options_of(state);
  Framebuffer fb(w, h, msaa_samples_for(o.quality));
  const Camera cam = *camera_preset("three_quarter");
  fb.bind();
  g.renderer.render(scene, cam, w, h, o);  // warm: meshes cached, buffers sized
  glFinish();
  for (auto _ : state) {
    fb.bind();
    g.renderer.render(scene, cam, w, h, o);
    if (readback) {
      Image img = fb.read();
      benchmark::DoNotOptimize(img.rgba.data());
    } else {
      glFinish();
    }
  }
  count(state, scene);
}

void BM_Frame(benchmark::State& state) {
  frame(state, bench_scene(), false);
}
void BM_FrameAndReadback(benchmark::State& state) {
  frame(state, bench_scene(), true);
}

// As BM_Frame, but the body moves every frame, so the shadow map is redrawn
// each time (an animated robot; BM_Frame reuses it, like an orbiting camera).
void BM_FrameMovingBody(benchmark::State& state) {
  Gl& g = gl_state();
  const int w = int(state.range(0)), h = int(state.range(1));
  SceneView scene = bench_scene();
  const RenderOptions o = options_of(state);
  Framebuffer fb(w, h, msaa_samples_for(o.quality));
  const Camera cam = *camera_preset("three_quarter");
  double nudge = 1e-4;
  for (auto _ : state) {
    scene.shapes[0].pose.translation().z() += nudge;
    nudge = -nudge;
    fb.bind();
    g.renderer.render(scene, cam, w, h, o);
    glFinish();
  }
  count(state, scene);
}

BENCHMARK(BM_Frame)
    ->ArgsProduct({{1280}, {720}, {0, 1, 2}})
    ->Args({640, 480, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_FrameMovingBody)
    ->ArgsProduct({{1280}, {720}, {0, 1, 2}})
    ->Args({640, 480, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_FrameAndReadback)
    ->ArgsProduct({{1280}, {720}, {0, 1, 2}})
    ->Args({640, 480, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

#ifdef PERISKIN_BENCH_ICUB
// The procedural iCub at home with all its skin parts (the default scene's content).
const SceneView& icub_scene() {
  static const SceneView scene = [] {
    SceneView s;
    const RobotModel robot = RobotModel::icub_v2();
    const auto poses = robot.link_poses(robot.home());
    for (const BodyShape& b : robot.shapes()) {
      ViewShape v;
      v.kind = ViewShape::Kind(int(b.kind));
      v.pose = poses[std::size_t(b.link)] * b.local;
      v.size = b.size;
      v.color = b.color;
      s.shapes.push_back(v);
    }
    const SkinModel skin = make_procedural_skin(robot);
    for (const SkinPart& part : skin.parts()) {
      const auto link = robot.link_index(part.link);
      if (!link) continue;
      const Iso3& pose = poses[std::size_t(*link)];
      for (const Taxel& t : part.taxels) {
        ViewTaxel v;
        v.position = (pose * t.position).cast<float>();
        v.normal = (pose.linear() * t.normal).cast<float>();
        s.taxels.push_back(v);
      }
    }
    return s;
  }();
  return scene;
}
void BM_IcubFrame(benchmark::State& state) {
  frame(state, icub_scene(), false);
}
BENCHMARK(BM_IcubFrame)
    ->ArgsProduct({{1280}, {720}, {0, 1, 2}})
    ->Args({640, 480, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
#endif

}  // namespace
}  // namespace periskin

BENCHMARK_MAIN();
