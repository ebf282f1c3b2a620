#pragma once
// Batch-first transformer layers for the masked transformer (libtorch 1.13's modules are
// sequence-first only). Parameter names and layouts follow PyTorch's nn.MultiheadAttention,
// nn.TransformerEncoderLayer and nn.TransformerDecoderLayer (post-norm, GELU), so a released
// state dict maps onto them one to one (in_proj_weight [3d, d] = [Wq; Wk; Wv], out_proj, linear1,
// linear2, norm1..3, multihead_attn).
//
// Shapes: B batch, S query positions, L key positions, d model width, H heads, dh = d / H.
// Key padding is passed as an additive key bias [B, 1, 1, L] (0 = attend, keyPaddingBias = ignore),
// built once per forward by keyPaddingBias() and shared by every layer.
#include <torch/torch.h>

#include <cstdint>

namespace momask::model {

// Added to the attention score of a padded key: exp underflows to exactly 0 next to any real key,
// and a row with only padded keys stays finite (uniform) instead of NaN.
constexpr float kPaddedKeyBias = -1e9f;

// Standard sinusoidal position table [rows, dim]: sin on even, cos on odd columns, base 10000.
torch::Tensor sinusoidalTable(int64_t rows, int64_t dim);
// The same encoding of arbitrary (fractional) positions [P] float32 -> [P, dim].
torch::Tensor sinusoidalRows(const torch::Tensor& positions, int64_t dim);

// padding [B, L] bool (true = pad) -> [B, 1, 1, L] float additive bias.
torch::Tensor keyPaddingBias(const torch::Tensor& padding);

// Keys and values of one attention layer, split into heads: [B, H, L, dh] each.
struct KeyValue {
    torch::Tensor keys;
    torch::Tensor values;
};

class MultiheadAttentionImpl : public torch::nn::Module {
public:
    MultiheadAttentionImpl(int64_t dim, int64_t heads, double dropout);

    // x [B, S, d] attends to itself -> [B, S, d].
    torch::Tensor selfAttention(const torch::Tensor& x, const torch::Tensor& keyBias);
    // memory [B, L, d] -> its keys and values (what a cross-attention cache stores).
    KeyValue projectKeyValues(const torch::Tensor& memory) const;
    // query [B, S, d] attends to precomputed keys/values -> [B, S, d].
    torch::Tensor attend(const torch::Tensor& query, const KeyValue& memory, const torch::Tensor& keyBias);

    torch::Tensor in_proj_weight;  // [3d, d], Xavier-uniform (PyTorch default)
    torch::Tensor in_proj_bias;    // [3d], zeros
    torch::nn::Linear out_proj{nullptr};

private:
    torch::Tensor splitHeads(const torch::Tensor& x) const;  // [B, S, d] -> [B, H, S, dh]
    torch::Tensor combine(const torch::Tensor& queries, const KeyValue& memory, const torch::Tensor& keyBias);

    int64_t dim_;
    int64_t heads_;
    double dropout_;
};
TORCH_MODULE(MultiheadAttention);

// x = LN(x + SA(x)); x = LN(x + FF(x)), FF = linear2(dropout(GELU(linear1(x)))).
class EncoderLayerImpl : public torch::nn::Module {
public:
    EncoderLayerImpl(int64_t dim, int64_t heads, int64_t feedForwardDim, double dropout);
    // x [B, S, d] -> [B, S, d].
    torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& keyBias);

    MultiheadAttention self_attn{nullptr};
    torch::nn::Linear linear1{nullptr}, linear2{nullptr};
    torch::nn::LayerNorm norm1{nullptr}, norm2{nullptr};

private:
    double dropout_;
};
TORCH_MODULE(EncoderLayer);

// x = LN(x + SA(x)); x = LN(x + CA(x, memory)); x = LN(x + FF(x)).
class DecoderLayerImpl : public torch::nn::Module {
public:
    DecoderLayerImpl(int64_t dim, int64_t heads, int64_t feedForwardDim, double dropout);
    // x [B, S, d]; memory keys/values from multihead_attn->projectKeyValues(memory [B, L, d]).
    torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& selfKeyBias, const KeyValue& memory,
                          const torch::Tensor& memoryKeyBias);

    MultiheadAttention self_attn{nullptr}, multihead_attn{nullptr};
    torch::nn::Linear linear1{nullptr}, linear2{nullptr};
    torch::nn::LayerNorm norm1{nullptr}, norm2{nullptr}, norm3{nullptr};

private:
    double dropout_;
};
TORCH_MODULE(DecoderLayer);

}  // namespace momask::model
