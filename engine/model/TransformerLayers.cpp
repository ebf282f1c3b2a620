#include "engine/model/TransformerLayers.h"

#include <cmath>

namespace momask::model {

namespace {

constexpr double kLayerNormEps = 1e-5;

torch::nn::LayerNorm layerNorm(int64_t dim) {
    return torch::nn::LayerNorm(torch::nn::LayerNormOptions({dim}).eps(kLayerNormEps));
}

torch::Tensor feedForward(torch::nn::Linear linear1, torch::nn::Linear linear2, const torch::Tensor& x,
                          double dropout, bool training) {
    return linear2(torch::dropout(torch::gelu(linear1(x)), dropout, training));
}

}  // namespace

torch::Tensor sinusoidalTable(int64_t rows, int64_t dim) {
    return sinusoidalRows(torch::arange(rows, torch::kFloat32), dim);
}

torch::Tensor sinusoidalRows(const torch::Tensor& positions, int64_t dim) {
    const torch::Tensor position = positions.to(torch::kFloat32).unsqueeze(1);
    const torch::Tensor frequency =
        torch::exp(torch::arange(0, dim, 2, torch::kFloat32) * (-std::log(10000.0) / static_cast<double>(dim)));
    torch::Tensor table = torch::zeros({positions.size(0), dim});
    table.index_put_({torch::indexing::Slice(), torch::indexing::Slice(0, torch::indexing::None, 2)},
                     torch::sin(position * frequency));
    table.index_put_({torch::indexing::Slice(), torch::indexing::Slice(1, torch::indexing::None, 2)},
                     torch::cos(position * frequency));
    return table;
}

torch::Tensor keyPaddingBias(const torch::Tensor& padding) {
    return torch::zeros(padding.sizes(), torch::TensorOptions(torch::kFloat32).device(padding.device()))
        .masked_fill_(padding, kPaddedKeyBias)
        .view({padding.size(0), 1, 1, padding.size(1)});
}

MultiheadAttentionImpl::MultiheadAttentionImpl(int64_t dim, int64_t heads, double dropout)
    : dim_(dim), heads_(heads), dropout_(dropout) {
    in_proj_weight = register_parameter("in_proj_weight", torch::empty({3 * dim, dim}));
    in_proj_bias = register_parameter("in_proj_bias", torch::zeros({3 * dim}));
    out_proj = register_module("out_proj", torch::nn::Linear(dim, dim));
    torch::NoGradGuard noGrad;
    torch::nn::init::xavier_uniform_(in_proj_weight);
    torch::nn::init::zeros_(out_proj->bias);
}

torch::Tensor MultiheadAttentionImpl::splitHeads(const torch::Tensor& x) const {
    return x.view({x.size(0), x.size(1), heads_, dim_ / heads_}).transpose(1, 2);
}

torch::Tensor MultiheadAttentionImpl::combine(const torch::Tensor& queries, const KeyValue& memory,
                                              const torch::Tensor& keyBias) {
    // queries [B, H, S, dh], already scaled by 1/sqrt(dh).
    torch::Tensor scores = torch::matmul(queries, memory.keys.transpose(-2, -1));  // [B, H, S, L]
    if (keyBias.defined()) scores.add_(keyBias);
    torch::Tensor weights = torch::dropout(torch::softmax(scores, -1), dropout_, is_training());
    torch::Tensor context = torch::matmul(weights, memory.values);  // [B, H, S, dh]
    context = context.transpose(1, 2).reshape({queries.size(0), queries.size(2), dim_});
    return out_proj(context);
}

torch::Tensor MultiheadAttentionImpl::selfAttention(const torch::Tensor& x, const torch::Tensor& keyBias) {
    const std::vector<torch::Tensor> qkv = torch::linear(x, in_proj_weight, in_proj_bias).chunk(3, -1);
    const double scale = 1.0 / std::sqrt(static_cast<double>(dim_ / heads_));
    return combine(splitHeads(qkv[0] * scale), {splitHeads(qkv[1]), splitHeads(qkv[2])}, keyBias);
}

KeyValue MultiheadAttentionImpl::projectKeyValues(const torch::Tensor& memory) const {
    const std::vector<torch::Tensor> kv =
        torch::linear(memory, in_proj_weight.narrow(0, dim_, 2 * dim_), in_proj_bias.narrow(0, dim_, 2 * dim_))
            .chunk(2, -1);
    return {splitHeads(kv[0]), splitHeads(kv[1])};
}

torch::Tensor MultiheadAttentionImpl::attend(const torch::Tensor& query, const KeyValue& memory,
                                             const torch::Tensor& keyBias) {
    const double scale = 1.0 / std::sqrt(static_cast<double>(dim_ / heads_));
    const torch::Tensor q = torch::linear(query, in_proj_weight.narrow(0, 0, dim_), in_proj_bias.narrow(0, 0, dim_));
    return combine(splitHeads(q * scale), memory, keyBias);
}

EncoderLayerImpl::EncoderLayerImpl(int64_t dim, int64_t heads, int64_t feedForwardDim, double dropout)
    : dropout_(dropout) {
    self_attn = register_module("self_attn", MultiheadAttention(dim, heads, dropout));
    linear1 = register_module("linear1", torch::nn::Linear(dim, feedForwardDim));
    linear2 = register_module("linear2", torch::nn::Linear(feedForwardDim, dim));
    norm1 = register_module("norm1", layerNorm(dim));
    norm2 = register_module("norm2", layerNorm(dim));
}

torch::Tensor EncoderLayerImpl::forward(const torch::Tensor& x, const torch::Tensor& keyBias) {
    const bool training = is_training();
    torch::Tensor h = norm1(x + torch::dropout(self_attn->selfAttention(x, keyBias), dropout_, training));
    return norm2(h + torch::dropout(feedForward(linear1, linear2, h, dropout_, training), dropout_, training));
}

DecoderLayerImpl::DecoderLayerImpl(int64_t dim, int64_t heads, int64_t feedForwardDim, double dropout)
    : dropout_(dropout) {
    self_attn = register_module("self_attn", MultiheadAttention(dim, heads, dropout));
    multihead_attn = register_module("multihead_attn", MultiheadAttention(dim, heads, dropout));
    linear1 = register_module("linear1", torch::nn::Linear(dim, feedForwardDim));
    linear2 = register_module("linear2", torch::nn::Linear(feedForwardDim, dim));
    norm1 = register_module("norm1", layerNorm(dim));
    norm2 = register_module("norm2", layerNorm(dim));
    norm3 = register_module("norm3", layerNorm(dim));
}

torch::Tensor DecoderLayerImpl::forward(const torch::Tensor& x, const torch::Tensor& selfKeyBias,
                                        const KeyValue& memory, const torch::Tensor& memoryKeyBias) {
    const bool training = is_training();
    torch::Tensor h = norm1(x + torch::dropout(self_attn->selfAttention(x, selfKeyBias), dropout_, training));
    h = norm2(h + torch::dropout(multihead_attn->attend(h, memory, memoryKeyBias), dropout_, training));
    return norm3(h + torch::dropout(feedForward(linear1, linear2, h, dropout_, training), dropout_, training));
}

}  // namespace momask::model
