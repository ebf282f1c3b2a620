#include "engine/model/SlotMask.h"

#include <string>

#include "engine/util/Error.h"

namespace momask::model {

torch::Tensor validSlotMask(const TokenLayout& layout, const torch::Tensor& latentLengths) {
    if (latentLengths.dim() != 1) throw Error("latent lengths must be a [B] tensor");
    const torch::Tensor n = latentLengths.to(torch::kCPU, torch::kInt64);
    if (n.numel() > 0 && (n.min().item<int64_t>() < 0 || n.max().item<int64_t>() > layout.maxLatent)) {
        throw Error("latent length out of range [0, " + std::to_string(layout.maxLatent) + "]: got " +
                    std::to_string(n.min().item<int64_t>()) + ".." + std::to_string(n.max().item<int64_t>()));
    }
    std::vector<torch::Tensor> blocks;
    for (int i = 0; i < layout.scaleCount(); ++i) {
        const torch::Tensor slot = torch::arange(layout.slots(i), torch::kInt64).unsqueeze(0);
        blocks.push_back(slot < torch::div(n, layout.scales[static_cast<size_t>(i)], "floor").unsqueeze(1));
    }
    return torch::cat(blocks, 1).to(latentLengths.device());
}

torch::Tensor slotScaleIndex(const TokenLayout& layout) {
    std::vector<torch::Tensor> blocks;
    for (int i = 0; i < layout.scaleCount(); ++i) blocks.push_back(torch::full({layout.slots(i)}, i, torch::kInt64));
    return torch::cat(blocks);
}

std::vector<torch::Tensor> splitByScale(const TokenLayout& layout, const torch::Tensor& slots) {
    std::vector<torch::Tensor> views;
    for (int i = 0; i < layout.scaleCount(); ++i)
        views.push_back(slots.narrow(1, layout.firstSlot(i), layout.slots(i)));
    return views;
}

}  // namespace momask::model
