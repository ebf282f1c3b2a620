#include "engine/benchmark/ReconstructionSource.h"

#include "engine/util/Error.h"

namespace momask::benchmark {

ReconstructionSource::ReconstructionSource(std::string name, std::shared_ptr<model::MotionModel> model,
                                           const EvaluatorSpace& space)
    : name_(std::move(name)), model_(std::move(model)), space_(space) {}

MotionSet ReconstructionSource::motionsFor(const TestBatch& batch, uint64_t) {
    torch::NoGradGuard noGrad;
    const int unit = model_->frameUnit();
    if ((batch.real.lengths % unit).any().item<bool>())
        throw Error(name_ + ": crop lengths must be multiples of the tokenizer's " + std::to_string(unit) + " frames");
    model::MotionTokenizer& tokenizer = model_->tokenizer();
    const torch::Tensor features = space_.toStats(batch.real.features, model_->stats()).to(model_->device());
    const torch::Tensor lengths = batch.real.lengths.to(model_->device());
    const torch::Tensor decoded = tokenizer->decode(tokenizer->encode(features, lengths), lengths).to(torch::kCPU);
    const torch::Tensor valid =
        (torch::arange(decoded.size(1)).unsqueeze(0) < batch.real.lengths.unsqueeze(1)).unsqueeze(2).to(torch::kFloat32);
    return {space_.fromStats(decoded, model_->stats()) * valid, batch.real.lengths};
}

}  // namespace momask::benchmark
