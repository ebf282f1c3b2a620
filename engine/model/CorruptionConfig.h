#pragma once
// The probabilities of the masked transformer's training-time corruption (TokenCorruption.h), apart
// from it so that TransformerConfig.h, and the configs and tests that read it, need no libtorch.

namespace momask::model {

struct CorruptionConfig {
    double randomCodeProb = 0.1;     // on M: uniform random code (spec 0.1)
    double maskProb = 0.88;          // on M, of the rest: MASK (spec 0.88 -> 79.2 % of M overall)
    double perturbProb = 0.1;        // valid slots outside M: random code, no loss (cfg pert_prob 0.1)
    double conditionDropProb = 0.1;  // per sample: zero the text features (cfg cond_drop_prob 0.1)
    double scaleMaskProb = 0.0;      // per sample: mask by scale instead (TokenCorruption.h); not in the
                                     // reference code, 0 there
    double spanMaskProb = 0.0;       // per sample: mask one span of time in every scale instead
                                     // (TokenCorruption.h); not in the reference code, 0 there
};

}  // namespace momask::model
