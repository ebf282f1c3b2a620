#pragma once
// The slot layout of multi-scale motion tokens (spec §3.1), torch-free.
// A motion of m frames has a latent length n = m / 4 (down-sampling x4). Scale i has down-sampling
// factor scales[i] (coarse first, e.g. {4, 2, 1}) and owns maxLatent / scales[i] slots in the
// concatenated token sequence; its first n / scales[i] slots are real tokens, the rest PAD.
// The layout is fixed regardless of length, so one transformer sees one sequence shape.
#include <numeric>
#include <vector>

namespace momask::model {

struct TokenLayout {
    std::vector<int> scales;   // down-sampling factors, coarse first, last must be 1
    int maxLatent = 80;        // latent slots at the finest scale (max frames / 4); divisible by every scale

    int scaleCount() const { return static_cast<int>(scales.size()); }
    int slots(int scale) const { return maxLatent / scales[scale]; }
    int firstSlot(int scale) const {
        int s = 0;
        for (int i = 0; i < scale; ++i) s += slots(i);
        return s;
    }
    int totalSlots() const { return firstSlot(scaleCount()); }
    // Real tokens of scale `scale` for latent length n (n <= maxLatent).
    int validTokens(int scale, int latentLength) const { return latentLength / scales[scale]; }
    int validTotal(int latentLength) const {
        int s = 0;
        for (int i = 0; i < scaleCount(); ++i) s += validTokens(i, latentLength);
        return s;
    }
};

}  // namespace momask::model
