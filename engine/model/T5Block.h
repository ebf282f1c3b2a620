#pragma once
// One T5 encoder block, laid out as HF's T5Block so that parameter names match a checkpoint:
//   layer.0 (T5LayerSelfAttention): x + dropout(SelfAttention(layer_norm(x), bias))
//   layer.1 (T5LayerFF):            x + dropout(DenseReluDense(layer_norm(x)))
// Shapes: x [B, L, D]; bias [B or 1, H, L, L] (position bias + key padding mask).
#include <torch/torch.h>

#include "engine/model/T5Attention.h"
#include "engine/model/T5Config.h"
#include "engine/model/T5FeedForward.h"
#include "engine/model/T5LayerNorm.h"

namespace momask::model {

class T5LayerSelfAttentionImpl : public torch::nn::Module {
public:
    T5LayerSelfAttentionImpl(const T5Config& config, bool hasRelativeAttentionBias);
    torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& bias);

    T5Attention SelfAttention{nullptr};
    T5LayerNorm layer_norm{nullptr};

private:
    double dropout_;
};
TORCH_MODULE(T5LayerSelfAttention);

class T5LayerFFImpl : public torch::nn::Module {
public:
    explicit T5LayerFFImpl(const T5Config& config);
    torch::Tensor forward(const torch::Tensor& x);

    T5FeedForward DenseReluDense{nullptr};
    T5LayerNorm layer_norm{nullptr};

private:
    double dropout_;
};
TORCH_MODULE(T5LayerFF);

class T5BlockImpl : public torch::nn::Module {
public:
    T5BlockImpl(const T5Config& config, bool hasRelativeAttentionBias);
    torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& bias);

    T5LayerSelfAttention attention{nullptr};   // registered as layer.0
    T5LayerFF feedForward{nullptr};            // registered as layer.1
};
TORCH_MODULE(T5Block);

}  // namespace momask::model
