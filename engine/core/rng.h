// Seeded random numbers that give the same sequence on every platform.
//
// std::normal_distribution and friends are implementation-defined, so scenario
// tests could not rely on them. Rng is xoshiro256** seeded through splitmix64,
// with its own uniform and Gaussian transforms.
#pragma once

#include <array>
#include <cstdint>

namespace periskin {

class Rng {
 public:
  explicit Rng(std::uint64_t seed = 1);

  std::uint64_t next_u64();
  // Uniform in [0, 1).
  double uniform();
  // Uniform in [lo, hi).
  double uniform(double lo, double hi);
  // Uniform integer in [lo, hi] (inclusive).
  int uniform_int(int lo, int hi);
  // Gaussian with the given mean and standard deviation (Box-Muller, cached pair).
  double gaussian(double mean = 0.0, double sigma = 1.0);

  // An independent generator for a sub-stream (e.g. one per trial), derived
  // deterministically from this generator's seed and `stream`.
  Rng fork(std::uint64_t stream) const;

 private:
  std::array<std::uint64_t, 4> s_{};
  std::uint64_t seed_ = 0;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace periskin
