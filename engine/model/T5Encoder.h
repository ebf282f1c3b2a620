#pragma once
// A T5 v1.1 encoder stack with Hugging Face semantics (T5EncoderModel's last_hidden_state):
//   h = dropout(embed_tokens(ids))
//   bias = block.0's relative position bias [1, H, L, L] + key padding mask (lowest float on pads)
//   per block: h += SelfAttention(RMSNorm(h), bias); h += FF(RMSNorm(h))   (see T5Block.h)
//   out = dropout(final_layer_norm(h))
// Dropout only in training mode. Parameter names equal HF's minus the "encoder." prefix
// (embed_tokens.weight, block.{i}.layer.0.SelfAttention.q.weight, ..., final_layer_norm.weight),
// initialised as HF does (embedding N(0, 1), see T5Attention/T5FeedForward).
#include <torch/torch.h>

#include "engine/model/T5Block.h"
#include "engine/model/T5Config.h"
#include "engine/model/T5LayerNorm.h"

namespace momask::model {

class T5EncoderImpl : public torch::nn::Module {
public:
    explicit T5EncoderImpl(const T5Config& config);

    // ids [B, L] int64 piece ids (< vocab_size); attentionMask [B, L] bool, true = real token
    // -> [B, L, D] float. Rows at padded positions are computed but meaningless.
    torch::Tensor forward(const torch::Tensor& ids, const torch::Tensor& attentionMask);

    const T5Config& config() const { return config_; }

    torch::nn::Embedding embed_tokens{nullptr};
    torch::nn::ModuleList block{nullptr};
    T5LayerNorm final_layer_norm{nullptr};

private:
    T5Config config_;
    std::vector<T5Block> blocks_;   // the entries of `block`, typed
};
TORCH_MODULE(T5Encoder);

}  // namespace momask::model
