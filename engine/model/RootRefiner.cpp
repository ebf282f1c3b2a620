#include "engine/model/RootRefiner.h"

#include "engine/model/TensorIO.h"
#include "engine/util/Error.h"

namespace momask::model {

namespace nn = torch::nn;

RootRefinerImpl::RootRefinerImpl(RootRefinerConfig config) : config_(std::move(config)) {
    config_.validate();
    input_ = register_module("input", nn::Conv1d(nn::Conv1dOptions(config_.inputDim(), config_.width, 3).padding(1)));
    resnet_ = register_module("resnet", Resnet1D(config_.width, config_.dilations, config_.dropout));
    output_ = register_module("output", nn::Conv1d(nn::Conv1dOptions(config_.width, 2, 3).padding(1)));
    initXavierNormal(*this);
}

void RootRefinerImpl::checkFeatures(const torch::Tensor& features) const {
    if (features.dim() != 3 || features.size(2) != config_.featureDim || features.size(1) < 1)
        throw Error("RootRefiner: features must be [B, T, " + std::to_string(config_.featureDim) + "] with T >= 1, got " +
                    shapeString(features.sizes()));
}

torch::Tensor RootRefinerImpl::inputOf(const torch::Tensor& features) const {
    checkFeatures(features);
    const int64_t d = config_.featureDim;
    return torch::cat({features.narrow(2, 0, 1), features.narrow(2, 3, d - 3 - RootRefinerConfig::kContactDims)}, 2);
}

torch::Tensor RootRefinerImpl::forward(const torch::Tensor& features) {
    const auto x = inputOf(features).permute({0, 2, 1});   // [B, D - 6, T]
    const auto h = resnet_(torch::leaky_relu(input_(x), 0.2));
    return output_(h).permute({0, 2, 1});                  // [B, T, 2]
}

torch::Tensor RootRefinerImpl::refine(const torch::Tensor& features) {
    torch::NoGradGuard noGrad;
    const bool single = features.dim() == 2;
    const torch::Tensor batch = single ? features.unsqueeze(0) : features;
    torch::Tensor refined = batch.clone();
    refined.narrow(2, 1, 2).copy_(forward(batch));
    return single ? refined.squeeze(0) : refined;
}

void RootRefinerImpl::save(const std::filesystem::path& path) const {
    saveModule(*this, path, {{"config", config_.toJson().dump()}});
}

void RootRefinerImpl::load(const std::filesystem::path& path) { loadModule(*this, path); }

}  // namespace momask::model
