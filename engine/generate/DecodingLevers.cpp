#include "engine/generate/DecodingLevers.h"

#include <algorithm>
#include <chrono>
#include <iterator>
#include <limits>

#include "engine/generate/DecodeOptions.h"
#include "engine/model/EvalModeScope.h"
#include "engine/model/SlotMask.h"
#include "engine/util/Error.h"

namespace momask::generate {
namespace {

struct Undone {
    bool textEveryStep = false, paddedSlots = false, separateBranches = false, fullSort = false, paddedText = false,
         gradMode = false;
};

// The L steps of one batch under `undone`, in ms (one run).
double runSteps(model::MaskedTransformer& t, torch::Tensor features, torch::Tensor padding, const DecodingLeverShape& shape,
                const Undone& undone) {
    const model::TransformerConfig& config = t->config();
    const int64_t batch = features.size(0), codebook = config.codebookSize;
    if (undone.paddedText && features.size(1) < kPaddedTextTokens) {
        const int64_t extra = kPaddedTextTokens - features.size(1);
        features = torch::constant_pad_nd(features, {0, 0, 0, extra});
        padding = torch::constant_pad_nd(padding, {0, extra}, 1);
    }
    const int64_t latent = undone.paddedSlots ? config.layout.maxLatent : shape.latentLength;
    const torch::Tensor valid = model::validSlotMask(config.layout, torch::full({batch}, latent, torch::kInt64));
    const torch::Tensor tokens = torch::full({batch, config.layout.totalSlots()}, config.maskId(), torch::kInt64)
                                     .masked_fill_(valid.logical_not(), config.padId());
    const int64_t topK = topKCodes(shape.topKRatio, codebook);
    // The guided context is [unconditional B rows; conditional B rows] (MaskedTransformer::encodeGuidedText).
    const auto encode = [&] { return t->encodeGuidedText(features, padding); };

    const auto start = std::chrono::steady_clock::now();
    model::TextContext text = encode();
    for (int step = 0; step < shape.steps; ++step) {
        if (undone.textEveryStep && step > 0) text = encode();
        torch::Tensor logits;
        if (undone.separateBranches) {
            const torch::Tensor unconditional = t->logits(tokens, text.slice(0, batch));
            logits = torch::lerp(unconditional, t->logits(tokens, text.slice(batch, batch)), shape.guidanceScale);
        } else {
            logits = t->guidedLogits(tokens, text, shape.guidanceScale);
        }
        const torch::Tensor top = undone.fullSort ? std::get<0>(logits.sort(-1, true)).narrow(-1, 0, topK)
                                                  : std::get<0>(logits.topk(topK, -1));
        (void)top.sum().item<float>();   // the step's result is used: nothing is left pending
    }
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// Every saving kept but `lever` (null: all kept).
Undone only(bool Undone::*lever) {
    Undone undone;
    if (lever) undone.*lever = true;
    return undone;
}

double timed(model::MaskedTransformer& t, const torch::Tensor& features, const torch::Tensor& padding,
             const DecodingLeverShape& shape, const Undone& undone) {
    if (undone.gradMode) {
        torch::NoGradGuard noGrad;
        return runSteps(t, features, padding, shape, undone);
    }
    torch::InferenceMode inference;
    return runSteps(t, features, padding, shape, undone);
}

}  // namespace

DecodingLeverTimes timeDecodingLevers(model::MaskedTransformer& transformer, const torch::Tensor& textFeatures,
                                      const torch::Tensor& textPadding, const DecodingLeverShape& shape) {
    const model::TransformerConfig& config = transformer->config();
    if (shape.latentLength < 1 || shape.latentLength > config.layout.maxLatent)
        throw Error("decoding levers: latent length " + std::to_string(shape.latentLength) + " outside [1, " +
                    std::to_string(config.layout.maxLatent) + "]");
    if (shape.guidanceScale == 1.0) throw Error("decoding levers: guidance scale 1 has no unconditional branch to time");
    if (shape.steps < 1 || shape.repeats < 1) throw Error("decoding levers: steps and repeats must be >= 1");
    model::EvalModeScope evalMode(*transformer);
    const Undone variants[] = {only(nullptr),
                               only(&Undone::textEveryStep),
                               only(&Undone::paddedSlots),
                               only(&Undone::separateBranches),
                               only(&Undone::fullSort),
                               only(&Undone::paddedText),
                               only(&Undone::gradMode),
                               {true, true, true, true, true, true}};
    DecodingLeverTimes times;
    double* const results[] = {&times.ours,     &times.textEveryStep, &times.paddedSlots, &times.separateBranches,
                               &times.fullSort, &times.paddedText,    &times.gradMode,    &times.allUndone};
    for (double* r : results) *r = std::numeric_limits<double>::infinity();
    timed(transformer, textFeatures, textPadding, shape, variants[0]);   // warm-up: first-touch allocations
    // Round-robin over the variants, so that a change in the machine's load reaches all of them.
    for (int r = 0; r < shape.repeats; ++r)
        for (size_t v = 0; v < std::size(variants); ++v)
            *results[v] = std::min(*results[v], timed(transformer, textFeatures, textPadding, shape, variants[v]));
    return times;
}

}  // namespace momask::generate
