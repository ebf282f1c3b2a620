#pragma once
// T5 v1.1 gated-GELU feed-forward (HF T5DenseGatedActDense, registered as "DenseReluDense"):
// wo(dropout(gelu_new(wi_0 x) * wi_1 x)); no biases. gelu_new is the tanh approximation.
// Parameters: wi_0, wi_1 [d_ff, D], wo [D, d_ff].
#include <torch/torch.h>

#include "engine/model/T5Config.h"

namespace momask::model {

class T5FeedForwardImpl : public torch::nn::Module {
public:
    explicit T5FeedForwardImpl(const T5Config& config);
    // x [B, L, D] -> [B, L, D]
    torch::Tensor forward(const torch::Tensor& x);

    torch::nn::Linear wi_0{nullptr}, wi_1{nullptr}, wo{nullptr};

private:
    double dropout_;
};
TORCH_MODULE(T5FeedForward);

}  // namespace momask::model
