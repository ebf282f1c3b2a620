#include "engine/model/MotionTokenizerDecoder.h"

namespace momask::model {

namespace nn = torch::nn;

MotionTokenizerDecoderImpl::MotionTokenizerDecoderImpl(const TokenizerConfig& c) {
    inproj = register_module("inproj", nn::Conv1d(nn::Conv1dOptions(c.codeDim, c.width, 3).padding(1)));
    resnets = register_module("resnets", nn::ModuleList());
    upconvs = register_module("upconvs", nn::ModuleList());
    attention = register_module("attention", nn::ModuleList());
    for (int i = 0; i < c.downSampling; ++i) {
        resnets->push_back(Resnet1D(c.width, c.dilations, c.dropout));
        upconvs->push_back(nn::Conv1d(nn::Conv1dOptions(c.width, c.width, 3).padding(1)));
        attention->push_back(AttnBlock(c.width, c.attentionHeads, c.attentionDropout));
    }
    hidden = register_module("hidden", nn::Conv1d(nn::Conv1dOptions(c.width, c.width, 3).padding(1)));
    outproj = register_module("outproj", nn::Conv1d(nn::Conv1dOptions(c.width, c.featureDim, 3).padding(1)));
}

torch::Tensor MotionTokenizerDecoderImpl::forward(const torch::Tensor& latents, const torch::Tensor& latentLengths) {
    auto x = torch::relu(inproj(latents));
    auto lengths = latentLengths.to(torch::kLong);
    for (size_t i = 0; i < resnets->size(); ++i) {
        x = resnets[i]->as<Resnet1D>()->forward(x);
        x = x.repeat_interleave(2, /*dim=*/2);   // nearest-neighbour up-sampling x2
        x = upconvs[i]->as<nn::Conv1d>()->forward(x);
        lengths = lengths * 2;
        x = attention[i]->as<AttnBlock>()->forward(x, lengths);
    }
    return outproj(torch::relu(hidden(x)));
}

}  // namespace momask::model
