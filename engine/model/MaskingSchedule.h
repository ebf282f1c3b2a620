#pragma once
// The cosine masking schedule of the masked transformer (spec §3.4 training, §4.1 decoding).
// gamma(t) = cos(pi t / 2) for t in [0, 1]: the fraction of tokens that are (still) masked at "time" t.
// Counts are rounded half-to-even (like Python's round and torch.round) and clamped to at least 1.
#include <torch/torch.h>

#include <cstdint>
#include <vector>

namespace momask::model {

// cos(pi t / 2): 1 at t = 0, 0 at t = 1, strictly decreasing in between.
double maskRatio(double t);

// max(1, round(maskRatio(t) * total)) for total >= 1; 0 for total == 0 (nothing to mask).
int64_t maskCount(double t, int64_t total);

// Element-wise maskCount over tensors: t [B] (floating, per-sample time) or a 0-dim tensor, and
// total [B] int64 -> [B] int64. Also clamped to total, so a count never exceeds the slots available.
torch::Tensor maskCounts(const torch::Tensor& t, const torch::Tensor& total);

// The decoding times linspace(0, 1, steps) (0 and 1 included; {0} for steps == 1), steps >= 1.
std::vector<double> decodingTimes(int steps);

}  // namespace momask::model
