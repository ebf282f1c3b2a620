#include "engine/model/MotionTokenizerEncoder.h"

namespace momask::model {

namespace nn = torch::nn;

MotionTokenizerEncoderImpl::MotionTokenizerEncoderImpl(const TokenizerConfig& c) {
    embed = register_module("embed", nn::Conv1d(nn::Conv1dOptions(c.featureDim, c.width, 3).padding(1)));
    down = register_module("down", nn::ModuleList());
    resnets = register_module("resnets", nn::ModuleList());
    attention = register_module("attention", nn::ModuleList());
    for (int i = 0; i < c.downSampling; ++i) {
        down->push_back(nn::Conv1d(nn::Conv1dOptions(c.width, c.width, 4).stride(2).padding(1)));
        resnets->push_back(Resnet1D(c.width, c.dilations, c.dropout));
        attention->push_back(AttnBlock(c.width, c.attentionHeads, c.attentionDropout));
    }
    outproj = register_module("outproj", nn::Conv1d(nn::Conv1dOptions(c.width, c.codeDim, 3).padding(1)));
}

torch::Tensor MotionTokenizerEncoderImpl::forward(const torch::Tensor& features, const torch::Tensor& frameLengths) {
    auto x = torch::relu(embed(features));
    auto lengths = frameLengths.to(torch::kLong);
    for (size_t i = 0; i < down->size(); ++i) {
        x = down[i]->as<nn::Conv1d>()->forward(x);
        x = resnets[i]->as<Resnet1D>()->forward(x);
        lengths = torch::div(lengths, 2, "floor");
        x = attention[i]->as<AttnBlock>()->forward(x, lengths);
    }
    return outproj(x);
}

}  // namespace momask::model
