#pragma once
// An immutable snapshot of masked decoding after one step, for progress displays (the paper's
// Fig. 5: how much of each scale is already decided). Plain data, no torch, safe to hand to another
// thread (it is passed as shared_ptr<const GenerationProgress>).
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

namespace momask::generate {

struct PromptProgress {
    // Per scale (coarse first): fixed tokens / valid tokens of that scale, in [0, 1]; 1 for a scale
    // without valid tokens. A token is fixed once decoding will never revisit it (inpainting keeps count).
    std::vector<double> scaleFraction;
    // Per scale: the code of every valid slot of that scale, -1 while it is not fixed yet.
    std::vector<std::vector<int32_t>> scaleTokens;
};

struct GenerationProgress {
    int step = 0;                         // 0-based index of the step just finished
    int steps = 0;                        // total decoding steps L
    std::vector<PromptProgress> prompts;  // one per prompt of the batch

    // Fixed / valid tokens of one prompt over all scales, in [0, 1].
    double promptFraction(size_t prompt) const;
};

// Called on the generating thread after every decoding step.
using ProgressCallback = std::function<void(std::shared_ptr<const GenerationProgress>)>;

}  // namespace momask::generate
