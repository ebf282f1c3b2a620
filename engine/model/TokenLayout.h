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
    // The scale block a slot (0 <= slot < totalSlots()) belongs to.
    int scaleOf(int slot) const {
        int i = 0;
        while (i + 1 < scaleCount() && slot >= firstSlot(i + 1)) ++i;
        return i;
    }
    // The time a slot's token stands for, in latent frames (4 motion frames each): the centre of the
    // finest-scale frames it covers, f k + (f - 1) / 2 for slot k of a block with factor f. Scales
    // {4, 2, 1}: coarse slot 0 -> 1.5, middle slot 0 -> 0.5, slot 1 -> 2.5, fine slot 1 -> 1.
    double slotTime(int slot) const {
        const int i = scaleOf(slot), f = scales[i];
        return f * (slot - firstSlot(i)) + (f - 1) / 2.0;
    }
};

}  // namespace momask::model
