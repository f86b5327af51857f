// The real-time factor of learning through the robot's eyes: the World of
// scenes/stereo-learn-left-forearm.toml stepping with its eye pairs rendered headless
// (EGL, RenderedEyes, as `periskin run` renders them) and the OpenCV pipeline on them,
// against the very same scene perceived by the oracle (the reference in this binary:
// the ratio is the eyes' share, whatever else loads the machine).
//
//   BM_StereoLearnRealTime   simulated seconds per wall second, eyes on
//   BM_OracleLearnRealTime   the same approaches with the oracle
//
// Run: build/tests/bench/eyes_bench [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <chrono>

#include "app/ui/eye_cameras.h"
#include "app/ui/headless.h"
#include "core/resources.h"
#include "sim/scene.h"
#include "sim/world.h"

namespace periskin {
namespace {

app::HeadlessRenderer& gl() {
  static app::HeadlessRenderer renderer(false);
  return renderer;
}

void learn(benchmark::State& state, PerceptionMode mode) {
  SceneDescription d = load_scene(resource_file("scenes", "stereo-learn-left-forearm.toml"),
                                  RobotModel::icub_v2());
  d.perception_mode = mode;
  World world(d);
  app::RenderedEyes eyes(gl().renderer());
  world.set_eye_image_source(&eyes);
  double simulated = 0, wall = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    world.step_for(1.0);
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    simulated += 1.0;
  }
  state.counters["real_time_factor"] = simulated / wall;
  state.counters["eye_pairs"] = double(world.counters().eye_pairs);
  state.counters["learned"] = double(world.counters().learned_events);
}

void BM_StereoLearnRealTime(benchmark::State& state) {
  learn(state, PerceptionMode::Stereo);
}
BENCHMARK(BM_StereoLearnRealTime)->Unit(benchmark::kMillisecond)->Iterations(30);

void BM_OracleLearnRealTime(benchmark::State& state) {
  learn(state, PerceptionMode::Oracle);
}
BENCHMARK(BM_OracleLearnRealTime)->Unit(benchmark::kMillisecond)->Iterations(30);

}  // namespace
}  // namespace periskin

BENCHMARK_MAIN();
