#include "engine/model/T5Attention.h"

#include <cmath>
#include <stdexcept>

namespace momask::model {

torch::Tensor t5RelativePositionBucket(const torch::Tensor& relativePosition, int numBuckets, int maxDistance) {
    const int half = numBuckets / 2;
    const int maxExact = half / 2;
    torch::Tensor buckets = (relativePosition > 0).to(torch::kInt64) * half;
    const torch::Tensor distance = relativePosition.abs();
    const torch::Tensor isSmall = distance < maxExact;
    torch::Tensor large =
        maxExact + (torch::log(distance.to(torch::kFloat32) / maxExact) /
                    std::log(static_cast<double>(maxDistance) / maxExact) * (half - maxExact))
                       .to(torch::kInt64);
    large = torch::clamp_max(large, half - 1);
    return buckets + torch::where(isSmall, distance, large);
}

T5AttentionImpl::T5AttentionImpl(const T5Config& config, bool hasRelativeAttentionBias)
    : heads_(config.numHeads),
      headDim_(config.dKv),
      numBuckets_(config.relativeAttentionNumBuckets),
      maxDistance_(config.relativeAttentionMaxDistance),
      dropout_(config.dropoutRate) {
    const int64_t inner = config.innerDim();
    const auto linear = [](int64_t in, int64_t out) { return torch::nn::Linear(torch::nn::LinearOptions(in, out).bias(false)); };
    q = register_module("q", linear(config.dModel, inner));
    k = register_module("k", linear(config.dModel, inner));
    v = register_module("v", linear(config.dModel, inner));
    o = register_module("o", linear(inner, config.dModel));
    // HF T5 initialisation (factor 1): q scaled down by sqrt(d_kv) since the scores are not.
    torch::NoGradGuard noGrad;
    q->weight.normal_(0.0, 1.0 / std::sqrt(static_cast<double>(config.dModel) * config.dKv));
    k->weight.normal_(0.0, 1.0 / std::sqrt(static_cast<double>(config.dModel)));
    v->weight.normal_(0.0, 1.0 / std::sqrt(static_cast<double>(config.dModel)));
    o->weight.normal_(0.0, 1.0 / std::sqrt(static_cast<double>(inner)));
    if (hasRelativeAttentionBias) {
        relative_attention_bias =
            register_module("relative_attention_bias", torch::nn::Embedding(numBuckets_, heads_));
        relative_attention_bias->weight.normal_(0.0, 1.0 / std::sqrt(static_cast<double>(config.dModel)));
    }
}

torch::Tensor T5AttentionImpl::positionBias(int64_t length) {
    if (!relative_attention_bias) throw std::logic_error("T5Attention::positionBias on a layer without the table");
    const auto options = torch::TensorOptions().dtype(torch::kInt64).device(relative_attention_bias->weight.device());
    const torch::Tensor position = torch::arange(length, options);
    const torch::Tensor relative = position.unsqueeze(0) - position.unsqueeze(1);   // [Lq, Lk]: key - query
    const torch::Tensor buckets = t5RelativePositionBucket(relative, numBuckets_, maxDistance_);
    return relative_attention_bias->forward(buckets).permute({2, 0, 1}).unsqueeze(0);   // [1, H, Lq, Lk]
}

torch::Tensor T5AttentionImpl::forward(const torch::Tensor& x, const torch::Tensor& bias) {
    const int64_t batch = x.size(0), length = x.size(1);
    const auto heads = [&](const torch::Tensor& t) { return t.view({batch, length, heads_, headDim_}).transpose(1, 2); };
    const torch::Tensor query = heads(q->forward(x)), key = heads(k->forward(x)), value = heads(v->forward(x));
    const torch::Tensor scores = torch::matmul(query, key.transpose(2, 3)) + bias;   // [B, H, L, L]
    torch::Tensor weights = torch::softmax(scores.to(torch::kFloat32), -1).to(scores.scalar_type());
    weights = torch::dropout(weights, dropout_, is_training());
    const torch::Tensor mixed = torch::matmul(weights, value).transpose(1, 2).reshape({batch, length, heads_ * headDim_});
    return o->forward(mixed);
}

}  // namespace momask::model
