#include "engine/model/T5FeedForward.h"

#include <cmath>

namespace momask::model {

T5FeedForwardImpl::T5FeedForwardImpl(const T5Config& config) : dropout_(config.dropoutRate) {
    const auto linear = [](int64_t in, int64_t out) { return torch::nn::Linear(torch::nn::LinearOptions(in, out).bias(false)); };
    wi_0 = register_module("wi_0", linear(config.dModel, config.dFf));
    wi_1 = register_module("wi_1", linear(config.dModel, config.dFf));
    wo = register_module("wo", linear(config.dFf, config.dModel));
    // HF T5 initialisation (factor 1).
    torch::NoGradGuard noGrad;
    wi_0->weight.normal_(0.0, 1.0 / std::sqrt(static_cast<double>(config.dModel)));
    wi_1->weight.normal_(0.0, 1.0 / std::sqrt(static_cast<double>(config.dModel)));
    wo->weight.normal_(0.0, 1.0 / std::sqrt(static_cast<double>(config.dFf)));
}

torch::Tensor T5FeedForwardImpl::forward(const torch::Tensor& x) {
    const torch::Tensor gated = torch::gelu(wi_0->forward(x), "tanh") * wi_1->forward(x);
    return wo->forward(torch::dropout(gated, dropout_, is_training()));
}

}  // namespace momask::model
