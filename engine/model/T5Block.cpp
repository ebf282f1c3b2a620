#include "engine/model/T5Block.h"

namespace momask::model {

T5LayerSelfAttentionImpl::T5LayerSelfAttentionImpl(const T5Config& config, bool hasRelativeAttentionBias)
    : dropout_(config.dropoutRate) {
    SelfAttention = register_module("SelfAttention", T5Attention(config, hasRelativeAttentionBias));
    layer_norm = register_module("layer_norm", T5LayerNorm(config.dModel, config.layerNormEpsilon));
}

torch::Tensor T5LayerSelfAttentionImpl::forward(const torch::Tensor& x, const torch::Tensor& bias) {
    return x + torch::dropout(SelfAttention->forward(layer_norm->forward(x), bias), dropout_, is_training());
}

T5LayerFFImpl::T5LayerFFImpl(const T5Config& config) : dropout_(config.dropoutRate) {
    DenseReluDense = register_module("DenseReluDense", T5FeedForward(config));
    layer_norm = register_module("layer_norm", T5LayerNorm(config.dModel, config.layerNormEpsilon));
}

torch::Tensor T5LayerFFImpl::forward(const torch::Tensor& x) {
    return x + torch::dropout(DenseReluDense->forward(layer_norm->forward(x)), dropout_, is_training());
}

T5BlockImpl::T5BlockImpl(const T5Config& config, bool hasRelativeAttentionBias) {
    attention = T5LayerSelfAttention(config, hasRelativeAttentionBias);
    feedForward = T5LayerFF(config);
    register_module("layer", torch::nn::ModuleList(attention, feedForward));
}

torch::Tensor T5BlockImpl::forward(const torch::Tensor& x, const torch::Tensor& bias) {
    return feedForward->forward(attention->forward(x, bias));
}

}  // namespace momask::model
