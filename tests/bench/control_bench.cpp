// Benchmarks of engine/control (Google Benchmark):
//  - one avoidance/reaching update (vote of every part + one DLS step on the leading
//    part's chain) with the forearm alone or the whole skin's virtual taxels (7 parts,
//    182 taxels: hands 10, forearms 24, upper arms 35, torso 44), one part activated;
//  - the vote alone over the whole skin, and one DLS solve alone;
//  - one gaze update (nearest object + fixation solves + smoothing) while tracking a still
//    or a moving target, and one fixation solve from straight ahead.
//
//   build-control/tests/bench/control_bench
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "control/avoid_reach_controller.h"
#include "control/gaze_controller.h"

namespace periskin {
namespace {

const RobotModel& icub() {
  static const RobotModel m = RobotModel::icub_v2();
  return m;
}

// A part with `n` taxels on a 4 cm cylinder around its frame's y axis; the first
// `active` of them over the threshold.
ControlPart cylinder_part(const char* link, int n, int active, const JointVector& q) {
  ControlPart part = make_control_part(icub(), link, link);
  const Iso3 f = chain_frame(icub(), q, part.chain, part.frame);
  for (int i = 0; i < n; ++i) {
    const double t = 2 * kPi * (i % 12) / 12.0;
    const Vec3 n_local(std::cos(t), 0, std::sin(t));
    const Vec3 p_local = 0.04 * n_local + Vec3(0, -0.01 * (i / 12 + 1), 0);
    part.taxels.push_back({f * p_local, f.linear() * n_local, i < active ? 0.7 : 0.1, i});
  }
  return part;
}

std::vector<ControlPart> whole_skin(const JointVector& q, bool all) {
  std::vector<ControlPart> parts;
  parts.push_back(cylinder_part("l_forearm", 24, 6, q));
  if (!all) return parts;
  parts.push_back(cylinder_part("l_hand", 10, 0, q));
  parts.push_back(cylinder_part("l_upper_arm", 35, 0, q));
  parts.push_back(cylinder_part("r_hand", 10, 0, q));
  parts.push_back(cylinder_part("r_forearm", 24, 0, q));
  parts.push_back(cylinder_part("r_upper_arm", 35, 0, q));
  parts.push_back(cylinder_part("chest", 44, 0, q));
  return parts;
}

// One controller tick while moving (the state stays Moving: the same taxels vote each time).
void BM_ControllerUpdate(benchmark::State& state) {
  const JointVector q = icub().home();
  const std::vector<ControlPart> parts = whole_skin(q, state.range(0) != 0);
  AvoidReachController c;
  c.set_mode(ControlMode::Avoid);
  for (auto _ : state) {
    const JointVector& qdot = c.update(icub(), q, parts, 0.4, 1e-3);
    benchmark::DoNotOptimize(qdot.data());
  }
  if (c.status().phase != ControlPhase::Moving) state.SkipWithError("not moving");
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ControllerUpdate)->ArgName("whole_skin")->Arg(0)->Arg(1);

void BM_VoteWholeSkin(benchmark::State& state) {
  const std::vector<ControlPart> parts = whole_skin(icub().home(), true);
  std::vector<int> voters;
  std::vector<PartVote> votes(parts.size());
  for (auto _ : state) {
    for (std::size_t i = 0; i < parts.size(); ++i)
      votes[i] = vote_part(parts[i].taxels, 0.4, VoteWeighting::WeightedMean, &voters);
    benchmark::DoNotOptimize(most_activated(votes));
  }
  state.SetItemsProcessed(state.iterations() * 182);  // taxels per second
}
BENCHMARK(BM_VoteWholeSkin);

void BM_DlsSolve(benchmark::State& state) {
  const JointVector q = icub().home();
  const Vec3 p = chain_point(icub(), q, ChainId::LeftArm, 7, Vec3(0.04, -0.07, 0));
  const PointVelocityTask task{ChainId::LeftArm, 7, p, Vec3(0.05, -0.05, 0.07),
                               state.range(0) != 0};
  for (auto _ : state) {
    const PointVelocitySolution s = solve_point_velocity(icub(), q, task, DlsParams{}, 1e-3);
    benchmark::DoNotOptimize(s.qdot.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_DlsSolve)->ArgName("use_torso")->Arg(0)->Arg(1);

// One gaze update with 3 objects (one out of reach), after 3 s of tracking. Arg 0: the
// target stands still (perception reports at camera rate, so most ticks see an
// unchanged target and reuse the final fixation); arg 1: it moves every tick (both
// fixation solves run).
void BM_GazeUpdate(benchmark::State& state) {
  std::vector<GazeObject> seen = {
      {1, Vec3(-0.9, 0.0, 0.2)}, {2, Vec3(-0.3, -0.15, 0.1)}, {3, Vec3(-0.35, 0.2, 0.3)}};
  GazeController gaze;
  JointVector q = icub().home();
  for (int i = 0; i < 3000; ++i) q = icub().clamp(q + gaze.update(icub(), q, seen, 1e-3) * 1e-3);
  const bool moves = state.range(0) != 0;
  for (auto _ : state) {
    if (moves) seen[1].position.y() += 1e-7;  // 0.1 mm/s
    const JointVector& qdot = gaze.update(icub(), q, seen, 1e-3);
    benchmark::DoNotOptimize(qdot.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_GazeUpdate)->ArgName("target_moves")->Arg(0)->Arg(1);

void BM_SolveFixation(benchmark::State& state) {
  const JointVector q = icub().home();
  const Vec3 target(-0.3, -0.15, 0.1);
  for (auto _ : state) {
    const Fixation f = solve_fixation(icub(), q, target);
    benchmark::DoNotOptimize(f.q.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SolveFixation);

}  // namespace
}  // namespace periskin

BENCHMARK_MAIN();
