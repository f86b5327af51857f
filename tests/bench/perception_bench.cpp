// The robot's eyes: the stereo pipeline per pair of 320x240 images (OpenCV held to one
// thread: "on one core") and the rendering of an eye pair on the GL there is (llvmpipe
// on the build machine).
//
//   BM_StereoPair          the whole pipeline (flow, both colour trackers, triangulation,
//                          Kalman filter) on a pre-rendered sequence of an orange ball
//                          crossing the view; `pairs_per_s` against the target of 60
//   BM_StereoMotionOnly    only the optical flow of both eyes (the costliest stage)
//   BM_EyePairRender       both eyes rendered and read back (what the host pays per pair)
//   BM_ReferenceBlur       a fixed reference: two 5x5 Gaussian blurs of a 320x240 RGBA
//                          image; the notes quote the others as multiples of it, since the
//                          machine is shared and absolute times are noisy
//
// Run: build/tests/bench/perception_bench [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "eye_rig.h"
#include "perception/independent_motion.h"
#include "perception/stereo_pipeline.h"

namespace periskin {
namespace {

constexpr int kSequence = 90;
constexpr double kFrame = 1.0 / 30.0;

struct Sequence {
  std::vector<testing::EyeRig::Pair> pairs;
  Iso3 left, right;
  CameraIntrinsics intrinsics;
};

// 3 s of an orange ball at 12 cm/s crossing in front of the robot, the eyes fixating
// the middle of its path (rendered once).
const Sequence& sequence() {
  static const Sequence s = [] {
    testing::EyeRig rig;
    const Vec3 start(-0.50, -0.15, 0.12), velocity(0.0, 0.12, -0.02);
    rig.fixate(start + velocity * 1.5);
    rig.spheres.push_back({start});
    Sequence out;
    for (int i = 0; i < kSequence; ++i) {
      rig.spheres[0].centre = start + velocity * (i * kFrame);
      out.pairs.push_back(rig.render());
    }
    out.left = rig.eye_pose(Side::Left);
    out.right = rig.eye_pose(Side::Right);
    out.intrinsics = rig.intrinsics;
    return out;
  }();
  return s;
}

void BM_StereoPair(benchmark::State& state) {
  cv::setNumThreads(1);
  const Sequence& s = sequence();
  StereoPipeline pipeline({}, 1);
  int i = 0;
  std::int64_t pairs = 0;
  for (auto _ : state) {
    if (i == kSequence) {  // start the sequence again with a fresh track
      state.PauseTiming();
      pipeline.reset();
      i = 0;
      state.ResumeTiming();
    }
    const auto& p = s.pairs[std::size_t(i)];
    pipeline.process(i * kFrame, {&p.left, s.left, s.intrinsics},
                     {&p.right, s.right, s.intrinsics});
    ++i;
    ++pairs;
  }
  state.counters["pairs_per_s"] = benchmark::Counter(double(pairs), benchmark::Counter::kIsRate);
  state.counters["tracks"] = double(pipeline.counters().tracks_started);
  state.counters["measured"] = double(pipeline.counters().measurements);
}
BENCHMARK(BM_StereoPair)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_StereoMotionOnly(benchmark::State& state) {
  cv::setNumThreads(1);
  const Sequence& s = sequence();
  IndependentMotion left, right;
  cv::Mat gl, gr;
  int i = 0;
  for (auto _ : state) {
    const auto& p = s.pairs[std::size_t(i)];
    cv::cvtColor(cv::Mat(240, 320, CV_8UC4, const_cast<std::uint8_t*>(p.left.rgba.data())), gl,
                 cv::COLOR_RGBA2GRAY);
    cv::cvtColor(cv::Mat(240, 320, CV_8UC4, const_cast<std::uint8_t*>(p.right.rgba.data())), gr,
                 cv::COLOR_RGBA2GRAY);
    left.process(gl, s.intrinsics, s.left.linear());
    right.process(gr, s.intrinsics, s.right.linear());
    i = (i + 1) % kSequence;
  }
}
BENCHMARK(BM_StereoMotionOnly)->Unit(benchmark::kMillisecond)->MinTime(1.0);

void BM_EyePairRender(benchmark::State& state) {
  testing::EyeRig rig;
  const Vec3 start(-0.50, -0.15, 0.12), velocity(0.0, 0.12, -0.02);
  rig.fixate(start + velocity * 1.5);
  rig.spheres.push_back({start});
  int i = 0;
  for (auto _ : state) {
    rig.spheres[0].centre = start + velocity * (i * kFrame);
    benchmark::DoNotOptimize(rig.render());
    i = (i + 1) % kSequence;
  }
  state.counters["pairs_per_s"] =
      benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_EyePairRender)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_ReferenceBlur(benchmark::State& state) {
  cv::setNumThreads(1);
  const Sequence& s = sequence();
  cv::Mat out;
  for (auto _ : state) {
    for (const Image* img : {&s.pairs[0].left, &s.pairs[0].right}) {
      cv::GaussianBlur(cv::Mat(240, 320, CV_8UC4, const_cast<std::uint8_t*>(img->rgba.data())),
                       out, cv::Size(5, 5), 0);
      benchmark::DoNotOptimize(out.data);
    }
  }
}
BENCHMARK(BM_ReferenceBlur)->Unit(benchmark::kMicrosecond)->MinTime(1.0);

}  // namespace
}  // namespace periskin

BENCHMARK_MAIN();
