#include "engine/benchmark/ReconstructionSource.h"

#include "engine/model/ConvBlocks.h"
#include "engine/util/Error.h"

namespace momask::benchmark {

ReconstructionSource::ReconstructionSource(std::string name, model::MotionTokenizer tokenizer, features::FeatureStats stats,
                                           const EvaluatorSpace& space)
    : name_(std::move(name)), tokenizer_(std::move(tokenizer)), stats_(std::move(stats)), space_(space) {
    tokenizer_->eval();
}

MotionSet ReconstructionSource::motionsFor(const TestBatch& batch, uint64_t) {
    torch::NoGradGuard noGrad;
    const int unit = tokenizer_->config().frameMultiple();
    if ((batch.real.lengths % unit).any().item<bool>())
        throw Error(name_ + ": crop lengths must be multiples of the tokenizer's " + std::to_string(unit) + " frames");
    const torch::Tensor features = space_.toStats(batch.real.features, stats_);
    const torch::Tensor& lengths = batch.real.lengths;
    const torch::Tensor decoded = tokenizer_->decode(tokenizer_->encode(features, lengths), lengths);
    return {space_.fromStats(decoded, stats_) * model::validFrameMask(lengths, decoded.size(1), torch::kFloat32), lengths};
}

}  // namespace momask::benchmark
