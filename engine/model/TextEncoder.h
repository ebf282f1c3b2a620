#pragma once
// The text encoder the product uses: captions -> per-token features for the masked transformer.
// Either our from-scratch T5 v1.1 style encoder (small, trainable, trained jointly with the
// transformer) or a user-brought Hugging Face T5 v1.1 encoder (frozen, spec §3.3). Both are the
// same T5Encoder with a sentencepiece TextTokenizer in front.
//
// In a model directory it is three files:
//   text_encoder.json          TextEncoderConfig::toJson()
//   text_encoder.safetensors   the encoder weights, HF names ("encoder.block.0.layer.0.SelfAttention.q.weight", ...)
//   tokenizer.model            the sentencepiece model
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <torch/torch.h>

#include "engine/model/SentencePiece.h"
#include "engine/model/T5Config.h"
#include "engine/model/T5Encoder.h"
#include "engine/model/TextTokenizer.h"

namespace momask::model {

struct TextEncoderConfig {
    T5Config t5 = T5Config::small(32128);
    int maxLength = TextTokenizer::kDefaultMaxLength;   // tokens per caption, EOS included (spec: 120)
    TextPadding padding = TextPadding::Longest;
    bool frozen = false;              // true: weights never train and dropout stays off
    std::string source = "scratch";   // provenance: "scratch", or "hf:" + the checkpoint directory

    // A from-scratch encoder for a tokenizer of `vocabSize` pieces (T5Config::small).
    static TextEncoderConfig scratch(int vocabSize);

    nlohmann::json toJson() const;
    // Strict (every field required, unknown ones rejected); errors name WHERE and the field.
    static TextEncoderConfig fromJson(const nlohmann::json& json, const std::string& where);
};

struct TextFeatures {
    torch::Tensor features;   // [B, L, D] float32, D = t5.d_model; rows at padded positions are meaningless
    torch::Tensor padding;    // [B, L] bool, true = pad (the transformer's key padding mask)
};

class TextEncoderImpl : public torch::nn::Module {
public:
    // A freshly initialised encoder (HF T5 initialisation). Throws momask::Error when the
    // tokenizer has more pieces than config.t5.vocab_size.
    TextEncoderImpl(const TextEncoderConfig& config, SentencePiece tokenizer);
    // Wraps an existing encoder (config.t5 must be encoder's config).
    TextEncoderImpl(const TextEncoderConfig& config, SentencePiece tokenizer, T5Encoder encoder);

    // A frozen encoder from a Hugging Face T5 v1.1 directory (see T5HfCheckpoint.h).
    static std::shared_ptr<TextEncoderImpl> fromHfT5(const std::filesystem::path& dir,
                                                     int maxLength = TextTokenizer::kDefaultMaxLength,
                                                     TextPadding padding = TextPadding::Longest);
    // Reads the three files above from `modelDir`; errors name the file, field or tensor.
    static std::shared_ptr<TextEncoderImpl> load(const std::filesystem::path& modelDir);
    // Writes the three files into `modelDir` (created if needed).
    void save(const std::filesystem::path& modelDir) const;

    // B >= 1 captions -> features on the encoder's device. A frozen encoder computes without
    // autograd; a trainable one keeps the graph (call under NoGradGuard for inference).
    TextFeatures encode(const std::vector<std::string>& texts);
    TextFeatures forward(const TextTokens& tokens);

    // A frozen encoder stays in eval mode whatever is asked.
    void train(bool on = true) override;

    int64_t featureDim() const { return config_.t5.dModel; }
    const TextEncoderConfig& config() const { return config_; }
    const TextTokenizer& tokenizer() const { return tokenizer_; }

    T5Encoder encoder{nullptr};   // registered as "encoder"

private:
    TextEncoderConfig config_;
    TextTokenizer tokenizer_;
};
TORCH_MODULE(TextEncoder);

}  // namespace momask::model
