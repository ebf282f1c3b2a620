#include "engine/model/T5Encoder.h"

#include <limits>

namespace momask::model {

T5EncoderImpl::T5EncoderImpl(const T5Config& config) : config_(config) {
    embed_tokens = register_module("embed_tokens", torch::nn::Embedding(config.vocabSize, config.dModel));
    {
        torch::NoGradGuard noGrad;
        embed_tokens->weight.normal_(0.0, 1.0);
    }
    block = register_module("block", torch::nn::ModuleList());
    for (int i = 0; i < config.numLayers; ++i) {
        blocks_.emplace_back(config, /*hasRelativeAttentionBias=*/i == 0);
        block->push_back(blocks_.back());
    }
    final_layer_norm = register_module("final_layer_norm", T5LayerNorm(config.dModel, config.layerNormEpsilon));
}

torch::Tensor T5EncoderImpl::forward(const torch::Tensor& ids, const torch::Tensor& attentionMask) {
    const double dropout = config_.dropoutRate;
    torch::Tensor hidden = torch::dropout(embed_tokens->forward(ids), dropout, is_training());
    const torch::Tensor positionBias = blocks_.front()->attention->SelfAttention->positionBias(ids.size(1));
    const torch::Tensor padBias = torch::zeros(attentionMask.sizes(), hidden.options())
                                      .masked_fill(attentionMask.logical_not(), std::numeric_limits<float>::lowest());
    const torch::Tensor bias = positionBias + padBias.unsqueeze(1).unsqueeze(2);   // [B, H, L, L]
    for (T5Block& b : blocks_) hidden = b->forward(hidden, bias);
    return torch::dropout(final_layer_norm->forward(hidden), dropout, is_training());
}

}  // namespace momask::model
