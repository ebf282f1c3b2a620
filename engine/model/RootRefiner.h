#pragma once
// The root refiner (spec §4.4, GMR): re-estimates the root XZ velocity of generated motions from
// the rest of their features, for a trajectory consistent with the body's movement (less foot
// sliding). Export path only; never used in quantitative evaluation.
//
//   Conv1d(D - 6 -> W, k3, p1) + LeakyReLU(0.2) -> Resnet1D(W, dilations, ReLU, dropout) -> Conv1d(W -> 2, k3, p1)
// Xavier-normal weights, zero biases. Submodules: "input", "resnet", "output".
// Shapes: features are normalised feature rows [B, T, D] (any T >= 1); see RootRefinerConfig.h
// for which dims go in and come out.
#include <filesystem>

#include <torch/torch.h>

#include "engine/model/ConvBlocks.h"
#include "engine/model/RootRefinerConfig.h"

namespace momask::model {

class RootRefinerImpl : public torch::nn::Module {
public:
    explicit RootRefinerImpl(RootRefinerConfig config);   // validates

    // The regressor's input [B, T, D - 6]: dim 0 ++ dims [3, D - 4) of features [B, T, D].
    torch::Tensor inputOf(const torch::Tensor& features) const;
    // Normalised features [B, T, D] -> predicted normalised root XZ velocity [B, T, 2].
    torch::Tensor forward(const torch::Tensor& features);
    // Normalised features [B, T, D] or [T, D] -> a copy with dims 1..2 replaced by the prediction.
    // No gradient; call eval() first (dropout).
    torch::Tensor refine(const torch::Tensor& features);

    const RootRefinerConfig& config() const { return config_; }

    // Weights as safetensors, with the config JSON in the metadata (key "config").
    void save(const std::filesystem::path& path) const;
    // Throws momask::Error naming the file and tensor on a missing tensor or shape mismatch.
    void load(const std::filesystem::path& path);

private:
    void checkFeatures(const torch::Tensor& features) const;

    RootRefinerConfig config_;
    torch::nn::Conv1d input_{nullptr}, output_{nullptr};
    Resnet1D resnet_{nullptr};
};
TORCH_MODULE(RootRefiner);

}  // namespace momask::model
