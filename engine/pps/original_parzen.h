// A reference evaluator that follows the original code (peripersonal-space,
// parzenWindowEstimator), kept for comparison and for the benchmark:
//  - f is recomputed from the counts at every query;
//  - the kernel sum sum_i f_i N(x; left_edge_i, sigma) is evaluated at every query,
//    with the kernels at the bins' LEFT edges and sigma = one bin width times sigma_bins;
//  - the result is divided by the maximum of the same sum over a grid that is
//    recomputed at every query (10 points per bin in 1D, 2 x 2 per bin in 2D), so the
//    curve always peaks at 1.
// The original sampled that grid with a step of bin width TIMES the granularity,
// i.e. mostly outside the range; this reference uses the intended step (bin width
// divided by the granularity). It evaluates the same number of kernels per query,
// which is what the benchmark compares. Results are in [0, 1] (the original
// multiplied by 255).
//
// Never use this in the simulation: it is deliberately slow.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "pps/activation_evaluator.h"
#include "pps/params.h"

namespace periskin {

class OriginalParzenEvaluator {
 public:
  // Copies the counts (row-major D x TTC, as Representation stores them).
  OriginalParzenEvaluator(const PpsParams& params, std::vector<std::uint32_t> positive,
                          std::vector<std::uint32_t> negative);
  // 0 outside the range (ranges are closed, as in the original), else the rescaled sum.
  double activation(double d, double ttc = 0.0) const;

  // The unscaled kernel sum at (d, ttc) (the original's getF_X).
  double kernel_sum(double d, double ttc) const;
  const PpsParams& params() const { return params_; }

 private:
  PpsParams params_;
  std::vector<std::uint32_t> positive_, negative_;
};

// The batch query of evaluate_activations() computed the original way: per taxel
// and object the displacement is formed with Eigen, the RF tested with
// ReceptiveField, D and TTC computed with the scalar functions, and the activation
// taken from OriginalParzenEvaluator. `evaluators[k]` stands for representation k.
void evaluate_activations_original(const PpsParams& params,
                                   std::span<const OriginalParzenEvaluator> evaluators,
                                   const TaxelBatch& taxels,
                                   std::span<const PerceivedObject> objects, std::span<float> out);

}  // namespace periskin
