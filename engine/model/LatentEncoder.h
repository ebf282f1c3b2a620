#pragma once
// TMR's distribution encoder (spec §5.1, "E"): a sequence of embedded tokens -> a Gaussian latent.
//   two learned tokens (N(0, 1) init) are prepended at positions 0 and 1; sinusoidal position
//   encoding over all positions; dropout; `layers` post-norm encoder layers (GELU);
//   h0 = out[:, 0]                                   (raw, for FID, diversity, multimodality)
//   [mean; logVariance] = Linear(d -> d)(out[:, :2])  rows 0 and 1, logVariance clamped to [-10, 10].
// The two prepended tokens are never padded.
// Shapes: B batch, S tokens, d width.
#include <cstdint>
#include <vector>

#include <torch/torch.h>

#include "engine/model/TransformerLayers.h"

namespace momask::model {

struct LatentDistribution {
    torch::Tensor h0;            // [B, d]
    torch::Tensor mean;          // [B, d]
    torch::Tensor logVariance;   // [B, d], in [-10, 10]
};

class LatentEncoderImpl : public torch::nn::Module {
public:
    // maxTokens: the longest input sequence (S), without the two prepended tokens.
    LatentEncoderImpl(int64_t dim, int64_t layers, int64_t heads, int64_t feedForward, double dropout, int64_t maxTokens);

    // tokens [B, S, d], padding [B, S] bool (true = pad) -> the latent distribution.
    LatentDistribution forward(const torch::Tensor& tokens, const torch::Tensor& padding);

    torch::Tensor distribution_tokens;   // [2, d]
    torch::Tensor position_encoding;     // [maxTokens + 2, d] buffer
    torch::nn::ModuleList layers{nullptr};   // "layers.{i}"
    torch::nn::Linear head{nullptr};     // d -> d, applied to the two distribution tokens

private:
    std::vector<EncoderLayer> layers_;
    double dropout_;
};
TORCH_MODULE(LatentEncoder);

}  // namespace momask::model
