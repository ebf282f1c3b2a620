#pragma once
// Tensor views of the multi-scale slot layout (engine/model/TokenLayout.h): which slots of the
// concatenated token sequence [B, S] (S = layout.totalSlots()) hold real tokens, and per-scale blocks.
#include <torch/torch.h>

#include <vector>

#include "engine/model/TokenLayout.h"

namespace momask::model {

// latentLengths [B] int64 (n = frames / 4, each in [0, layout.maxLatent]) -> [B, S] bool, true on the
// first n / scales[i] slots of every scale block i. Throws momask::Error for a length out of range.
torch::Tensor validSlotMask(const TokenLayout& layout, const torch::Tensor& latentLengths);

// [S] int64: the scale index owning each slot.
torch::Tensor slotScaleIndex(const TokenLayout& layout);

// Splits [B, S, ...] along dim 1 into one view per scale, [B, layout.slots(i), ...] (coarse first).
std::vector<torch::Tensor> splitByScale(const TokenLayout& layout, const torch::Tensor& slots);

}  // namespace momask::model
