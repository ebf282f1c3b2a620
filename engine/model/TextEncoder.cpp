#include "engine/model/TextEncoder.h"

#include <optional>

#include "engine/model/JsonFields.h"
#include "engine/model/T5HfCheckpoint.h"
#include "engine/model/TensorIO.h"
#include "engine/util/AtomicFile.h"
#include "engine/util/Error.h"

namespace momask::model {
namespace {

constexpr const char* kConfigFile = "text_encoder.json";
constexpr const char* kWeightsFile = "text_encoder.safetensors";
constexpr const char* kTokenizerFile = "tokenizer.model";

}  // namespace

TextEncoderConfig TextEncoderConfig::scratch(int vocabSize) {
    TextEncoderConfig config;
    config.t5 = T5Config::small(vocabSize);
    return config;
}

nlohmann::json TextEncoderConfig::toJson() const {
    return {{"t5", t5.toJson()},
            {"max_length", maxLength},
            {"padding", textPaddingName(padding)},
            {"frozen", frozen},
            {"source", source}};
}

TextEncoderConfig TextEncoderConfig::fromJson(const nlohmann::json& json, const std::string& where) {
    JsonFields fields(json, where);
    TextEncoderConfig config;
    config.t5 = T5Config::fromJson(fields.get<nlohmann::json>("t5"), where + ": t5");
    config.maxLength = fields.positive("max_length");
    config.padding = textPaddingFromName(fields.get<std::string>("padding"), where + ": field 'padding'");
    config.frozen = fields.get<bool>("frozen");
    config.source = fields.get<std::string>("source");
    fields.rejectUnknown();
    return config;
}

TextEncoderImpl::TextEncoderImpl(const TextEncoderConfig& config, SentencePiece tokenizer)
    : TextEncoderImpl(config, std::move(tokenizer), T5Encoder(config.t5)) {}

TextEncoderImpl::TextEncoderImpl(const TextEncoderConfig& config, SentencePiece tokenizer, T5Encoder t5)
    : config_(config), tokenizer_(std::move(tokenizer), config.maxLength, config.padding) {
    const SentencePiece& pieces = tokenizer_.sentencePiece();
    if (pieces.vocabSize() > config_.t5.vocabSize)
        throw errorAt(pieces.modelFile().string(), 0,
                      std::to_string(pieces.vocabSize()) + " pieces do not fit the text encoder's vocab_size " +
                          std::to_string(config_.t5.vocabSize));
    encoder = register_module("encoder", std::move(t5));
    if (config_.frozen) {
        for (torch::Tensor& p : parameters()) p.set_requires_grad(false);
        train(false);
    }
}

std::shared_ptr<TextEncoderImpl> TextEncoderImpl::fromHfT5(const std::filesystem::path& dir, int maxLength,
                                                           TextPadding padding) {
    T5HfCheckpoint checkpoint = loadT5HfCheckpoint(dir);
    TextEncoderConfig config;
    config.t5 = checkpoint.config;
    config.maxLength = maxLength;
    config.padding = padding;
    config.frozen = true;
    config.source = "hf:" + std::filesystem::absolute(dir).lexically_normal().string();
    return std::make_shared<TextEncoderImpl>(config, std::move(checkpoint.tokenizer), checkpoint.encoder);
}

std::shared_ptr<TextEncoderImpl> TextEncoderImpl::load(const std::filesystem::path& modelDir) {
    const std::filesystem::path configPath = modelDir / kConfigFile;
    if (!std::filesystem::is_regular_file(configPath))
        throw errorAt(configPath.string(), 0, "missing (the text encoder's config)");
    const TextEncoderConfig config = TextEncoderConfig::fromJson(readJsonFile(configPath), configPath.string());
    auto encoder = std::make_shared<TextEncoderImpl>(config, SentencePiece::load(modelDir / kTokenizerFile));
    const std::filesystem::path weights = modelDir / kWeightsFile;
    if (!std::filesystem::is_regular_file(weights)) throw errorAt(weights.string(), 0, "missing (the text encoder's weights)");
    loadModule(*encoder, weights);
    return encoder;
}

void TextEncoderImpl::save(const std::filesystem::path& modelDir) const {
    const std::filesystem::path tokenizerPath = modelDir / kTokenizerFile;
    const std::filesystem::path currentTokenizer = tokenizer_.sentencePiece().modelFile();
    std::error_code absent;   // a missing file is not the same file
    if (!std::filesystem::equivalent(currentTokenizer, tokenizerPath, absent))
        writeFileAtomically(tokenizerPath, readFileBytes(currentTokenizer));
    saveModule(*this, modelDir / kWeightsFile);
    writeFileAtomically(modelDir / kConfigFile, config_.toJson().dump(2) + "\n");
}

TextFeatures TextEncoderImpl::forward(const TextTokens& tokens) {
    const torch::Device device = encoder->embed_tokens->weight.device();
    const torch::Tensor ids = tokens.ids.to(device);
    const torch::Tensor mask = tokens.attentionMask.to(device);
    std::optional<torch::NoGradGuard> noGrad;
    if (config_.frozen) noGrad.emplace();
    return {encoder->forward(ids, mask), mask.logical_not()};
}

TextFeatures TextEncoderImpl::encode(const std::vector<std::string>& texts) { return forward(tokenizer_.encode(texts)); }

void TextEncoderImpl::train(bool on) { torch::nn::Module::train(on && !config_.frozen); }

}  // namespace momask::model
