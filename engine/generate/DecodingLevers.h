#pragma once
// What each saving of our decoding loop is worth on its own (issue 18): the L guided steps of one
// generation timed as MaskedDecoder runs them, and again with one saving undone at a time, the way
// the official MoMask++ loop does that part (timed round-robin after one warm-up run, so that a
// change in the machine's load reaches every variant alike):
//   textEveryStep     the text's cross-attention keys/values (and cond_emb) computed at every step
//                     instead of once per prompt
//   paddedSlots       every slot of the layout run (the official code pads 300 frames to 320 and
//                     runs all 120 slots), instead of the slots the motion occupies
//   separateBranches  the conditional and unconditional logits from two forwards of B rows instead
//                     of one forward of 2B rows
//   fullSort          the top-k filter by a full sort of the codebook instead of torch::topk
//   paddedText        the caption's features padded to kPaddedTextTokens tokens (the official code
//                     pads T5's output to 120) instead of the longest caption of the batch
//   gradMode          under NoGradGuard (autograd bookkeeping off, but version counters and view
//                     tracking on) instead of InferenceMode
//   allUndone         all of the above at once (our modules in the official loop's shape)
// A step here = the guided logits of the batch + the top-k filter; the sampling and re-masking
// that follow are the same in every variant and left out. Times in ms for the L steps of one
// batch of B motions, the fastest of `repeats` runs. Needs a MaskedTransformer in eval mode
// semantics (set here, restored after).
#include <cstdint>

#include <torch/torch.h>

#include "engine/model/MaskedTransformer.h"

namespace momask::generate {

struct DecodingLeverTimes {
    double ours = 0.0, textEveryStep = 0.0, paddedSlots = 0.0, separateBranches = 0.0, fullSort = 0.0,
           paddedText = 0.0, gradMode = 0.0, allUndone = 0.0;
};

constexpr int64_t kPaddedTextTokens = 120;

struct DecodingLeverShape {
    int64_t latentLength = 1;   // n = frames / downFactor of every motion (<= layout.maxLatent)
    int steps = 16;
    double guidanceScale = 4.0;   // != 1 (the levers are about the guided loop)
    double topKRatio = 0.9;
    int repeats = 3;
};

// textFeatures [B, L, D] and textPadding [B, L] bool of B prompts (the text encoder's output).
DecodingLeverTimes timeDecodingLevers(model::MaskedTransformer& transformer, const torch::Tensor& textFeatures,
                                      const torch::Tensor& textPadding, const DecodingLeverShape& shape);

}  // namespace momask::generate
