#pragma once
// A tokenizer reconstruction row: the test crops encoded and decoded by a model's motion tokenizer
// (all scales), i.e. the best any generator on that tokenizer could do. Crops are converted to the
// model's own normalisation (`stats`) and back; their lengths must be multiples of the tokenizer's
// frame unit. Runs on the tokenizer's CPU.
#include "engine/benchmark/MotionSource.h"
#include "engine/features/FeatureStats.h"
#include "engine/model/MotionTokenizer.h"

namespace momask::benchmark {

class ReconstructionSource : public MotionSource {
public:
    ReconstructionSource(std::string name, model::MotionTokenizer tokenizer, features::FeatureStats stats,
                         const EvaluatorSpace& space);

    std::string name() const override { return name_; }
    std::string kind() const override { return "reconstruction"; }
    MotionSet motionsFor(const TestBatch& batch, uint64_t seed) override;

private:
    std::string name_;
    model::MotionTokenizer tokenizer_;
    features::FeatureStats stats_;
    const EvaluatorSpace& space_;
};

}  // namespace momask::benchmark
