#pragma once
// Training-time corruption of token sequences for the masked transformer (spec §3.4, BERT-style).
// Per sample: tau ~ U(0,1), k = clamp(round(S cos(pi tau / 2)), 1) with S = all slots (PAD included);
// k slots drawn by a random permutation, intersected with the valid slots -> the mask set M (the
// only slots that carry a loss). Inputs on M: a random code with randomCodeProb, else MASK with
// maskProb, else the true token. Valid slots outside M become a random code with perturbProb.
// With conditionDropProb a sample's text features are dropped (zeroed) for classifier-free guidance.
// With scaleMaskProb a sample's mask set is drawn by scale instead: a scale i uniformly, its valid
// slots masked with the same cosine ratio (k = clamp(round(Nv_i cos(pi tau' / 2)), 1, Nv_i) of them),
// every valid slot of the finer scales masked, the coarser scales given. It trains what
// coarse-to-fine decoding asks (DecodeOptions::coarseToFine): a scale from the coarser ones. The
// global mask set rarely hides a whole scale behind visible coarser ones, so a model trained on it
// alone learns to copy neighbours within a scale and reads the coarser scales hardly at all
// (`momask eval scales`, docs/RESULTS.md). Its random numbers are drawn after all the others, so
// scaleMaskProb 0 draws exactly the reference corruption.
// With spanMaskProb a sample's mask set is one span of time instead (drawn after the by-scale one,
// and replacing it): w = clamp(round(n cos(pi tau'' / 2)), 1, n) latent frames of the n valid ones
// (the same cosine ratio), starting at a uniform frame in [0, n - w], and every valid slot of every
// scale whose frames [f k, f k + f) overlap it. A slot inside a span has no visible neighbour to
// copy, in its own scale or another: the model must carry the motion across the span from its edges
// and the text, the gait's phase included, which is what the first decoding steps ask of it.
#include <torch/torch.h>

#include <cstdint>

#include "engine/model/CorruptionConfig.h"
#include "engine/model/TokenLayout.h"

namespace momask::model {

struct CorruptedTokens {
    torch::Tensor inputs;         // [B, S] int64: the transformer input
    torch::Tensor maskSet;        // [B, S] bool: M (always within the valid slots)
    torch::Tensor dropCondition;  // [B] bool: samples whose text condition is dropped
};

// tokens [B, S] int64 (codes < codebookSize on valid slots; PAD elsewhere, left unchanged),
// valid [B, S] bool. Codes are drawn from [0, codebookSize); MASK = codebookSize. Every random number
// comes from `generator` (a CPU generator), so a seed reproduces the corruption exactly.
// layout: the slots' scales and frames, required when config.scaleMaskProb or spanMaskProb > 0
// (throws momask::Error otherwise; S must then be layout->totalSlots()).
CorruptedTokens corruptTokens(const torch::Tensor& tokens, const torch::Tensor& valid, int64_t codebookSize,
                              const CorruptionConfig& config, torch::Generator& generator,
                              const TokenLayout* layout = nullptr);

}  // namespace momask::model
