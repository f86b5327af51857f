// Benchmarks of engine/pps (Google Benchmark):
//  - activation evaluations for 200, 2,000 and 10,000 taxels x 1, 4 and 16 objects, 1D and 2D,
//    through the fast batch evaluator (evaluate_activations) and through the reference
//    evaluator that follows the original code (kernel sum and rescaling at every query);
//  - the cost of one learning update (a 3 s buffer turned into examples for 24 taxels),
//    of one sample instant of the learner, and of one table rebuild.
// items_per_second = taxel-object evaluations per second; in_rf = share of pairs in an RF.
//
//   build-pps/tests/bench/pps_bench --benchmark_filter=Activation
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "core/rng.h"
#include "pps/activation_evaluator.h"
#include "pps/event_learner.h"
#include "pps/original_parzen.h"

namespace periskin {
namespace {

constexpr int kRepresentations = 80;  // virtual taxels of a whole iCub skin

PpsParams params_for(bool two_d) {
  return two_d ? PpsParams::two_dimensional() : PpsParams{};
}

// Counts shaped like a learned representation: contact likelier near the skin.
void fill_counts(Representation& r, Rng& rng) {
  const int n = r.bin_count();
  std::vector<std::uint32_t> pos(n), neg(n);
  for (int b = 0; b < n; ++b) {
    const double d = r.d_axis().centre(b / r.ttc_axis().bins);
    const double p = d < 0 ? 0.05 : std::exp(-d / 0.05);
    pos[b] = static_cast<std::uint32_t>(rng.uniform_int(0, 40) * p + 1);
    neg[b] = static_cast<std::uint32_t>(rng.uniform_int(0, 40) * (1 - p) + 1);
  }
  r.set_counts(pos, neg);
}

struct Setup {
  PartRepresentation part;
  TaxelBatch taxels;
  std::vector<PerceivedObject> objects;
  std::vector<OriginalParzenEvaluator> reference;
  double in_rf = 0;
};

// Taxels on a forearm-like cylinder (radius 4 cm, 30 cm long, normals outward),
// objects moving towards it from up to 25 cm away.
Setup make_setup(int n_taxels, int n_objects, bool two_d) {
  Rng rng(42);
  const PpsParams p = params_for(two_d);
  std::vector<int> ids(kRepresentations);
  for (int k = 0; k < kRepresentations; ++k) ids[k] = 12 * k + 3;
  Setup s{PartRepresentation("body", p, {}, ids), {}, {}, {}, 0};
  for (int k = 0; k < kRepresentations; ++k) {
    fill_counts(s.part.representation(k), rng);
    s.reference.emplace_back(p, s.part.representation(k).positive_counts(),
                             s.part.representation(k).negative_counts());
  }
  s.taxels.reserve(n_taxels);
  for (int i = 0; i < n_taxels; ++i) {
    const double a = rng.uniform(0, 2 * kPi), x = rng.uniform(0, 0.3);
    const Vec3 n(0, std::cos(a), std::sin(a));
    s.taxels.add(Vec3(x, 0, 0) + 0.04 * n, n, i % kRepresentations);
  }
  for (int j = 0; j < n_objects; ++j) {
    PerceivedObject o;
    o.id = j;
    const double a = rng.uniform(0, 2 * kPi), r = rng.uniform(0.05, 0.25);
    o.position = Vec3(rng.uniform(0, 0.3), r * std::cos(a), r * std::sin(a));
    o.velocity = -0.3 * Vec3(0, std::cos(a), std::sin(a));
    o.radius = 0.02;
    s.objects.push_back(o);
  }
  // Share of taxel-object pairs inside an RF and the range.
  std::size_t inside = 0;
  for (std::size_t i = 0; i < s.taxels.size(); ++i)
    for (const auto& o : s.objects) {
      const TaxelObservation ob = observe(s.taxels.pose(i), o, p);
      inside += ob.inside && ob.distance >= p.d_min && ob.distance <= p.d_max;
    }
  s.in_rf = static_cast<double>(inside) / (static_cast<double>(s.taxels.size()) * s.objects.size());
  return s;
}

void BM_Activation(benchmark::State& state) {
  const bool two_d = state.range(2) != 0;
  const Setup s =
      make_setup(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), two_d);
  std::vector<float> out(s.taxels.size());
  for (auto _ : state) {
    evaluate_activations(s.part, s.taxels, s.objects, out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() *
                          static_cast<long>(s.taxels.size() * s.objects.size()));
  state.counters["in_rf"] = s.in_rf;
}

void BM_ActivationReference(benchmark::State& state) {
  const bool two_d = state.range(2) != 0;
  const Setup s =
      make_setup(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), two_d);
  std::vector<float> out(s.taxels.size());
  for (auto _ : state) {
    evaluate_activations_original(s.part.params(), s.reference, s.taxels, s.objects, out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() *
                          static_cast<long>(s.taxels.size() * s.objects.size()));
  state.counters["in_rf"] = s.in_rf;
}

void activation_args(benchmark::internal::Benchmark* b) {
  b->ArgNames({"taxels", "objects", "2d"});
  for (int two_d : {0, 1})
    for (int n : {200, 2000, 10000})
      for (int m : {1, 4, 16}) b->Args({n, m, two_d});
}

BENCHMARK(BM_Activation)->Apply(activation_args);
BENCHMARK(BM_ActivationReference)
    ->Apply(activation_args)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(0.2);

// A forearm: 24 virtual taxels on a cylinder, an object falling onto taxel 0 for 3 s.
struct LearningSetup {
  PartRepresentation part{"l_forearm", PpsParams{}, {}, {}};
  std::vector<TaxelPose> poses;
};

LearningSetup make_learning(bool two_d) {
  std::vector<int> ids(24);
  for (int k = 0; k < 24; ++k) ids[k] = 12 * k + 3;
  LearningSetup s{PartRepresentation("l_forearm", params_for(two_d), {}, ids), {}};
  for (int k = 0; k < 24; ++k) {
    const double a = 2 * kPi * (k % 8) / 8.0, x = 0.05 * (k / 8);
    const Vec3 n(0, std::cos(a), std::sin(a));
    s.poses.push_back({Vec3(x, 0, 0) + 0.04 * n, n});
  }
  return s;
}

void fill_buffer(PartLearner& learner, const LearningSetup& s) {
  const Vec3 target = s.poses[0].position, n = s.poses[0].normal;
  for (int k = 0; k < 60; ++k) {  // 3 s at 50 ms, from 24 cm to the skin
    PerceivedObject o;
    o.id = 1;
    o.position = target + n * (0.24 - 0.004 * k) + Vec3(0.01, 0, 0);
    o.velocity = -0.08 * n;
    const PerceivedObject objs[1] = {o};
    learner.observe(k * 0.05, s.poses, objs);
  }
}

void BM_LearningUpdate(benchmark::State& state) {
  LearningSetup s = make_learning(state.range(0) != 0);
  PartLearner learner(s.part);
  const int touched[] = {3};
  for (auto _ : state) {
    state.PauseTiming();
    learner.clear();
    fill_buffer(learner, s);
    state.ResumeTiming();
    const LearningReport r = learner.learn_contact(3.0, 1, touched, s.part);
    benchmark::DoNotOptimize(r);
  }
  state.counters["buffered_samples"] = 60;
}
BENCHMARK(BM_LearningUpdate)->ArgName("2d")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// One sample instant of the learner: 24 taxels related to one object.
void BM_LearnerSample(benchmark::State& state) {
  LearningSetup s = make_learning(false);
  PartLearner learner(s.part);
  PerceivedObject o;
  o.id = 1;
  o.position = s.poses[0].position + 0.1 * s.poses[0].normal;
  const PerceivedObject objs[1] = {o};
  double t = 0;
  for (auto _ : state) {
    learner.observe(t, s.poses, objs);
    t += 0.05;
  }
}
BENCHMARK(BM_LearnerSample)->Unit(benchmark::kMicrosecond);

void BM_TableRebuild(benchmark::State& state) {
  Rng rng(1);
  Representation r(params_for(state.range(0) != 0));
  fill_counts(r, rng);
  for (auto _ : state) {
    r.add_sample(0.05, 0.5, true);  // counts change: the table is rebuilt
    benchmark::DoNotOptimize(r.table().values.data());
  }
}
BENCHMARK(BM_TableRebuild)->ArgName("2d")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace periskin

BENCHMARK_MAIN();
