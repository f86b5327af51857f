// The physics alone (engine/physics, Bullet): ticks per second with the full iCub body
// (every link a kinematic body, both arms and the torso moving) and 1, 10, 50 objects,
// reported as the real-time factor `rtf` (1 tick = 1 ms of simulated time).
//
//   BM_PhysicsBodyOnly          the moving body, no objects
//   BM_PhysicsThrown/N          N objects thrown at the body (chest, arms, hands) at 1-3 m/s,
//                               thrown again once they fall below the hands or after 1.5 s:
//                               always flying, bouncing and touching (the worst case)
//   BM_PhysicsApproach/N        N objects carried at 5-15 cm/s towards skin taxels (the
//                               paper's approach / the GUI's shower), restarted on contact
//   BM_PhysicsResting/N         N objects dropped on the arms, hands and floor, settled
//
// The whole simulation's target is 20x real time with 10 objects on one core,
// i.e. 50 us per tick for everything: physics, touch, perception, PPS and learning.
#include <benchmark/benchmark.h>

#include <vector>

#include "core/rng.h"
#include "physics/physics_world.h"
#include "robot/robot_model.h"
#include "skin/procedural_skin.h"
#include "support/icub.h"

namespace periskin {
namespace {

using testing::icub;
const SkinModel& skin() { return testing::icub_skin(); }

// Two seconds of body motion (arms waving, torso turning), computed before timing so
// that the forward kinematics are not counted.
const std::vector<std::vector<Iso3>>& motion() {
  static const std::vector<std::vector<Iso3>> frames = [] {
    std::vector<std::vector<Iso3>> f;
    for (int t = 0; t < 2000; ++t) {
      const double w = 2 * kPi * t / 2000.0;
      JointVector q = icub().home();
      q[kLeftShoulderYaw] = 0.4 * std::sin(w);
      q[kLeftElbow] = deg2rad(50) + 0.35 * std::sin(2 * w);
      q[kRightShoulderPitch] = deg2rad(-30) + 0.3 * std::sin(w);
      q[kRightElbow] = deg2rad(50) + 0.3 * std::cos(w);
      q[kTorsoYaw] = 0.15 * std::sin(w);
      f.push_back(icub().link_poses(q));
    }
    return f;
  }();
  return frames;
}

// World positions of the taxels of the parts objects are aimed at (home posture).
std::vector<Vec3> targets() {
  const std::vector<Iso3> poses = icub().link_poses(icub().home());
  std::vector<Vec3> out;
  for (const SkinPart& part : skin().parts()) {
    const Iso3& link = poses[static_cast<std::size_t>(*icub().link_index(part.link))];
    for (std::size_t i = 0; i < part.taxels.size(); i += 7)
      out.push_back(link * part.taxels[i].position);
  }
  return out;
}

ObjectSpec random_object(Rng& rng, int i) {
  ObjectSpec s;
  s.shape = static_cast<ObjectShape>(i % 3);
  s.size = rng.uniform(0.015, 0.035);
  s.mass = rng.uniform(0.03, 0.15);
  return s;
}

void count_rtf(benchmark::State& state, const PhysicsWorld& w) {
  // kIsRate divides by the wall time: simulated seconds per second.
  state.counters["rtf"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * PhysicsWorld::kTimeStep,
                         benchmark::Counter::kIsRate);
  state.counters["objects"] = w.num_objects();
}

void BM_PhysicsBodyOnly(benchmark::State& state) {
  PhysicsWorld w(icub(), skin(), {}, motion()[0]);
  std::size_t t = 0;
  for (auto _ : state) {
    w.set_robot_pose(motion()[t++ % motion().size()]);
    w.step();
  }
  count_rtf(state, w);
}
BENCHMARK(BM_PhysicsBodyOnly)->Unit(benchmark::kMicrosecond);

void BM_PhysicsThrown(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  PhysicsWorld w(icub(), skin(), {}, motion()[0]);
  Rng rng(11);
  const std::vector<Vec3> aims = targets();
  std::vector<int> ids;
  std::vector<std::uint64_t> thrown_at;
  auto throw_at_body = [&](int id) {
    const Vec3 aim =
        aims[static_cast<std::size_t>(rng.uniform_int(0, static_cast<int>(aims.size()) - 1))];
    const Vec3 from =
        aim + Vec3(rng.uniform(-0.45, -0.3), rng.uniform(-0.15, 0.15), rng.uniform(0.0, 0.2));
    Iso3 pose = Iso3::Identity();
    pose.translation() = from;
    w.set_object_pose(id, pose);
    const double speed = rng.uniform(1.0, 3.0);
    // Aimed a little high: the throw arcs down under gravity over ~0.4 m.
    const Vec3 dir = (aim - from).normalized();
    const double flight = (aim - from).norm() / speed;
    w.set_object_velocity(id, speed * dir + Vec3(0, 0, 0.5 * 9.81 * flight),
                          Vec3(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-5, 5)));
  };
  for (int i = 0; i < n; ++i) {
    ObjectSpec s = random_object(rng, i);
    s.pose.translation() = Vec3(-0.6, 0, 0.1 * i);
    ids.push_back(w.add_object(s).id);
    thrown_at.push_back(0);
  }
  for (int i = 0; i < n; ++i) throw_at_body(ids[static_cast<std::size_t>(i)]);
  std::size_t t = 0;
  auto tick = [&] {
    w.set_robot_pose(motion()[t++ % motion().size()]);
    w.step();
    for (std::size_t i = 0; i < ids.size(); ++i) {
      const std::optional<ObjectState> o = w.object(ids[i]);
      if (o && o->pose.translation().z() > -0.25 && w.ticks() - thrown_at[i] < 1500) continue;
      throw_at_body(ids[i]);
      thrown_at[i] = w.ticks();
    }
  };
  for (int k = 0; k < 500; ++k) tick();  // into the steady state
  int touches = 0;
  for (auto _ : state) {
    tick();
    touches += static_cast<int>(w.contacts().size());
  }
  count_rtf(state, w);
  state.counters["contacts_per_tick"] = static_cast<double>(touches) / state.iterations();
}
BENCHMARK(BM_PhysicsThrown)->Arg(1)->Arg(10)->Arg(50)->Unit(benchmark::kMicrosecond);

void BM_PhysicsApproach(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  PhysicsWorld w(icub(), skin(), {}, motion()[0]);
  Rng rng(12);
  const std::vector<Vec3> aims = targets();
  std::vector<int> ids;
  std::vector<std::uint64_t> started;
  auto approach = [&](int id) {
    const Vec3 aim =
        aims[static_cast<std::size_t>(rng.uniform_int(0, static_cast<int>(aims.size()) - 1))];
    const Vec3 from =
        aim + Vec3(rng.uniform(-0.25, -0.15), rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1));
    Iso3 pose = Iso3::Identity();
    pose.translation() = from;
    w.set_object_pose(id, pose);
    w.carry_object(id, rng.uniform(0.05, 0.15) * (aim - from).normalized());
  };
  for (int i = 0; i < n; ++i) {
    ObjectSpec s = random_object(rng, i);
    s.pose.translation() = Vec3(-0.6, 0, 0.1 * i);
    ids.push_back(w.add_object(s).id);
    started.push_back(0);
    approach(ids.back());
  }
  std::size_t t = 0;
  int touches = 0;
  for (auto _ : state) {
    w.set_robot_pose(motion()[t++ % motion().size()]);
    w.step();
    touches += static_cast<int>(w.contacts().size());
    for (const SkinContact& c : w.contacts()) {
      const auto i =
          static_cast<std::size_t>(std::find(ids.begin(), ids.end(), c.object) - ids.begin());
      if (i < ids.size() && w.ticks() - started[i] > 200) {  // touched: a new approach
        approach(ids[i]);
        started[i] = w.ticks();
      }
    }
    for (std::size_t i = 0; i < ids.size(); ++i)
      if (w.ticks() - started[i] > 4000) {  // passed by
        approach(ids[i]);
        started[i] = w.ticks();
      }
  }
  count_rtf(state, w);
  state.counters["contacts_per_tick"] = static_cast<double>(touches) / state.iterations();
}
BENCHMARK(BM_PhysicsApproach)->Arg(1)->Arg(10)->Arg(50)->Unit(benchmark::kMicrosecond);

void BM_PhysicsResting(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  // Palms up, forearms forward: things can lie on them.
  JointVector q = icub().home();
  for (const int base :
       {static_cast<int>(kLeftShoulderPitch), static_cast<int>(kRightShoulderPitch)}) {
    const double a[7] = {-90, 10, 0, 70, -50, -60, 0};
    for (int j = 0; j < 7; ++j) q[base + j] = deg2rad(a[j]);
  }
  const std::vector<Iso3> poses = icub().link_poses(q);
  PhysicsWorld w(icub(), skin(), {}, poses);
  Rng rng(13);
  const Vec3 hands[2] = {
      poses[static_cast<std::size_t>(*icub().link_index("l_hand"))].translation(),
      poses[static_cast<std::size_t>(*icub().link_index("r_hand"))].translation()};
  for (int i = 0; i < n; ++i) {
    ObjectSpec s = random_object(rng, i);
    s.pose.translation() =
        i < 4 ? Vec3(hands[i % 2] + Vec3(rng.uniform(-0.02, 0.02), 0, 0.05 + 0.06 * (i / 2)))
              : Vec3(rng.uniform(-0.6, -0.2), rng.uniform(-0.4, 0.4), rng.uniform(-0.5, 0.3));
    w.add_object(s);
  }
  w.step(3.0);  // settle
  for (auto _ : state) {
    w.set_robot_pose(poses);
    w.step();
  }
  count_rtf(state, w);
  int sleeping = 0;
  for (const ObjectState& o : w.objects()) sleeping += o.sleeping;
  state.counters["sleeping"] = sleeping;
}
BENCHMARK(BM_PhysicsResting)->Arg(1)->Arg(10)->Arg(50)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace periskin

BENCHMARK_MAIN();
