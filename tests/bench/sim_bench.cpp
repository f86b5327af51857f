// The whole simulation (engine/sim World::step: physics, touch, perception, PPS on
// the whole skin, learning, movers), headless, reported as the real-time factor
// `rtf` = simulated seconds per CPU second on one core (1 tick = 1 ms).
//
//   BM_WorldApproaches/N   N objects carried at 5-15 cm/s at random virtual taxels of
//                          every part (the paper's approach, the GUI's shower), each
//                          replaced by a new one when it is withdrawn: always N objects
//                          approaching, touching, teaching
//   BM_WorldIdle           the robot alone (the floor of the cost)
//   BM_WorldOnARobotLog    the World on a replayed robot (sim/robot_source.h): joints of
//                          the four parts at 100 Hz, all seven skin parts at 50 Hz with a
//                          patch touched, a point seen at 30 Hz coming and going; nothing
//                          simulated, the PPS learning and activating on it
//
// Target: at least 20x real time with 10 objects.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <random>

#include "net/dumper_log.h"
#include "sim/robot_source.h"
#include "sim/world.h"
#include "skin/procedural_skin.h"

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

// 20 s of a robot, written once as dataDumper logs (one folder per port).
std::filesystem::path robot_log(const World& w) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("periskin-sim-bench-" + std::to_string(std::random_device{}()));
  const JointVector q = w.joints();
  for (JointPart p : kJointParts) {
    const std::string port = joint_state_port("icub", p);
    net::DumperLogWriter out(dir / port_folder_name(port), port, 0.0);
    for (int k = 0; k < 2000; ++k) {
      JointVector qk = q;
      qk[kLeftElbow] += 0.2 * std::sin(0.01 * k);
      net::Bottle b;
      for (double v : joint_state_frame(p, qk)) b.push_back(net::Value::float64(v));
      out.write(k, 0.01 * k, b);
    }
  }
  for (const SkinPart& part : w.skin().parts()) {
    const std::string port = skin_port("icub", part.id);
    net::DumperLogWriter out(dir / port_folder_name(port), port, 0.0);
    for (int k = 0; k < 1000; ++k) {
      net::Bottle b(static_cast<std::size_t>(part.num_slots), net::Value::float64(0.0));
      if (k % 100 > 60)
        for (std::size_t t = 0; t < 6; ++t) b[static_cast<std::size_t>(part.taxels[t].slot)] = net::Value::float64(80.0);
      out.write(k, 0.02 * k, b);
    }
  }
  const SkinPart& forearm = *w.skin().find(SkinPartId::LeftForearm);
  const Vec3 target = w.taxel_position(forearm, forearm.taxels[0]), normal = w.taxel_normal(forearm, forearm.taxels[0]);
  net::DumperLogWriter out(dir / "tracker_point_o", "/tracker/point:o", 0.0);
  for (int k = 0; k < 600; ++k) {
    const Vec3 p = target + normal * (0.3 * std::abs(std::sin(0.05 * k)));
    out.write(k, k / 30.0, {net::Value::float64(p.x()), net::Value::float64(p.y()), net::Value::float64(p.z())});
  }
  return dir;
}

void BM_WorldOnARobotLog(benchmark::State& state) {
  World w = make_world(1);
  const auto dir = robot_log(w);
  auto feed = RobotFeed::replay(dir, w.skin());
  attach_robot(w, feed);
  std::uint64_t ticks = 0;
  for (auto _ : state) {
    for (int i = 0; i < 100; ++i) w.step();
    ticks += 100;
    if (feed->replay()->finished()) feed->replay()->seek(0);
  }
  state.counters["rtf"] = benchmark::Counter(static_cast<double>(ticks) * World::kTimeStep, benchmark::Counter::kIsRate);
  state.counters["learned"] = static_cast<double>(w.counters().learned_events);
  state.counters["skin_frames"] = static_cast<double>(feed->skin_frames());
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_WorldOnARobotLog)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace
}  // namespace periskin

BENCHMARK_MAIN();
