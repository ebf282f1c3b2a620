#pragma once
// T5 self-attention (HF T5Attention, encoder side): no biases in q/k/v/o and no 1/sqrt(d_kv)
// scaling of the scores; an additive bias carries both the relative position bias and the key
// padding mask. Only the first layer owns the relative position table
// (relative_attention_bias: Embedding(num_buckets, num_heads)); its bias is shared by all layers.
// Parameter names follow HF: q, k, v ([H*d_kv, D]), o ([D, H*d_kv]), relative_attention_bias.
#include <torch/torch.h>

#include "engine/model/T5Config.h"

namespace momask::model {

// HF `_relative_position_bucket` with bidirectional=True: relativePosition (key - query, int64,
// any shape) -> bucket in [0, numBuckets). Half the buckets for each sign; within a half, exact
// buckets for |distance| < numBuckets/4, then log-spaced up to maxDistance (beyond: the last).
torch::Tensor t5RelativePositionBucket(const torch::Tensor& relativePosition, int numBuckets, int maxDistance);

class T5AttentionImpl : public torch::nn::Module {
public:
    T5AttentionImpl(const T5Config& config, bool hasRelativeAttentionBias);

    // [1, H, L, L] bias for a sequence of L tokens (query i, key j); only for the layer that
    // owns the table (throws std::logic_error otherwise).
    torch::Tensor positionBias(int64_t length);
    // x [B, L, D]; bias [B or 1, H, L, L] added to the raw scores q·k -> [B, L, D]
    torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& bias);

    torch::nn::Linear q{nullptr}, k{nullptr}, v{nullptr}, o{nullptr};
    torch::nn::Embedding relative_attention_bias{nullptr};

private:
    int64_t heads_, headDim_;
    int numBuckets_, maxDistance_;
    double dropout_;
};
TORCH_MODULE(T5Attention);

}  // namespace momask::model
