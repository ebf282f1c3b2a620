#include "engine/model/TokenCorruption.h"

#include <vector>

#include "engine/model/MaskingSchedule.h"
#include "engine/model/SlotMask.h"
#include "engine/util/Error.h"

namespace momask::model {

namespace {

// U(0,1) of the given shape from `generator` (on the CPU), moved to `device`.
torch::Tensor uniform(torch::IntArrayRef shape, torch::Generator& generator, const torch::Device& device) {
    return torch::rand(shape, generator, torch::kFloat32).to(device);
}

// The by-scale mask set of every sample (TokenCorruption.h), [B, S] bool within `valid`.
torch::Tensor scaleMaskSet(const torch::Tensor& valid, const torch::Tensor& slotScale, torch::Generator& generator) {
    const int64_t batch = valid.size(0), slots = valid.size(1);
    const torch::Device device = valid.device();
    const int64_t scales = slotScale.max().item<int64_t>() + 1;
    const torch::Tensor scaleOf = slotScale.to(device).view({1, slots});
    const torch::Tensor chosen = torch::randint(0, scales, {batch, 1}, generator, torch::kInt64).to(device);
    const torch::Tensor own = valid.logical_and(scaleOf == chosen);
    const torch::Tensor k = maskCounts(uniform({batch}, generator, device), own.sum(1));
    const torch::Tensor noise = torch::where(own, uniform({batch, slots}, generator, device), torch::full({}, 2.0f, device));
    const torch::Tensor rank = noise.argsort(int64_t{1}).argsort(int64_t{1});
    return own.logical_and(rank < k.unsqueeze(1)).logical_or(valid.logical_and(scaleOf > chosen));
}

// The span mask set of every sample (TokenCorruption.h), [B, S] bool within `valid`.
torch::Tensor spanMaskSet(const torch::Tensor& valid, const TokenLayout& layout, torch::Generator& generator) {
    const int64_t batch = valid.size(0), slots = valid.size(1);
    const torch::Device device = valid.device();
    std::vector<float> first(static_cast<size_t>(slots)), end(static_cast<size_t>(slots));
    for (int slot = 0; slot < slots; ++slot) {
        const int i = layout.scaleOf(slot), f = layout.scales[static_cast<size_t>(i)];
        first[static_cast<size_t>(slot)] = static_cast<float>(f * (slot - layout.firstSlot(i)));
        end[static_cast<size_t>(slot)] = first[static_cast<size_t>(slot)] + static_cast<float>(f);
    }
    const torch::Tensor slotFirst = torch::tensor(first).to(device).view({1, slots});
    const torch::Tensor slotEnd = torch::tensor(end).to(device).view({1, slots});
    const int finest = layout.scaleCount() - 1;
    const torch::Tensor n = valid.narrow(1, layout.firstSlot(finest), layout.slots(finest)).sum(1);   // factor 1
    const torch::Tensor width = maskCounts(uniform({batch}, generator, device), n);
    const torch::Tensor start = torch::floor(uniform({batch}, generator, device) * (n - width + 1).to(torch::kFloat32));
    const torch::Tensor stop = start + width.to(torch::kFloat32);
    return valid.logical_and(slotFirst < stop.unsqueeze(1)).logical_and(slotEnd > start.unsqueeze(1));
}

}  // namespace

CorruptedTokens corruptTokens(const torch::Tensor& tokens, const torch::Tensor& valid, int64_t codebookSize,
                              const CorruptionConfig& config, torch::Generator& generator,
                              const TokenLayout* layout) {
    if ((config.scaleMaskProb > 0.0 || config.spanMaskProb > 0.0) &&
        (layout == nullptr || layout->totalSlots() != tokens.size(1)))
        throw Error("corruptTokens: scale and span masking need the layout of the " + std::to_string(tokens.size(1)) + " slots");
    const int64_t batch = tokens.size(0);
    const int64_t slots = tokens.size(1);
    const torch::Device device = tokens.device();

    // Mask set: k random slots per sample (a random permutation = ranks of uniform noise), within valid.
    const torch::Tensor tau = uniform({batch}, generator, device);
    const torch::Tensor k =
        maskCounts(tau, torch::full({batch}, slots, torch::TensorOptions(torch::kInt64).device(device)));
    const torch::Tensor rank = uniform({batch, slots}, generator, device).argsort(int64_t{1}).argsort(int64_t{1});
    torch::Tensor maskSet = (rank < k.unsqueeze(1)).logical_and(valid);

    const torch::Tensor randomCodes =
        torch::randint(0, codebookSize, {batch, slots}, generator, torch::kInt64).to(device);
    const torch::Tensor pickRandom = uniform({batch, slots}, generator, device) < config.randomCodeProb;
    const torch::Tensor pickMask = uniform({batch, slots}, generator, device) < config.maskProb;
    const torch::Tensor perturb = uniform({batch, slots}, generator, device) < config.perturbProb;
    const torch::Tensor dropCondition = uniform({batch}, generator, device) < config.conditionDropProb;
    if (config.scaleMaskProb > 0.0) {
        const torch::Tensor byScale = uniform({batch}, generator, device) < config.scaleMaskProb;
        maskSet = torch::where(byScale.unsqueeze(1), scaleMaskSet(valid, slotScaleIndex(*layout), generator), maskSet);
    }
    if (config.spanMaskProb > 0.0) {
        const torch::Tensor bySpan = uniform({batch}, generator, device) < config.spanMaskProb;
        maskSet = torch::where(bySpan.unsqueeze(1), spanMaskSet(valid, *layout, generator), maskSet);
    }

    torch::Tensor inputs = tokens.clone();
    const torch::Tensor onMaskRandom = maskSet.logical_and(pickRandom);
    const torch::Tensor onMaskMasked = maskSet.logical_and(pickRandom.logical_not()).logical_and(pickMask);
    const torch::Tensor outsidePerturbed = valid.logical_and(maskSet.logical_not()).logical_and(perturb);
    inputs = torch::where(onMaskRandom.logical_or(outsidePerturbed), randomCodes, inputs);
    inputs.masked_fill_(onMaskMasked, codebookSize);
    return {inputs, maskSet, dropCondition};
}

}  // namespace momask::model
