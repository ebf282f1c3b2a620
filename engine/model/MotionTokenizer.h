#pragma once
// The motion tokenizer: multi-scale residual VQ-VAE (spec §2, "HRVQVAE"), generalised to any
// feature dimension and scale list (TokenizerConfig).
//
// Shapes and units: features are normalised feature rows [B, T, D] (T frames, padded; zero rows
// = mean pose), frame lengths m [B] int64 (rows t < m[b] are valid, m >= 2^downSampling). T must
// be a multiple of config.frameMultiple(). Latent steps n = m / 2^downSampling (floor); scale i
// (factor s_i) has T / (2^downSampling s_i) token slots of which n / s_i are real tokens.
// Tokens are int64 code ids in [0, K); -1 marks "no token" (past the valid length, or a scale
// left out): it decodes to a zero latent contribution.
#include <cstdint>
#include <filesystem>
#include <vector>

#include <torch/torch.h>

#include "engine/model/MotionTokenizerDecoder.h"
#include "engine/model/MotionTokenizerEncoder.h"
#include "engine/model/ModelDirectory.h"
#include "engine/model/MultiScaleQuantizer.h"
#include "engine/model/TokenLayout.h"
#include "engine/model/TokenizerConfig.h"

namespace momask::model {

struct TokenizerOutput {
    torch::Tensor reconstruction;        // [B, T, D] normalised, zero at t >= m
    torch::Tensor commitLoss;            // scalar (see MultiScaleQuantizer.h)
    torch::Tensor perplexity;            // scalar, codebook perplexity of this batch
    std::vector<double> residualNorms;   // per scale, mean latent residual norm after that scale
    int64_t usedCodes = 0;               // distinct codes in this batch
    int64_t revivedCodes = 0;            // dead codes replaced this step (training only)
};

class MotionTokenizerImpl : public torch::nn::Module {
public:
    explicit MotionTokenizerImpl(TokenizerConfig config);   // validates; Xavier-normal init

    // Training (or validation) pass: encode, quantise (training mode updates the codebook), decode.
    TokenizerOutput forward(const torch::Tensor& features, const torch::Tensor& frameLengths);
    // Nearest-code tokens, one [B, T / (2^downSampling s_i)] int64 tensor per scale, -1 past the valid
    // tokens. No gradient, no codebook update; call eval() first to switch dropout off.
    std::vector<torch::Tensor> encode(const torch::Tensor& features, const torch::Tensor& frameLengths);
    // Features [B, T, D] from the tokens of a prefix of the scales (e.g. only the coarsest):
    // T = 2^downSampling * tokens[i].size(1) * s_i; rows t >= m are zero. No gradient.
    torch::Tensor decode(const std::vector<torch::Tensor>& tokens, const torch::Tensor& frameLengths);

    const TokenizerConfig& config() const { return config_; }
    MultiScaleQuantizer& quantizer() { return quantizer_; }

    // Weights, codebook and EMA state as safetensors (config JSON in the metadata, key "config").
    void save(const std::filesystem::path& path) const;
    // Throws momask::Error naming the file and tensor on a missing tensor or shape mismatch.
    void load(const std::filesystem::path& path);

private:
    void checkInput(const torch::Tensor& features, const torch::Tensor& frameLengths) const;
    torch::Tensor decodeLatents(const torch::Tensor& latents, const torch::Tensor& frameLengths);

    TokenizerConfig config_;
    MotionTokenizerEncoder encoder_{nullptr};
    MotionTokenizerDecoder decoder_{nullptr};
    MultiScaleQuantizer quantizer_{nullptr};
};
TORCH_MODULE(MotionTokenizer);

// The trained motion tokenizer of a model directory (config.json section "tokenizer" and
// tokenizer.safetensors), in eval mode on the CPU. Errors name the file, section or tensor.
MotionTokenizer loadMotionTokenizer(const ModelDirectory& dir);

// Per-scale tokens [B, N / s_i] (N <= layout.maxLatent) -> [B, layout.totalSlots()] in the layout's
// slot order, each scale padded with -1 to layout.slots(i).
torch::Tensor flattenTokens(const std::vector<torch::Tensor>& tokens, const TokenLayout& layout);
// Inverse: [B, layout.totalSlots()] -> per scale [B, latentSteps / s_i] (the first slots of each
// block; latentSteps defaults to layout.maxLatent and must be divisible by every scale).
std::vector<torch::Tensor> splitTokens(const torch::Tensor& flat, const TokenLayout& layout, int latentSteps = -1);

}  // namespace momask::model
