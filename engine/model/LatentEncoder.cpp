#include "engine/model/LatentEncoder.h"

#include <string>

#include "engine/util/Error.h"

namespace momask::model {

namespace {

constexpr double kMaxLogVariance = 10.0;

}  // namespace

LatentEncoderImpl::LatentEncoderImpl(int64_t dim, int64_t layerCount, int64_t heads, int64_t feedForward, double dropout,
                                     int64_t maxTokens)
    : dropout_(dropout) {
    distribution_tokens = register_parameter("distribution_tokens", torch::randn({2, dim}));
    position_encoding = register_buffer("position_encoding", sinusoidalTable(maxTokens + 2, dim));
    layers = register_module("layers", torch::nn::ModuleList());
    for (int64_t i = 0; i < layerCount; ++i) {
        layers_.emplace_back(dim, heads, feedForward, dropout);
        layers->push_back(layers_.back());
    }
    head = register_module("head", torch::nn::Linear(dim, dim));
}

LatentDistribution LatentEncoderImpl::forward(const torch::Tensor& tokens, const torch::Tensor& padding) {
    const int64_t batch = tokens.size(0), length = tokens.size(1) + 2;
    if (length > position_encoding.size(0))
        throw Error("latent encoder: " + std::to_string(tokens.size(1)) + " tokens exceed its " +
                    std::to_string(position_encoding.size(0) - 2) + " positions");
    torch::Tensor x = torch::cat({distribution_tokens.unsqueeze(0).expand({batch, 2, tokens.size(2)}), tokens}, 1);
    x = torch::dropout(x + position_encoding.narrow(0, 0, length), dropout_, is_training());
    const torch::Tensor keyBias =
        keyPaddingBias(torch::cat({torch::zeros({batch, 2}, padding.options()), padding}, 1));
    for (EncoderLayer& layer : layers_) x = layer->forward(x, keyBias);
    const torch::Tensor distribution = head(x.narrow(1, 0, 2));
    return {x.select(1, 0), distribution.select(1, 0), distribution.select(1, 1).clamp(-kMaxLogVariance, kMaxLogVariance)};
}

}  // namespace momask::model
