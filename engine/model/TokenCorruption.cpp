#include "engine/model/TokenCorruption.h"

#include "engine/model/MaskingSchedule.h"

namespace momask::model {

namespace {

// U(0,1) of the given shape from `generator` (on the CPU), moved to `device`.
torch::Tensor uniform(torch::IntArrayRef shape, torch::Generator& generator, const torch::Device& device) {
    return torch::rand(shape, generator, torch::kFloat32).to(device);
}

}  // namespace

CorruptedTokens corruptTokens(const torch::Tensor& tokens, const torch::Tensor& valid, int64_t codebookSize,
                              const CorruptionConfig& config, torch::Generator& generator) {
    const int64_t batch = tokens.size(0);
    const int64_t slots = tokens.size(1);
    const torch::Device device = tokens.device();

    // Mask set: k random slots per sample (a random permutation = ranks of uniform noise), within valid.
    const torch::Tensor tau = uniform({batch}, generator, device);
    const torch::Tensor k =
        maskCounts(tau, torch::full({batch}, slots, torch::TensorOptions(torch::kInt64).device(device)));
    const torch::Tensor rank = uniform({batch, slots}, generator, device).argsort(int64_t{1}).argsort(int64_t{1});
    const torch::Tensor maskSet = (rank < k.unsqueeze(1)).logical_and(valid);

    const torch::Tensor randomCodes =
        torch::randint(0, codebookSize, {batch, slots}, generator, torch::kInt64).to(device);
    const torch::Tensor pickRandom = uniform({batch, slots}, generator, device) < config.randomCodeProb;
    const torch::Tensor pickMask = uniform({batch, slots}, generator, device) < config.maskProb;
    const torch::Tensor perturb = uniform({batch, slots}, generator, device) < config.perturbProb;

    torch::Tensor inputs = tokens.clone();
    const torch::Tensor onMaskRandom = maskSet.logical_and(pickRandom);
    const torch::Tensor onMaskMasked = maskSet.logical_and(pickRandom.logical_not()).logical_and(pickMask);
    const torch::Tensor outsidePerturbed = valid.logical_and(maskSet.logical_not()).logical_and(perturb);
    inputs = torch::where(onMaskRandom.logical_or(outsidePerturbed), randomCodes, inputs);
    inputs.masked_fill_(onMaskMasked, codebookSize);

    const torch::Tensor dropCondition = uniform({batch}, generator, device) < config.conditionDropProb;
    return {inputs, maskSet, dropCondition};
}

}  // namespace momask::model
