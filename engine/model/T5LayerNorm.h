#pragma once
// T5's layer norm (HF T5LayerNorm, an RMSNorm): y = x / sqrt(mean(x², last dim) + eps) * weight.
// No mean subtraction and no bias. Parameter: weight [D] (initialised to 1).
#include <torch/torch.h>

namespace momask::model {

class T5LayerNormImpl : public torch::nn::Module {
public:
    T5LayerNormImpl(int64_t dim, double eps);
    // x [..., D] -> [..., D]
    torch::Tensor forward(const torch::Tensor& x);

    torch::Tensor weight;

private:
    double eps_;
};
TORCH_MODULE(T5LayerNorm);

}  // namespace momask::model
