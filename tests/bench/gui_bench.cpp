// The GUI's frame time on llvmpipe at 1280x720, headless through EGL exactly as
// the window draws it (app::HeadlessRenderer::draw: UI logic, the 3D scene, the
// ImGui panels, glFinish; no read-back), on the GUI learning scene
// (scenes/gui-learning.toml: Simulation, Taxel inspector and Live plots panels
// open, a shower of approaches under way, two pinned taxels with 10 s of plots):
//   BM_GuiFrame                  one frame of the scene as it stands
//   BM_GuiFrameWhileRunning      the same plus the World advanced by one frame at 1x
//                                (16.7 ms of simulated time), as the window loop does
//   BM_GuiFrameAllPanels         every panel open (Simulation, Objects, Robot, Skin,
//                                Inspector, Parameters, View, Live plots, Controller)
//   BM_GuiFramePanelsHidden      Tab: the 3D view and the status bar only
//   BM_DefaultSceneFrame         scenes/default.toml, the README's first command's scene, with
//                                its panels (the issue-2 figure: one headless frame)
//   BM_GuiFrameAvoiding          scenes/gui-avoidance.toml 15.3 s in, Controller panel open, the
//                                World advanced by one frame at 1x: the controller moves the
//                                forearm (arrow, voters' rings, status, outcomes table)
//   BM_Qualities/<scene>         the quality levels side by side: frames at high, fast and auto
//                                interleaved (high, fast, auto, high, ...) so that the load of a
//                                shared machine falls on all three alike; each frame advances the
//                                World by 1/60 s (objects moving) and is timed with that step, as
//                                the window's frame is. Counters: the median ms of each level
//                                (high_ms, fast_ms, auto_ms) and the step auto ended on
//                                (app/ui/render_quality.h). Scenes: learn-left-forearm (the shipped
//                                learning scene, its panels: Skin, Inspector, Live plots) and
//                                gui-learning (Simulation, Inspector, Live plots)
//                                Also the process's CPU time per frame (<level>_cpu_ms: all of
//                                llvmpipe's threads; on a loaded machine the wall time is mostly
//                                the wait for a core, the CPU time what the frame costs)
//   BM_PassBreakdown/<scene>/<c> the same scenes at high and fast interleaved, every pass followed
//                                by glFinish (frame.h: FrameTimes), c = 0: wall time, 1: process
//                                CPU time: median ms of the shadow map, the background, opaque
//                                shapes, floor, taxels, lines, cones and translucent shapes, the
//                                upscale, the CPU's part (panels, scene view) and the panels'
//                                drawing
//
// Run: build-*/tests/bench/gui_bench [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "app/ui/app_state.h"
#include "app/ui/headless.h"
#include "core/resources.h"

namespace periskin {
namespace {

constexpr int kWidth = 1280, kHeight = 720;

app::HeadlessRenderer& renderer() {
  static std::unique_ptr<app::HeadlessRenderer> r = [] {
    auto h = std::make_unique<app::HeadlessRenderer>(true);
    std::fprintf(stderr, "gui_bench: %s\n", h->description().c_str());
    return h;
  }();
  return *r;
}

// The scene after 35 s of its shower: learned counts, full plots, an object in flight.
app::AppState learning_scene() {
  app::AppState s = app::AppState::load(resource_file("scenes", "gui-learning.toml"));
  s.world->step_for(35.0);
  return s;
}

void run_frames(benchmark::State& st, app::AppState& s, bool step_world) {
  app::HeadlessRenderer& r = renderer();
  for (int i = 0; i < 3; ++i) r.draw(s, kWidth, kHeight);  // panels settle, caches warm
  for (auto _ : st) {
    if (step_world) s.world->step_for(1.0 / 60.0);
    r.draw(s, kWidth, kHeight);
  }
  st.counters["fps"] =
      benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}

void BM_DefaultSceneFrame(benchmark::State& st) {
  app::AppState s = app::AppState::load(resource_file("scenes", "default.toml"));
  run_frames(st, s, false);
}
BENCHMARK(BM_DefaultSceneFrame)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_GuiFrame(benchmark::State& st) {
  app::AppState s = learning_scene();
  run_frames(st, s, false);
}
BENCHMARK(BM_GuiFrame)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_GuiFrameWhileRunning(benchmark::State& st) {
  app::AppState s = learning_scene();
  run_frames(st, s, true);
}
BENCHMARK(BM_GuiFrameWhileRunning)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_GuiFrameAllPanels(benchmark::State& st) {
  app::AppState s = learning_scene();
  app::UiState& ui = s.ui;
  ui.simulation_panel = ui.objects_panel = ui.robot_panel = ui.skin_panel = ui.inspector_panel =
      ui.parameters_panel = ui.view_panel = ui.plots_panel = ui.controller_panel = true;
  run_frames(st, s, false);
}
BENCHMARK(BM_GuiFrameAllPanels)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_GuiFramePanelsHidden(benchmark::State& st) {
  app::AppState s = learning_scene();
  s.ui.panels_visible = false;
  run_frames(st, s, false);
}
BENCHMARK(BM_GuiFramePanelsHidden)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_GuiFrameAvoiding(benchmark::State& st) {
  app::AppState s = app::AppState::load(resource_file("scenes", "gui-avoidance.toml"));
  s.ui.controller_panel = true;
  s.world->step_for(15.3);
  run_frames(st, s, true);
}
BENCHMARK(BM_GuiFrameAvoiding)->Unit(benchmark::kMillisecond)->UseRealTime();

// ---- The quality levels, interleaved ----

double median_ms(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
  return v[v.size() / 2] * 1e3;
}

const char* const kQualityScenes[] = {"learn-left-forearm.toml", "gui-learning.toml"};

// The scene 35 s into its shower: objects in flight, plots full, something learned.
app::AppState quality_scene(benchmark::State& st) {
  const char* name = kQualityScenes[st.range(0)];
  st.SetLabel(name);
  app::AppState s = app::AppState::load(resource_file("scenes", name));
  s.world->step_for(35.0);
  return s;
}

void BM_Qualities(benchmark::State& st) {
  app::AppState s = quality_scene(st);
  app::HeadlessRenderer& r = renderer();
  r.draw(s, kWidth, kHeight);  // the GL description is known from here on
  const bool software = s.ui.software_gl;
  app::AutoQuality levels[3] = {{app::QualityChoice::High, software},
                                {app::QualityChoice::Fast, software},
                                {app::QualityChoice::Auto, software}};
  for (app::AutoQuality& q : levels) {  // panels settle, programs compile, caches warm
    s.ui.quality = q;
    for (int i = 0; i < 3; ++i) r.draw(s, kWidth, kHeight);
  }
  std::vector<double> wall[3], cpu[3];
  PassTimes cpu_clock;
  cpu_clock.process_cpu = true;
  using clock = std::chrono::steady_clock;
  for (auto _ : st) {
    for (int k = 0; k < 3; ++k) {
      s.ui.quality = levels[k];
      const auto t0 = clock::now();
      const double c0 = cpu_clock.clock_now();
      s.world->step_for(1.0 / 60.0);
      r.draw(s, kWidth, kHeight);
      const double dt = std::chrono::duration<double>(clock::now() - t0).count();
      wall[k].push_back(dt);
      cpu[k].push_back(cpu_clock.clock_now() - c0);
      levels[k].frame(dt);
    }
  }
  const char* names[3] = {"high", "fast", "auto"};
  for (int k = 0; k < 3; ++k) {
    st.counters[std::string(names[k]) + "_ms"] = median_ms(wall[k]);
    st.counters[std::string(names[k]) + "_cpu_ms"] = median_ms(cpu[k]);
  }
  st.counters["auto_step"] = levels[2].step();
  st.counters["high_per_fast"] = median_ms(wall[0]) / std::max(median_ms(wall[1]), 1e-9);
}
BENCHMARK(BM_Qualities)
    ->Arg(0)
    ->Arg(1)
    ->Iterations(60)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_PassBreakdown(benchmark::State& st) {
  app::AppState s = quality_scene(st);
  const bool cpu_clock = st.range(1) == 1;
  st.SetLabel(std::string(kQualityScenes[st.range(0)]) + (cpu_clock ? ", process CPU" : ", wall"));
  app::HeadlessRenderer& r = renderer();
  // high, fast, and fast at half resolution (auto's last step)
  app::AutoQuality levels[3] = {{app::QualityChoice::High, false},
                                {app::QualityChoice::Fast, false},
                                {app::QualityChoice::Auto, true}};
  for (int i = 0; i < 2 * app::AutoQuality::kWindow; ++i) levels[2].frame(1.0);
  for (const app::AutoQuality& q : levels) {
    s.ui.quality = q;
    for (int i = 0; i < 3; ++i) r.draw(s, kWidth, kHeight);
  }
  struct Passes {
    std::vector<double> shadow, background, opaque, floor, taxels, lines, cones, upscale, ui_logic,
        ui_draw, total;
  } p[3];
  for (auto _ : st) {
    for (int k = 0; k < 3; ++k) {
      s.ui.quality = levels[k];
      s.world->step_for(1.0 / 60.0);
      app::FrameTimes t;
      t.scene.process_cpu = cpu_clock;
      r.draw(s, kWidth, kHeight, &t);
      p[k].shadow.push_back(t.scene.shadow);
      p[k].background.push_back(t.scene.background);
      p[k].opaque.push_back(t.scene.opaque);
      p[k].floor.push_back(t.scene.floor);
      p[k].taxels.push_back(t.scene.taxels);
      p[k].lines.push_back(t.scene.lines);
      p[k].cones.push_back(t.scene.cones);
      p[k].upscale.push_back(t.scene.upscale);
      p[k].ui_logic.push_back(t.ui_logic);
      p[k].ui_draw.push_back(t.ui_draw);
      p[k].total.push_back(t.scene.total() + t.ui_logic + t.ui_draw);
    }
  }
  const char* level_names[3] = {"high", "fast", "half"};
  for (int k = 0; k < 3; ++k) {
    const std::string n = level_names[k];
    st.counters[n + "_shadow"] = median_ms(p[k].shadow);
    st.counters[n + "_background"] = median_ms(p[k].background);
    st.counters[n + "_opaque"] = median_ms(p[k].opaque);
    st.counters[n + "_floor"] = median_ms(p[k].floor);
    st.counters[n + "_taxels"] = median_ms(p[k].taxels);
    st.counters[n + "_lines"] = median_ms(p[k].lines);
    st.counters[n + "_cones"] = median_ms(p[k].cones);
    st.counters[n + "_upscale"] = median_ms(p[k].upscale);
    st.counters[n + "_ui_cpu"] = median_ms(p[k].ui_logic);
    st.counters[n + "_ui_draw"] = median_ms(p[k].ui_draw);
    st.counters[n + "_total"] = median_ms(p[k].total);
  }
}
BENCHMARK(BM_PassBreakdown)
    ->ArgsProduct({{0, 1}, {0, 1}})
    ->Iterations(30)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace periskin

BENCHMARK_MAIN();
