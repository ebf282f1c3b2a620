#pragma once
// The TMR-style motion-text evaluator (spec §5): a motion encoder and a text encoder that map a
// motion and its description to nearby Gaussian latents, and a motion decoder (training only) that
// rebuilds the motion from either latent. The benchmark (engine/benchmark) embeds real and
// generated motions with it: `mean` for retrieval (R-precision, matching score), `h0` for FID,
// diversity and multimodality.
//
//   motion: normalised features [B, T, D >= motionDim] -> dims [0, motionDim) -> patches of
//           patchFrames frames [B, ceil(T / p), p * motionDim] -> Linear -> LatentEncoder
//   text:   captions -> our sentencepiece TextTokenizer (maxTextTokens) -> Embedding -> LatentEncoder
//   decoder: z [B, d] -> Linear (one memory token); queries = position table over patches;
//           `layers` post-norm decoder layers -> Linear(d -> p * motionDim) -> [B, T, motionDim]
// Every Linear weight is Xavier-uniform, biases 0 (spec §5.1).
//
// In a model directory (its own, e.g. assets/models/evaluator/):
//   config.json section "evaluator"   EvaluatorConfig::toJson()
//   evaluator.safetensors             the weights (config JSON in the metadata, key "config")
//   tokenizer.model                   the caption tokenizer
//   stats.safetensors                 the feature statistics its inputs are normalised with
#include <filesystem>
#include <string>
#include <vector>

#include <torch/torch.h>

#include "engine/model/EvaluatorConfig.h"
#include "engine/model/LatentEncoder.h"
#include "engine/model/TextTokenizer.h"

namespace momask::model {

struct EvaluatorLoss {
    torch::Tensor loss;        // 0-dim, the weighted sum
    double reconstruction = 0.0, kl = 0.0, alignment = 0.0, contrastive = 0.0;   // unweighted terms
};

class MotionTextEvaluatorImpl : public torch::nn::Module {
public:
    // Throws momask::Error when the tokenizer has more pieces than config.textVocab.
    MotionTextEvaluatorImpl(const EvaluatorConfig& config, TextTokenizer tokenizer);

    // features [B, T, D] normalised (T <= maxFrames), lengths [B] int64 frames -> latents.
    LatentDistribution encodeMotion(const torch::Tensor& features, const torch::Tensor& lengths);
    // B >= 1 captions -> latents.
    LatentDistribution encodeText(const std::vector<std::string>& captions);
    // latent [B, d] -> motion dims [B, frames, motionDim], zero at t >= lengths[b].
    torch::Tensor decode(const torch::Tensor& latent, const torch::Tensor& lengths, int64_t frames);

    // Spec §5.2 on a batch: latents sampled with `generator` (reparameterised); recon is the
    // SmoothL1 over valid frames of D(z_m) and D(z_t) against the motion dims; the four KL terms
    // are element means; InfoNCE is symmetric over the cosine similarities / temperature, a pair
    // whose two captions are the same text not counted as a negative (our captions repeat often).
    EvaluatorLoss trainingLoss(const torch::Tensor& features, const torch::Tensor& lengths,
                               const std::vector<std::string>& captions, torch::Generator& generator);

    const EvaluatorConfig& config() const { return config_; }
    const TextTokenizer& tokenizer() const { return tokenizer_; }

    // Writes evaluator.safetensors into `modelDir` (tokenizer.model, the file the tokenizer was
    // loaded from, and config.json are the caller's).
    void save(const std::filesystem::path& modelDir) const;
    // Reads the files above (the config from the weights' metadata); errors name the file.
    static std::shared_ptr<MotionTextEvaluatorImpl> load(const std::filesystem::path& modelDir);

    torch::nn::Linear motion_embedding{nullptr};     // p * motionDim -> d
    torch::nn::Embedding text_embedding{nullptr};    // textVocab -> d
    LatentEncoder motion_encoder{nullptr}, text_encoder{nullptr};
    torch::nn::Linear decoder_memory{nullptr};       // d -> d
    torch::nn::ModuleList decoder_layers{nullptr};   // "decoder_layers.{i}"
    torch::nn::Linear decoder_output{nullptr};       // d -> p * motionDim
    torch::Tensor position_encoding;                 // [maxPatches, d] buffer (decoder queries)

private:
    // [B, P] bool, true = patch past the motion's length.
    torch::Tensor patchPadding(const torch::Tensor& lengths, int64_t patches) const;

    std::vector<DecoderLayer> decoderLayers_;
    EvaluatorConfig config_;
    TextTokenizer tokenizer_;
};
TORCH_MODULE(MotionTextEvaluator);

// KL(N(meanA, exp(logVarA)) || N(meanB, exp(logVarB))), the mean over elements.
torch::Tensor gaussianKl(const torch::Tensor& meanA, const torch::Tensor& logVarA, const torch::Tensor& meanB,
                         const torch::Tensor& logVarB);

}  // namespace momask::model
