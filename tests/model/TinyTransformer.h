#pragma once
// Tiny masked-transformer configurations and random text features for fast model tests.
#include <torch/torch.h>

#include "engine/model/TransformerConfig.h"

namespace momask::test {

// K 16 codes, scales {2, 1} over 8 latent slots (4 + 8 = 12 slots), d 32, 2 layers, 4 heads, text dim 12.
inline model::TransformerConfig tinyTransformerConfig(model::FuseMode mode = model::FuseMode::CrossAttention) {
    model::TransformerConfig config;
    config.codebookSize = 16;
    config.layout = {{2, 1}, 8};
    config.textDim = 12;
    config.tokenEmbeddingDim = 24;
    config.modelDim = 32;
    config.layers = 2;
    config.heads = 4;
    config.feedForwardDim = 64;
    config.dropout = 0.0;
    config.maxPositions = 32;
    config.fuseMode = mode;
    return config;
}

// Random text features [B, L, Dt] and a padding mask [B, L] where sample b has `lengths[b]` real tokens.
struct RandomText {
    torch::Tensor features;
    torch::Tensor padding;
};

inline RandomText randomText(const std::vector<int64_t>& lengths, int64_t maxLength, int64_t dim, uint64_t seed) {
    torch::Generator generator = at::detail::createCPUGenerator(seed);
    const auto batch = static_cast<int64_t>(lengths.size());
    RandomText text{torch::randn({batch, maxLength, dim}, generator, torch::kFloat32),
                    torch::arange(maxLength).unsqueeze(0) >= torch::tensor(lengths).unsqueeze(1)};
    return text;
}

}  // namespace momask::test
