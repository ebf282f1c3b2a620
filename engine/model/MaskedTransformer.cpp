#include "engine/model/MaskedTransformer.h"

#include <cmath>
#include <string>

#include "engine/model/SlotMask.h"
#include "engine/model/TokenCorruption.h"
#include "engine/util/Error.h"

namespace momask::model {

namespace {

constexpr double kInitStd = 0.02;
constexpr double kHeadLayerNormEps = 1e-12;

std::string shapeOf(const torch::Tensor& t) {
    std::string s = "[";
    for (int64_t i = 0; i < t.dim(); ++i) s += (i ? ", " : "") + std::to_string(t.size(i));
    return s + "]";
}

}  // namespace

TextContext TextContext::slice(int64_t start, int64_t count) const {
    TextContext part{
        embedded.narrow(0, start, count), padding.narrow(0, start, count), keyBias.narrow(0, start, count), {}};
    for (const KeyValue& kv : layerKeysValues) {
        part.layerKeysValues.push_back({kv.keys.narrow(0, start, count), kv.values.narrow(0, start, count)});
    }
    return part;
}

MaskedTransformerImpl::MaskedTransformerImpl(TransformerConfig config) : config_(std::move(config)) {
    config_.validate();
    const int64_t d = config_.modelDim;
    token_emb = register_module("token_emb", torch::nn::Embedding(config_.vocabularySize(), config_.tokenEmbeddingDim));
    token_proj = register_module("token_proj", torch::nn::Linear(config_.tokenEmbeddingDim, d));
    cond_emb = register_module("cond_emb", torch::nn::Linear(config_.textDim, d));
    layers = register_module("layers", torch::nn::ModuleList());
    for (int i = 0; i < config_.layers; ++i) {
        if (config_.fuseMode == FuseMode::CrossAttention) {
            decoderLayers_.emplace_back(d, config_.heads, config_.feedForwardDim, config_.dropout);
            layers->push_back(decoderLayers_.back());
        } else {
            encoderLayers_.emplace_back(d, config_.heads, config_.feedForwardDim, config_.dropout);
            layers->push_back(encoderLayers_.back());
        }
    }
    head_dense = register_module("head_dense", torch::nn::Linear(d, d));
    head_norm =
        register_module("head_norm", torch::nn::LayerNorm(torch::nn::LayerNormOptions({d}).eps(kHeadLayerNormEps)));
    head_out = register_module("head_out", torch::nn::Linear(d, config_.codebookSize));
    position_encoding = register_buffer("position_encoding", sinusoidalTable(config_.maxPositions, d));
    if (config_.slotPositions == SlotPositions::TimeAligned) {
        const TokenLayout& layout = config_.layout;
        std::vector<float> times;
        std::vector<int64_t> scales;
        for (int slot = 0; slot < layout.totalSlots(); ++slot) {
            times.push_back(static_cast<float>(layout.slotTime(slot)));
            scales.push_back(layout.scaleOf(slot));
        }
        slot_time_encoding = register_buffer("slot_time_encoding", sinusoidalRows(torch::tensor(times), d));
        slot_scale = register_buffer("slot_scale", torch::tensor(scales, torch::kInt64));
        scale_emb = register_module("scale_emb", torch::nn::Embedding(layout.scaleCount(), d));
    }
    initWeights();
}

void MaskedTransformerImpl::initWeights() {
    torch::NoGradGuard noGrad;
    for (const auto& module : modules(/*include_self=*/false)) {
        if (auto* linear = module->as<torch::nn::Linear>()) {
            torch::nn::init::normal_(linear->weight, 0.0, kInitStd);
            if (linear->bias.defined()) torch::nn::init::zeros_(linear->bias);
        } else if (auto* embedding = module->as<torch::nn::Embedding>()) {
            const bool tokens = embedding == token_emb.get();
            torch::nn::init::normal_(embedding->weight, 0.0, tokens ? config_.tokenInitStd : kInitStd);
        }
    }
}

TextContext MaskedTransformerImpl::encodeText(const torch::Tensor& textFeatures, const torch::Tensor& textPadding) {
    if (textFeatures.dim() != 3 || textFeatures.size(2) != config_.textDim) {
        throw Error("text features: expected [B, L, " + std::to_string(config_.textDim) + "], got " +
                    shapeOf(textFeatures));
    }
    if (textPadding.dim() != 2 || textPadding.size(0) != textFeatures.size(0) ||
        textPadding.size(1) != textFeatures.size(1) || textPadding.scalar_type() != torch::kBool) {
        throw Error("text padding: expected bool " + shapeOf(textFeatures.select(2, 0)) + ", got " +
                    shapeOf(textPadding));
    }
    const torch::Tensor real = textPadding.logical_not();
    if (!real.any(1).all().item<bool>()) throw Error("text padding: a sample has no real text token");
    // Keep columns up to the last one that is real in some sample.
    const int64_t length = real.any(0).nonzero().max().item<int64_t>() + 1;
    if (length > config_.maxPositions) {
        throw Error("text: " + std::to_string(length) + " tokens exceed max_positions " +
                    std::to_string(config_.maxPositions));
    }
    TextContext text;
    text.padding = textPadding.narrow(1, 0, length);
    text.keyBias = keyPaddingBias(text.padding);
    text.embedded = torch::dropout(cond_emb(textFeatures.narrow(1, 0, length)) + position_encoding.narrow(0, 0, length),
                                   config_.dropout, is_training());
    for (const DecoderLayer& layer : decoderLayers_) {
        text.layerKeysValues.push_back(layer->multihead_attn->projectKeyValues(text.embedded));
    }
    return text;
}

TextContext MaskedTransformerImpl::encodeGuidedText(const torch::Tensor& textFeatures,
                                                    const torch::Tensor& textPadding) {
    return encodeText(torch::cat({torch::zeros_like(textFeatures), textFeatures}),
                      torch::cat({textPadding, textPadding}));
}

void MaskedTransformerImpl::checkTokens(const torch::Tensor& tokens) const {
    const int64_t slots = config_.layout.totalSlots();
    if (tokens.dim() != 2 || tokens.size(1) != slots || tokens.scalar_type() != torch::kInt64) {
        throw Error("tokens: expected int64 [B, " + std::to_string(slots) + "], got " + shapeOf(tokens));
    }
    if (tokens.numel() > 0 && (tokens.min().item<int64_t>() < 0 || tokens.max().item<int64_t>() > config_.padId())) {
        throw Error("tokens: ids must be in [0, " + std::to_string(config_.padId()) + "]");
    }
}

torch::Tensor MaskedTransformerImpl::occupiedSlots(const torch::Tensor& tokens) const {
    const TokenLayout& layout = config_.layout;
    // Per slot: occupied by some sample; then per block the extent up to the last occupied slot.
    const torch::Tensor occupied = tokens.ne(config_.padId()).any(0).cpu();
    std::vector<torch::Tensor> ranges;
    bool all = true;
    for (int i = 0; i < layout.scaleCount(); ++i) {
        const torch::Tensor block = occupied.narrow(0, layout.firstSlot(i), layout.slots(i));
        const int64_t extent = block.any().item<bool>() ? block.nonzero().max().item<int64_t>() + 1 : 0;
        all = all && extent == layout.slots(i);
        ranges.push_back(torch::arange(layout.firstSlot(i), layout.firstSlot(i) + extent, torch::kInt64));
    }
    return all ? torch::Tensor() : torch::cat(ranges).to(tokens.device());
}

torch::Tensor MaskedTransformerImpl::hidden(const torch::Tensor& tokens, const torch::Tensor& slots,
                                            const TextContext& text) {
    if (text.batch() != tokens.size(0)) {
        throw Error("text context has batch " + std::to_string(text.batch()) + ", tokens " +
                    std::to_string(tokens.size(0)));
    }
    const int64_t count = tokens.size(1);
    const torch::Tensor pe = slotEncoding(slots, count);
    torch::Tensor x = torch::dropout(token_proj(token_emb(tokens)) + pe, config_.dropout, is_training());
    const torch::Tensor slotPadding = tokens == config_.padId();
    if (config_.fuseMode == FuseMode::CrossAttention) {
        const torch::Tensor slotBias = keyPaddingBias(slotPadding);
        for (size_t i = 0; i < decoderLayers_.size(); ++i) {
            x = decoderLayers_[i]->forward(x, slotBias, text.layerKeysValues[i], text.keyBias);
        }
        return x;
    }
    const int64_t textLength = text.embedded.size(1);
    x = torch::cat({text.embedded, x}, 1);
    const torch::Tensor bias = keyPaddingBias(torch::cat({text.padding, slotPadding}, 1));
    for (EncoderLayer& layer : encoderLayers_) x = layer->forward(x, bias);
    return x.narrow(1, textLength, count);
}

torch::Tensor MaskedTransformerImpl::slotEncoding(const torch::Tensor& slots, int64_t count) {
    const auto rows = [&](const torch::Tensor& table) {
        return slots.defined() ? table.index_select(0, slots) : table.narrow(0, 0, count);
    };
    if (config_.slotPositions == SlotPositions::SlotIndex) return rows(position_encoding);
    return rows(slot_time_encoding) + scale_emb(rows(slot_scale));
}

torch::Tensor MaskedTransformerImpl::head(const torch::Tensor& h) {
    return head_out(head_norm(torch::gelu(head_dense(h))));
}

torch::Tensor MaskedTransformerImpl::logits(const torch::Tensor& tokens, const TextContext& text) {
    checkTokens(tokens);
    const torch::Tensor slots = occupiedSlots(tokens);
    if (!slots.defined()) return head(hidden(tokens, slots, text));
    const torch::Tensor occupied = head(hidden(tokens.index_select(1, slots), slots, text));
    return torch::zeros({tokens.size(0), tokens.size(1), config_.codebookSize}, occupied.options())
        .index_copy(1, slots, occupied);
}

torch::Tensor MaskedTransformerImpl::guidedLogits(const torch::Tensor& tokens, const TextContext& guidedText,
                                                  double scale) {
    const int64_t batch = tokens.size(0);
    if (guidedText.batch() != 2 * batch) {
        throw Error("guided text context has batch " + std::to_string(guidedText.batch()) + ", expected 2 x " +
                    std::to_string(batch));
    }
    if (scale == 1.0) return logits(tokens, guidedText.slice(batch, batch));
    const torch::Tensor both = logits(torch::cat({tokens, tokens}), guidedText);
    return torch::lerp(both.narrow(0, 0, batch), both.narrow(0, batch, batch), scale);
}

torch::Tensor MaskedTransformerImpl::forward(const torch::Tensor& tokens, const torch::Tensor& textFeatures,
                                             const torch::Tensor& textPadding) {
    return logits(tokens, encodeText(textFeatures, textPadding));
}

TrainingLoss MaskedTransformerImpl::trainingLoss(const torch::Tensor& tokens, const torch::Tensor& latentLengths,
                                                 const torch::Tensor& textFeatures, const torch::Tensor& textPadding,
                                                 torch::Generator& generator, BatchRows rows) {
    if (tokens.dim() != 2 || tokens.size(1) != config_.layout.totalSlots()) {
        throw Error("tokens: expected int64 [B, " + std::to_string(config_.layout.totalSlots()) + "], got " + shapeOf(tokens));
    }
    if (latentLengths.dim() != 1 || latentLengths.size(0) != tokens.size(0)) {
        throw Error("latent lengths: expected [" + std::to_string(tokens.size(0)) + "], got " + shapeOf(latentLengths));
    }
    const torch::Tensor valid = validSlotMask(config_.layout, latentLengths).to(tokens.device());
    const torch::Tensor targets = tokens.masked_fill(valid.logical_not(), config_.padId());
    checkTokens(targets);
    if (targets.masked_select(valid).ge(config_.codebookSize).any().item<bool>()) {
        throw Error("tokens: a valid slot holds MASK or PAD instead of a code");
    }
    const int64_t batch = tokens.size(0);
    if (rows.count < 0) rows.count = batch;
    if (rows.first < 0 || rows.count <= 0 || rows.first + rows.count > batch) {
        throw Error("training rows [" + std::to_string(rows.first) + ", " + std::to_string(rows.first + rows.count) +
                    ") of a batch of " + std::to_string(batch));
    }
    const CorruptedTokens all =
        corruptTokens(targets, valid, config_.codebookSize, config_.corruption, generator, &config_.layout);
    const int64_t batchMasked = all.maskSet.sum().item<int64_t>();
    const torch::Tensor mine = targets.narrow(0, rows.first, rows.count);
    const torch::Tensor inputs = all.inputs.narrow(0, rows.first, rows.count);
    const torch::Tensor keep =
        all.dropCondition.narrow(0, rows.first, rows.count).logical_not().to(textFeatures.dtype()).view({-1, 1, 1});
    const TextContext text = encodeText(textFeatures * keep, textPadding);
    const torch::Tensor slots = occupiedSlots(mine);
    const bool compact = slots.defined();
    const torch::Tensor fullMask = all.maskSet.narrow(0, rows.first, rows.count);
    const torch::Tensor h = hidden(compact ? inputs.index_select(1, slots) : inputs, slots, text);
    const torch::Tensor maskSet = compact ? fullMask.index_select(1, slots) : fullMask;

    // The head runs on the mask set only: the loss never looks at the other slots.
    const torch::Tensor maskedLogits = head(h.index({maskSet}));  // [|M rows|, K]
    const torch::Tensor labels = mine.index({fullMask});          // same row-major order
    TrainingLoss result;
    result.maskedSlots = labels.size(0);
    const double share = static_cast<double>(std::max<int64_t>(batchMasked, 1)) * static_cast<double>(rows.count) /
                         static_cast<double>(batch);
    result.loss = torch::nn::functional::cross_entropy(
                      maskedLogits, labels, torch::nn::functional::CrossEntropyFuncOptions().reduction(torch::kSum)) /
                  share;
    if (result.maskedSlots > 0) {
        torch::NoGradGuard noGrad;
        result.accuracy = maskedLogits.argmax(-1).eq(labels).to(torch::kFloat64).mean().item<double>();
    }
    return result;
}

int64_t parameterCount(const torch::nn::Module& module) {
    int64_t count = 0;
    for (const auto& p : module.parameters()) count += p.numel();
    return count;
}

}  // namespace momask::model
