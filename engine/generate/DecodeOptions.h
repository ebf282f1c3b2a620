#pragma once
// The knobs of masked decoding (spec §4) and how a decode ended. Plain values, no torch: the app's
// panels and job queue use them without including libtorch.
#include <cstdint>

namespace momask::generate {

struct DecodeOptions {
    int steps = 16;              // L (released SnapMoGen eval cfg 16; paper 10)
    double guidanceScale = 4.0;  // s (released eval cfg 4; paper 5); 1 = conditional only
    double temperature = 1.0;    // > 0, divides the filtered logits before the Gumbel noise
    double topKRatio = 0.9;      // in [0, 1): keep the top ceil((1 - ratio) K) logits per slot
    double choiceTemperature = 0.0;  // >= 0: Gumbel noise on the re-masking ranking (MaskGIT); 0 = greedy
    bool coarseToFine = false;   // decode one scale after another, coarse first, `steps` steps each, the
                                 // finer scales masked meanwhile (MaskedDecoder.h); false: all at once
    bool timeOrder = false;      // fix the earliest slots first (TokenLayout::slotTime, coarse first on ties)
                                 // instead of the most confident: semi-autoregressive in time
    int scales = 0;              // > 0: decode only the coarsest `scales` token scales; the finer slots stay
                                 // MASK throughout and add nothing to the motion (the tokenizer's decoding
                                 // of a prefix of its scales). 0: every scale (the reference)
    uint64_t seed = 100039;      // released eval seed

    void validate() const;  // throws momask::Error naming the option
};

// Codes the top-k filter keeps per slot: ceil((1 - topKRatio) K), at least 1 and at most K.
int64_t topKCodes(double topKRatio, int64_t codebookSize);

enum class DecodeStatus { Completed, Cancelled };

}  // namespace momask::generate
