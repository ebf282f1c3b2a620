#pragma once
// One row of the benchmark table: where the motions for a batch of test samples come from.
// Implementations: RealSource (the test crops themselves), RetrievalSource (nearest training
// caption's motion), ReconstructionSource (a motion tokenizer's encode + decode of the crops) and
// GeneratedSource (a MoMask++ model generating from the captions at the crops' lengths).
#include <string>
#include <vector>

#include "engine/benchmark/EvaluatorSpace.h"

namespace momask::benchmark {

// A batch of test samples: the real crops (in the evaluator's space) and their captions.
struct TestBatch {
    MotionSet real;
    std::vector<std::string> captions;   // [B]
};

class MotionSource {
public:
    virtual ~MotionSource() = default;
    virtual std::string name() const = 0;
    // "real", "retrieval", "reconstruction", "generated" (the table's grouping).
    virtual std::string kind() const = 0;
    // The row's motions for `batch`, one per sample, in the evaluator's space. `seed` varies per
    // batch and repeat; the same seed gives the same motions.
    virtual MotionSet motionsFor(const TestBatch& batch, uint64_t seed) = 0;
    // Sources that can give several different motions for one text (for multimodality):
    // `perText` motions for each caption, caption-major, at the given lengths.
    virtual bool sampling() const { return false; }
    virtual MotionSet variationsFor(const std::vector<std::string>& captions, const std::vector<int>& frames, int perText,
                                    uint64_t seed);
};

}  // namespace momask::benchmark
