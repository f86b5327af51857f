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
//
// Run: build-*/tests/bench/gui_bench [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <cstdio>
#include <memory>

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

}  // namespace
}  // namespace periskin

BENCHMARK_MAIN();
