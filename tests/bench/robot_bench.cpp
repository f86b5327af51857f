// Forward kinematics of the iCub model: all link poses (every chain) per second,
// and one arm Jacobian.
#include <benchmark/benchmark.h>

#include <vector>

#include "robot/robot_model.h"

namespace periskin {
namespace {

const RobotModel& icub() {
  static const RobotModel m = RobotModel::icub_v2();
  return m;
}

// All 5 chains (torso, 2 arms, 2 eyes: 39 DH links), every named link pose, into a
// caller-owned array (the hot-loop overload).
void BM_LinkPosesAllChains(benchmark::State& state) {
  const RobotModel& m = icub();
  JointVector q = m.home();
  std::vector<Iso3> out(m.links().size());
  for (auto _ : state) {
    m.link_poses(q, out.data());
    benchmark::DoNotOptimize(out.data());
    q[kLeftElbow] += 1e-9;  // defeat caching by the optimiser
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_LinkPosesAllChains);

// The same through the allocating overload (returns a new vector).
void BM_LinkPosesVector(benchmark::State& state) {
  const RobotModel& m = icub();
  JointVector q = m.home();
  for (auto _ : state) {
    auto poses = m.link_poses(q);
    benchmark::DoNotOptimize(poses.data());
    q[kLeftElbow] += 1e-9;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_LinkPosesVector);

// One 10-link arm chain.
void BM_ArmFrames(benchmark::State& state) {
  const DhChain& arm = icub().chain(ChainId::LeftArm);
  VecX q = icub().chain_angles(ChainId::LeftArm, icub().home());
  Iso3 out[10];
  for (auto _ : state) {
    arm.frames(q.data(), out);
    benchmark::DoNotOptimize(out);
    q[6] += 1e-9;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ArmFrames);

// 6 x 10 Jacobian of the hand frame's origin (frames included).
void BM_ArmJacobian(benchmark::State& state) {
  const DhChain& arm = icub().chain(ChainId::LeftArm);
  VecX q = icub().chain_angles(ChainId::LeftArm, icub().home());
  const Vec3 p = arm.frames(q)[9].translation();
  for (auto _ : state) {
    auto j = arm.jacobian(q, 9, p);
    benchmark::DoNotOptimize(j.data());
    q[6] += 1e-9;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ArmJacobian);

// The Jacobian alone from frames computed once (the controller's pattern).
void BM_ArmJacobianFromFrames(benchmark::State& state) {
  const DhChain& arm = icub().chain(ChainId::LeftArm);
  const VecX q = icub().chain_angles(ChainId::LeftArm, icub().home());
  Iso3 f[10];
  arm.frames(q.data(), f);
  Vec3 p = f[9].translation();
  Eigen::Matrix<double, 6, Eigen::Dynamic> j(6, 10);
  for (auto _ : state) {
    arm.jacobian(f, 9, p, j);
    benchmark::DoNotOptimize(j.data());
    p.x() += 1e-12;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ArmJacobianFromFrames);

}  // namespace
}  // namespace periskin

BENCHMARK_MAIN();
