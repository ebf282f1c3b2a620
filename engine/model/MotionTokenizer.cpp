#include "engine/model/MotionTokenizer.h"

#include <string>

#include "engine/model/ConvBlocks.h"
#include "engine/model/TensorIO.h"
#include "engine/util/Error.h"

namespace momask::model {

namespace {

const char* kTokenizerWhere = "MotionTokenizer";

QuantizerOptions quantizerOptions(const TokenizerConfig& c) {
    QuantizerOptions q;
    q.scales = c.scales;
    q.codebookSize = c.codebookSize;
    q.codeDim = c.codeDim;
    q.emaDecay = c.emaDecay;
    q.deadCodeThreshold = c.deadCodeThreshold;
    q.gumbelTemperature = c.gumbelTemperature;
    return q;
}

// [B, T, 1] float mask of the valid frames.
torch::Tensor frameMask(const torch::Tensor& frameLengths, int64_t frames, const torch::TensorOptions& options) {
    return (~paddingMask(frameLengths.to(options.device()), frames)).unsqueeze(2).to(options.dtype());
}

}  // namespace

MotionTokenizerImpl::MotionTokenizerImpl(TokenizerConfig config) : config_(std::move(config)) {
    config_.validate();
    encoder_ = register_module("encoder", MotionTokenizerEncoder(config_));
    decoder_ = register_module("decoder", MotionTokenizerDecoder(config_));
    quantizer_ = register_module("quantizer", MultiScaleQuantizer(quantizerOptions(config_)));
    initXavierNormal(*encoder_);
    initXavierNormal(*decoder_);
}

void MotionTokenizerImpl::checkInput(const torch::Tensor& features, const torch::Tensor& frameLengths) const {
    if (features.dim() != 3 || features.size(2) != config_.featureDim)
        throw errorAt(kTokenizerWhere, 0, "features must be [B, T, " + std::to_string(config_.featureDim) + "], got " +
                                     shapeString(features.sizes()));
    const int64_t frames = features.size(1);
    if (frames % config_.frameMultiple() != 0)
        throw errorAt(kTokenizerWhere, 0, "padded length " + std::to_string(frames) + " frames is not a multiple of " +
                                     std::to_string(config_.frameMultiple()));
    if (frameLengths.dim() != 1 || frameLengths.size(0) != features.size(0))
        throw errorAt(kTokenizerWhere, 0, "frame lengths must be [" + std::to_string(features.size(0)) + "], got " +
                                     shapeString(frameLengths.sizes()));
    if (frameLengths.numel() > 0 &&
        (frameLengths.min().item<int64_t>() < config_.downFactor() || frameLengths.max().item<int64_t>() > frames))
        throw errorAt(kTokenizerWhere, 0, "frame lengths must be in [" + std::to_string(config_.downFactor()) + ", " +
                                     std::to_string(frames) + "]");
}

TokenizerOutput MotionTokenizerImpl::forward(const torch::Tensor& features, const torch::Tensor& frameLengths) {
    checkInput(features, frameLengths);
    const auto lengths = frameLengths.to(features.device(), torch::kLong);
    const auto latents = encoder_(features.permute({0, 2, 1}), lengths);
    const auto latentLengths = torch::div(lengths, config_.downFactor(), "floor");
    auto q = quantizer_(latents, latentLengths);
    TokenizerOutput out;
    out.reconstruction = decoder_(q.quantized, latentLengths).permute({0, 2, 1}) *
                         frameMask(lengths, features.size(1), features.options());
    out.commitLoss = q.commitLoss;
    out.perplexity = q.perplexity;
    out.residualNorms = std::move(q.residualNorms);
    out.usedCodes = q.usedCodes;
    out.revivedCodes = q.revivedCodes;
    return out;
}

std::vector<torch::Tensor> MotionTokenizerImpl::encode(const torch::Tensor& features, const torch::Tensor& frameLengths) {
    checkInput(features, frameLengths);
    torch::NoGradGuard noGrad;
    const auto lengths = frameLengths.to(features.device(), torch::kLong);
    const auto latents = encoder_(features.permute({0, 2, 1}), lengths);
    return quantizer_->encode(latents, torch::div(lengths, config_.downFactor(), "floor"));
}

torch::Tensor MotionTokenizerImpl::decodeLatents(const torch::Tensor& latents, const torch::Tensor& frameLengths) {
    const int64_t frames = latents.size(2) * config_.downFactor();
    if (frameLengths.dim() != 1 || frameLengths.size(0) != latents.size(0))
        throw errorAt(kTokenizerWhere, 0, "frame lengths must be [" + std::to_string(latents.size(0)) + "], got " +
                                     shapeString(frameLengths.sizes()));
    const auto lengths = frameLengths.to(latents.device(), torch::kLong);
    if (lengths.numel() > 0 && (lengths.min().item<int64_t>() < config_.downFactor() || lengths.max().item<int64_t>() > frames))
        throw errorAt(kTokenizerWhere, 0, "frame lengths must be in [" + std::to_string(config_.downFactor()) + ", " +
                                     std::to_string(frames) + "] for these tokens");
    const auto latentLengths = torch::div(lengths, config_.downFactor(), "floor");
    const auto masked = latents * (~paddingMask(latentLengths, latents.size(2))).unsqueeze(1).to(latents.dtype());
    return decoder_(masked, latentLengths).permute({0, 2, 1}) * frameMask(lengths, frames, latents.options());
}

torch::Tensor MotionTokenizerImpl::decode(const std::vector<torch::Tensor>& tokens, const torch::Tensor& frameLengths) {
    torch::NoGradGuard noGrad;
    return decodeLatents(quantizer_->dequantize(tokens), frameLengths);
}

void MotionTokenizerImpl::save(const std::filesystem::path& path) const {
    saveModule(*this, path, {{"config", config_.toJson().dump()}});
}

void MotionTokenizerImpl::load(const std::filesystem::path& path) { loadModule(*this, path); }

torch::Tensor flattenTokens(const std::vector<torch::Tensor>& tokens, const TokenLayout& layout) {
    if (static_cast<int>(tokens.size()) != layout.scaleCount())
        throw errorAt(kTokenizerWhere, 0, "flattenTokens: " + std::to_string(tokens.size()) + " scales of tokens for a layout of " +
                                     std::to_string(layout.scaleCount()));
    std::vector<torch::Tensor> blocks;
    for (int i = 0; i < layout.scaleCount(); ++i) {
        const auto& t = tokens[i];
        if (t.dim() != 2 || t.size(1) > layout.slots(i))
            throw errorAt(kTokenizerWhere, 0, "flattenTokens: scale " + std::to_string(i) + " tokens " + shapeString(t.sizes()) +
                                         " exceed the layout's " + std::to_string(layout.slots(i)) + " slots");
        blocks.push_back(torch::constant_pad_nd(t.to(torch::kLong), {0, layout.slots(i) - t.size(1)}, -1));
    }
    return torch::cat(blocks, 1);
}

std::vector<torch::Tensor> splitTokens(const torch::Tensor& flat, const TokenLayout& layout, int latentSteps) {
    if (latentSteps < 0) latentSteps = layout.maxLatent;
    if (flat.dim() != 2 || flat.size(1) != layout.totalSlots())
        throw errorAt(kTokenizerWhere, 0, "splitTokens: expected [B, " + std::to_string(layout.totalSlots()) + "], got " +
                                     shapeString(flat.sizes()));
    if (latentSteps > layout.maxLatent)
        throw errorAt(kTokenizerWhere, 0, "splitTokens: " + std::to_string(latentSteps) + " latent steps exceed the layout's " +
                                     std::to_string(layout.maxLatent));
    std::vector<torch::Tensor> tokens;
    for (int i = 0; i < layout.scaleCount(); ++i) {
        if (latentSteps % layout.scales[i] != 0)
            throw errorAt(kTokenizerWhere, 0, "splitTokens: " + std::to_string(latentSteps) + " latent steps not divisible by scale " +
                                         std::to_string(layout.scales[i]));
        const int64_t first = layout.firstSlot(i);
        tokens.push_back(flat.slice(1, first, first + latentSteps / layout.scales[i]));
    }
    return tokens;
}

MotionTokenizer loadMotionTokenizer(const ModelDirectory& dir) {
    dir.require(ModelPart::MotionTokenizer);
    MotionTokenizer tokenizer(TokenizerConfig::fromJson(dir.section("tokenizer"), dir.configFile().string() + ": tokenizer"));
    tokenizer->load(dir.file(ModelPart::MotionTokenizer));
    tokenizer->eval();
    return tokenizer;
}

}  // namespace momask::model
