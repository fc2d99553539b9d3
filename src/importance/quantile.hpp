// Exact weighted quantiles of non-negative floats by two histogram passes
// over their bit patterns (no sorting): the scene-wide normaliser of the
// importance maps (paper §3). Plumbing.
#pragma once

#include <span>
#include <vector>

namespace silimp {

// values[g][i] >= 0 with weights[g][i] >= 0, in groups (processed in
// parallel, combined in group order, so the result does not depend on the
// thread count). Returns the smallest value v with
//   sum of weights of values <= v  >=  q x total weight,
// q in [0, 1] (q = 1: the largest value of positive weight). 0 when the
// total weight is 0. Non-finite or negative entries are ignored.
double weightedQuantile(std::span<const std::span<const float>> values, std::span<const std::span<const float>> weights,
                        double q);

}  // namespace silimp
