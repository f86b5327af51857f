// The whole simulation (engine/sim World::step: physics, touch, perception, PPS on
// the whole skin, learning, movers), headless, reported as the real-time factor
// `rtf` = simulated seconds per CPU second on one core (1 tick = 1 ms).
//
//   BM_WorldApproaches/N   N objects carried at 5-15 cm/s at random virtual taxels of
//                          every part (the paper's approach, the GUI's shower), each
//                          replaced by a new one when it is withdrawn: always N objects
//                          approaching, touching, teaching
//   BM_WorldIdle           the robot alone (the floor of the cost)
//
// Target: at least 20x real time with 10 objects.
#include <benchmark/benchmark.h>

#include "sim/world.h"

namespace periskin {
namespace {

World make_world(std::uint64_t seed) {
  SceneDescription d = parse_scene("[physics]\nmax_objects = 64\n", "bench.toml", RobotModel::icub_v2());
  d.seed = seed;
  return World(d);
}

void keep_approaching(World& w, int n) {
  static const SkinPartId parts[] = {SkinPartId::LeftForearm, SkinPartId::RightForearm, SkinPartId::LeftHand,
                                     SkinPartId::RightHand,   SkinPartId::Torso,        SkinPartId::LeftUpperArm,
                                     SkinPartId::RightUpperArm};
  int k = static_cast<int>(w.objects().size());
  while (k < n) {
    ApproachRequest r;
    r.part = parts[static_cast<std::size_t>(w.rng().uniform_int(0, 6))];
    if (w.start_approach(r).added()) ++k;
    else break;
  }
}

void BM_WorldApproaches(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  World w = make_world(3);
  keep_approaching(w, n);
  w.step_for(0.5);  // warm up: objects on their way
  std::uint64_t ticks = 0;
  for (auto _ : state) {
    for (int i = 0; i < 100; ++i) w.step();
    ticks += 100;
    state.PauseTiming();
    keep_approaching(w, n);
    state.ResumeTiming();
  }
  state.counters["rtf"] = benchmark::Counter(static_cast<double>(ticks) * World::kTimeStep, benchmark::Counter::kIsRate);
  state.counters["objects"] = static_cast<double>(w.objects().size());
  state.counters["learned"] = static_cast<double>(w.counters().learned_events);
}
BENCHMARK(BM_WorldApproaches)->Arg(1)->Arg(10)->Arg(50)->Unit(benchmark::kMillisecond)->MinTime(3.0);

void BM_WorldIdle(benchmark::State& state) {
  World w = make_world(1);
  std::uint64_t ticks = 0;
  for (auto _ : state) {
    for (int i = 0; i < 100; ++i) w.step();
    ticks += 100;
  }
  state.counters["rtf"] = benchmark::Counter(static_cast<double>(ticks) * World::kTimeStep, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_WorldIdle)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace
}  // namespace periskin

BENCHMARK_MAIN();
