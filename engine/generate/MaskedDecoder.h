#pragma once
// Iterative masked decoding with classifier-free guidance (spec §4.1-4.2).
//
// valid slots come from the latent lengths; "free" slots = valid minus the optional keep mask
// (inpainting: slots whose given code is fixed from the start), Nv = free slots per prompt.
// For t in linspace(0, 1, L): k = clamp(round(cos(pi t / 2) Nv), 1, Nv); the k lowest-confidence
// slots, ranked globally over all scales, are (re)masked and re-predicted; every other slot is fixed
// for good. Prediction: guided logits u + s (c - u), keep the top ceil((1 - topKRatio) K) logits,
// Gumbel-max sample with temperature; confidence = softmax of the unfiltered guided logits (no
// temperature) at the prediction. The first step predicts every free slot, the last re-predicts one.
// Re-masking ranks the slots by log(confidence) + c (1 - t') g, g ~ Gumbel(0, 1), c = choiceTemperature,
// t' the next step's time (MaskGIT's choice temperature): with c > 0 the early steps fix a random
// mix of likely slots instead of always the most confident ones, so samples of one prompt differ;
// the noise fades to 0 at the last step. c = 0 ranks by confidence alone.
// timeOrder: the ranking is by time instead, -slotTime (coarse first at equal times): each step
// fixes the earliest of the slots still free and re-predicts the later ones given them, left to
// right, so no two far-apart slots are committed before the ones between them (choiceTemperature
// is then unused).
// coarseToFine: the schedule above runs once per scale, coarse first, over that scale's free slots
// (Nv of that scale), with the finer scales' slots MASK until their turn and the coarser ones fixed:
// L steps per scale. Otherwise it runs once over the free slots of every scale (the reference code).
// scales = k > 0: only the slots of the coarsest k scales are free; the finer ones stay MASK (their
// kept slots, if any, keep their codes), as every slot of a scale is MASK in training when the mask
// ratio is high, and the motion is decoded from the coarse scales alone.
//
// Reproducible: every random number comes from a CPU generator seeded with options.seed.
// The text keys/values are computed once per decode() (MaskedTransformer's TextContext).
#include <torch/torch.h>

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>

#include "engine/generate/DecodeOptions.h"
#include "engine/generate/GenerationProgress.h"
#include "engine/model/MaskedTransformer.h"

namespace momask::generate {


// Shapes: B prompts, L text tokens, S slots (model config layout).
struct DecodeRequest {
    torch::Tensor textFeatures;   // [B, L, Dt] float32
    torch::Tensor textPadding;    // [B, L] bool, true = pad
    torch::Tensor latentLengths;  // [B] int64, n = frames / 4, in [1, maxLatent]
    torch::Tensor keepMask;       // optional [B, S] bool: slots fixed from the start (valid slots only)
    torch::Tensor keepTokens;     // [B, S] int64 with codes < K where keepMask is true (required with keepMask)
};

struct DecodeResult {
    DecodeStatus status = DecodeStatus::Completed;
    int stepsCompleted = 0;
    // [B, S] int64 on the CPU: codes < K on every valid slot (with DecodeOptions::scales, MASK (K) on
    // the slots of the scales left out), PAD (K + 1) elsewhere. When cancelled:
    // the state after the last completed step, MASK (K) on the slots that were not fixed yet.
    torch::Tensor tokens;
};

class MaskedDecoder {
public:
    MaskedDecoder(model::MaskedTransformer model, DecodeOptions options);

    const DecodeOptions& options() const { return options_; }

    // Runs the model in eval mode under InferenceMode (its training flag is restored afterwards).
    // onStep (optional) is called on the calling thread after every step. `cancel` (optional) is
    // checked before every step: once it is true, decode returns Cancelled without another step.
    // Throws momask::Error for inputs that do not match the model.
    DecodeResult decode(const DecodeRequest& request, const ProgressCallback& onStep = {},
                        const std::atomic<bool>* cancel = nullptr);

private:
    model::MaskedTransformer model_;
    DecodeOptions options_;
};

}  // namespace momask::generate
