#pragma once
// The tokenizer's decoder (spec §2.3): latent vectors -> normalised features, 2^downSampling times
// longer. Conv3(codeDim->W)+ReLU, then per stage [Resnet1D -> nearest x2 -> Conv3 -> AttnBlock],
// then Conv3(W->W)+ReLU+Conv3(W->D). Attention lengths double with every stage.
#include <torch/torch.h>

#include "engine/model/ConvBlocks.h"
#include "engine/model/TokenizerConfig.h"

namespace momask::model {

class MotionTokenizerDecoderImpl : public torch::nn::Module {
public:
    explicit MotionTokenizerDecoderImpl(const TokenizerConfig& config);
    // latents [B, codeDim, N], latentLengths [B] int64 (>= 1) -> features [B, D, N * 2^downSampling].
    torch::Tensor forward(const torch::Tensor& latents, const torch::Tensor& latentLengths);

private:
    torch::nn::Conv1d inproj{nullptr}, hidden{nullptr}, outproj{nullptr};
    torch::nn::ModuleList resnets, upconvs, attention;
};
TORCH_MODULE(MotionTokenizerDecoder);

}  // namespace momask::model
