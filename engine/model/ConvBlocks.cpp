#include "engine/model/ConvBlocks.h"

namespace momask::model {

namespace nn = torch::nn;

ResBlockImpl::ResBlockImpl(int width, int dilation, double dropout) {
    conv1 = register_module("conv1", nn::Conv1d(nn::Conv1dOptions(width, width, 3).padding(dilation).dilation(dilation)));
    conv2 = register_module("conv2", nn::Conv1d(nn::Conv1dOptions(width, width, 1)));
    drop = register_module("dropout", nn::Dropout(dropout));
}

torch::Tensor ResBlockImpl::forward(const torch::Tensor& x) {
    const auto h = torch::relu(conv1(torch::relu(x)));
    // The 1x1 convolution as one [B*T, W] x [W, W] matrix product: on the CPU this is 2-3x faster
    // than Conv1d with kernel 1 (which misses the fast convolution path); same weights and result.
    const int64_t b = h.size(0), w = h.size(1), t = h.size(2);
    const auto rows = h.transpose(1, 2).reshape({b * t, w});
    const auto projected = torch::addmm(conv2->bias, rows, conv2->weight.squeeze(2).t()).view({b, t, w});
    return x + drop(projected.transpose(1, 2));
}

Resnet1DImpl::Resnet1DImpl(int width, const std::vector<int>& dilations, double dropout) {
    blocks = register_module("blocks", nn::ModuleList());
    for (int d : dilations) blocks->push_back(ResBlock(width, d, dropout));
}

torch::Tensor Resnet1DImpl::forward(torch::Tensor x) {
    for (const auto& block : *blocks) x = block->as<ResBlock>()->forward(x);
    return x;
}

AttnBlockImpl::AttnBlockImpl(int width, int heads, double attentionDropout) {
    norm = register_module("norm", nn::LayerNorm(nn::LayerNormOptions({width})));
    attention = register_module("attention",
                                nn::MultiheadAttention(nn::MultiheadAttentionOptions(width, heads).dropout(attentionDropout)));
}

torch::Tensor AttnBlockImpl::forward(const torch::Tensor& x, const torch::Tensor& lengths) {
    const auto sequence = x.permute({2, 0, 1});   // [T, B, W]
    const auto y = norm(sequence);
    const auto attended = std::get<0>(attention(y, y, y, paddingMask(lengths, x.size(2)), /*need_weights=*/false));
    return x + attended.permute({1, 2, 0});
}

torch::Tensor paddingMask(const torch::Tensor& lengths, int64_t steps) {
    const auto t = torch::arange(steps, lengths.options().dtype(torch::kLong));
    return t.unsqueeze(0) >= lengths.to(torch::kLong).unsqueeze(1);
}

torch::Tensor validFrameMask(const torch::Tensor& lengths, int64_t frames, torch::Dtype dtype) {
    return paddingMask(lengths, frames).logical_not().unsqueeze(2).to(dtype);
}

void initXavierNormal(torch::nn::Module& module) {
    torch::NoGradGuard noGrad;
    for (auto& m : module.modules(/*include_self=*/false)) {   // callable from a constructor
        if (auto* conv = m->as<nn::Conv1d>()) {
            nn::init::xavier_normal_(conv->weight);
            if (conv->bias.defined()) nn::init::zeros_(conv->bias);
        } else if (auto* linear = m->as<nn::Linear>()) {
            nn::init::xavier_normal_(linear->weight);
            if (linear->bias.defined()) nn::init::zeros_(linear->bias);
        }
    }
}

}  // namespace momask::model
