#pragma once
// A generated row: a MoMask++ model generating one motion per test caption at the crop's length
// (spec §3.1: evaluation uses the ground-truth length), without the root refiner (spec §4.4: the
// refiner is an export-path tool, never used in quantitative evaluation). Samples of one length are
// decoded in one batch. Generated motions are re-encoded by the evaluator's feature codec.
#include <memory>

#include "engine/benchmark/MotionSource.h"
#include "engine/generate/Generator.h"

namespace momask::benchmark {

class GeneratedSource : public MotionSource {
public:
    GeneratedSource(std::string name, std::shared_ptr<model::MotionModel> model, generate::DecodeOptions decoding,
                    const EvaluatorSpace& space);

    std::string name() const override { return name_; }
    std::string kind() const override { return "generated"; }
    MotionSet motionsFor(const TestBatch& batch, uint64_t seed) override;
    bool sampling() const override { return true; }
    MotionSet variationsFor(const std::vector<std::string>& captions, const std::vector<int>& frames, int perText,
                            uint64_t seed) override;

private:
    // perText motions for each caption at its length (caption-major), as evaluator rows.
    std::vector<torch::Tensor> generateRows(const std::vector<std::string>& captions, const std::vector<int>& frames,
                                            int perText, uint64_t seed);

    std::string name_;
    std::shared_ptr<model::MotionModel> model_;
    generate::Generator generator_;
    generate::DecodeOptions decoding_;
    const EvaluatorSpace& space_;
};

}  // namespace momask::benchmark
