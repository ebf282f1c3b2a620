#pragma once
// 1-D convolutional building blocks of the tokenizer (spec §2.1), shared with the root refiner.
// Tensors are channels-first [B, C, T]; lengths are int64 [B], valid steps at the tensor's own
// time resolution (t < lengths[b] is valid).
#include <vector>

#include <torch/torch.h>

namespace momask::model {

// x + Dropout(Conv1x1(ReLU(Conv3_dilated(ReLU(x))))), padding = dilation, no normalisation.
class ResBlockImpl : public torch::nn::Module {
public:
    ResBlockImpl(int width, int dilation, double dropout);
    torch::Tensor forward(const torch::Tensor& x);   // [B, W, T] -> [B, W, T]

private:
    torch::nn::Conv1d conv1{nullptr}, conv2{nullptr};
    torch::nn::Dropout drop{nullptr};
};
TORCH_MODULE(ResBlock);

// ResBlocks applied in order, one per dilation (the spec's {9, 3, 1}).
class Resnet1DImpl : public torch::nn::Module {
public:
    Resnet1DImpl(int width, const std::vector<int>& dilations, double dropout);
    torch::Tensor forward(torch::Tensor x);   // [B, W, T] -> [B, W, T]

private:
    torch::nn::ModuleList blocks;
};
TORCH_MODULE(Resnet1D);

// Pre-norm self-attention with a residual: x + MHA(LN(x)), key padding from lengths.
// No feed-forward, no output norm. Every row needs lengths[b] >= 1.
class AttnBlockImpl : public torch::nn::Module {
public:
    AttnBlockImpl(int width, int heads, double attentionDropout);
    torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& lengths);   // [B, W, T], [B]

private:
    torch::nn::LayerNorm norm{nullptr};
    torch::nn::MultiheadAttention attention{nullptr};
};
TORCH_MODULE(AttnBlock);

// Padding mask [B, T] bool, true where t >= lengths[b] (the key-padding convention of attention).
torch::Tensor paddingMask(const torch::Tensor& lengths, int64_t steps);
// Valid-frame mask [B, T, 1] of `dtype`: 1 where t < lengths[b], 0 past them (to zero padded rows).
torch::Tensor validFrameMask(const torch::Tensor& lengths, int64_t frames, torch::Dtype dtype);

// Spec §2.1 init: Xavier-normal weights and zero biases for every Conv1d and Linear under `module`
// (attention output projections included; the attention input projection keeps its default init).
void initXavierNormal(torch::nn::Module& module);

}  // namespace momask::model
