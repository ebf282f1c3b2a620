#pragma once
// The tokenizer's encoder (spec §2.2): normalised features -> latent vectors, 2^downSampling times
// shorter. Conv3(D->W)+ReLU, then per stage [Conv4 stride 2 -> Resnet1D -> AttnBlock], then
// Conv3(W->codeDim). Attention lengths halve with every stage (floor).
#include <torch/torch.h>

#include "engine/model/ConvBlocks.h"
#include "engine/model/TokenizerConfig.h"

namespace momask::model {

class MotionTokenizerEncoderImpl : public torch::nn::Module {
public:
    explicit MotionTokenizerEncoderImpl(const TokenizerConfig& config);
    // features [B, D, T] channels-first, frameLengths [B] int64 (>= 2^downSampling) ->
    // latents [B, codeDim, T / 2^downSampling]. T must be divisible by 2^downSampling.
    torch::Tensor forward(const torch::Tensor& features, const torch::Tensor& frameLengths);

private:
    torch::nn::Conv1d embed{nullptr}, outproj{nullptr};
    torch::nn::ModuleList down, resnets, attention;
};
TORCH_MODULE(MotionTokenizerEncoder);

}  // namespace momask::model
