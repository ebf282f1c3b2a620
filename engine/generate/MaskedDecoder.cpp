#include "engine/generate/MaskedDecoder.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "engine/model/EvalModeScope.h"
#include "engine/model/MaskingSchedule.h"
#include "engine/model/SlotMask.h"
#include "engine/util/Error.h"

namespace momask::generate {

namespace {

// Score of a slot that must never be re-masked (fixed, kept or PAD); confidences are <= 1.
constexpr double kFixedScore = 1e5;

// Gumbel(0, 1) noise of the given shape: -log(-log(u)), logs clamped at 1e-20 (spec §6).
torch::Tensor gumbelNoise(torch::IntArrayRef shape, torch::Generator& generator) {
    const torch::Tensor u = torch::rand(shape, generator, torch::kFloat32);
    return -torch::log(torch::clamp_min(-torch::log(torch::clamp_min(u, 1e-20)), 1e-20));
}

// [1, S] float64 ranking of DecodeOptions::timeOrder: -slotTime, a coarser scale ahead at equal times
// (ranks < 0 > -kFixedScore: higher = fixed first).
torch::Tensor earliestFirst(const model::TokenLayout& layout) {
    std::vector<double> rank(static_cast<size_t>(layout.totalSlots()));
    for (int slot = 0; slot < layout.totalSlots(); ++slot) {
        rank[static_cast<size_t>(slot)] = -layout.slotTime(slot) - 1e-3 * layout.scaleOf(slot) - 1.0;
    }
    return torch::tensor(rank, torch::kFloat64).unsqueeze(0);
}

std::shared_ptr<const GenerationProgress> snapshot(const model::TokenLayout& layout, const torch::Tensor& tokens,
                                                   const torch::Tensor& fixed, const torch::Tensor& valid, int step,
                                                   int steps) {
    auto progress = std::make_shared<GenerationProgress>();
    progress->step = step;
    progress->steps = steps;
    const torch::Tensor shown = tokens.masked_fill(fixed.logical_not(), -1).to(torch::kInt32).contiguous();
    const std::vector<torch::Tensor> shownBlocks = model::splitByScale(layout, shown);
    const std::vector<torch::Tensor> validBlocks = model::splitByScale(layout, valid);
    for (int64_t b = 0; b < tokens.size(0); ++b) {
        PromptProgress prompt;
        for (int i = 0; i < layout.scaleCount(); ++i) {
            const int64_t count = validBlocks[static_cast<size_t>(i)][b].sum().item<int64_t>();
            const torch::Tensor codes = shownBlocks[static_cast<size_t>(i)][b].narrow(0, 0, count).contiguous();
            std::vector<int32_t> values(codes.data_ptr<int32_t>(), codes.data_ptr<int32_t>() + count);
            int64_t fixedCount = 0;
            for (int32_t code : values) fixedCount += code >= 0 ? 1 : 0;
            prompt.scaleFraction.push_back(count == 0 ? 1.0
                                                      : static_cast<double>(fixedCount) / static_cast<double>(count));
            prompt.scaleTokens.push_back(std::move(values));
        }
        progress->prompts.push_back(std::move(prompt));
    }
    return progress;
}

}  // namespace

MaskedDecoder::MaskedDecoder(model::MaskedTransformer model, DecodeOptions options)
    : model_(std::move(model)), options_(options) {
    options_.validate();
}

DecodeResult MaskedDecoder::decode(const DecodeRequest& request, const ProgressCallback& onStep,
                                   const std::atomic<bool>* cancel) {
    const model::TransformerConfig& config = model_->config();
    const model::TokenLayout& layout = config.layout;
    const int64_t codebook = config.codebookSize;
    const int64_t slots = layout.totalSlots();

    model::EvalModeScope evalMode(*model_);
    DecodeResult result;
    {
        torch::InferenceMode inference;
        const torch::Device device = model_->parameters().front().device();

        if (request.latentLengths.dim() != 1 || request.latentLengths.size(0) != request.textFeatures.size(0)) {
            throw Error("decode: latent lengths must be [B] with B = text batch " +
                        std::to_string(request.textFeatures.size(0)));
        }
        const int64_t batch = request.latentLengths.size(0);
        if (request.latentLengths.numel() > 0 && request.latentLengths.min().item<int64_t>() < 1) {
            throw Error("decode: every latent length must be >= 1");
        }
        const torch::Tensor valid = model::validSlotMask(layout, request.latentLengths).cpu();
        torch::Tensor keep = torch::zeros({batch, slots}, torch::kBool);
        torch::Tensor tokens = torch::full({batch, slots}, config.maskId(), torch::kInt64);
        tokens.masked_fill_(valid.logical_not(), config.padId());
        if (request.keepMask.defined()) {
            if (!request.keepTokens.defined() || request.keepMask.sizes() != tokens.sizes() ||
                request.keepTokens.sizes() != tokens.sizes() || request.keepMask.scalar_type() != torch::kBool) {
                throw Error("decode: keepMask (bool) and keepTokens (int64) must both be [B, " + std::to_string(slots) +
                            "]");
            }
            keep = request.keepMask.cpu();
            const torch::Tensor given = request.keepTokens.cpu().to(torch::kInt64);
            if (keep.logical_and(valid.logical_not()).any().item<bool>()) {
                throw Error("decode: keepMask marks a slot beyond the motion's length");
            }
            const torch::Tensor keptCodes = given.masked_select(keep);
            if (keptCodes.numel() > 0 &&
                (keptCodes.min().item<int64_t>() < 0 || keptCodes.max().item<int64_t>() >= codebook)) {
                throw Error("decode: keepTokens must hold codes in [0, " + std::to_string(codebook) +
                            ") on kept slots");
            }
            tokens = torch::where(keep, given, tokens);
        }
        const int scales = options_.scales > 0 ? std::min(options_.scales, layout.scaleCount()) : layout.scaleCount();
        const torch::Tensor slotScale = model::slotScaleIndex(layout).unsqueeze(0);
        const torch::Tensor freeSlots = valid.logical_and(keep.logical_not()).logical_and(slotScale < scales);

        model::TextContext text =
            model_->encodeGuidedText(request.textFeatures.to(device), request.textPadding.to(device));
        torch::Generator generator = at::detail::createCPUGenerator(options_.seed);
        const std::vector<double> times = model::decodingTimes(options_.steps);
        const int64_t topK = topKCodes(options_.topKRatio, codebook);
        const torch::Tensor timeRank = earliestFirst(layout);
        const int stages = options_.coarseToFine ? scales : 1;
        const int totalSteps = stages * options_.steps;

        torch::Tensor remask = torch::zeros_like(valid);
        torch::Tensor pending = freeSlots;  // free slots of the stages after the current one: MASK until their turn
        for (int stage = 0; stage < stages && result.status == DecodeStatus::Completed; ++stage) {
            const torch::Tensor stageSlots = options_.coarseToFine ? freeSlots.logical_and(slotScale == stage) : freeSlots;
            pending = pending.logical_and(stageSlots.logical_not());
            const torch::Tensor freeCount = stageSlots.sum(1);  // Nv [B] of this stage
            remask = stageSlots;  // t = 0: k = Nv, every free slot of the stage
            for (int step = 0; step < options_.steps; ++step) {
                if (cancel != nullptr && cancel->load()) {
                    result.status = DecodeStatus::Cancelled;
                    break;
                }
                tokens.masked_fill_(remask, config.maskId());
                const torch::Tensor logits = model_->guidedLogits(tokens.to(device), text, options_.guidanceScale).cpu();

                const auto [topValues, topIndices] = logits.topk(topK, -1);  // [B, S, topK]
                const torch::Tensor choice =
                    (topValues / options_.temperature + gumbelNoise(topValues.sizes(), generator)).argmax(-1, true);
                const torch::Tensor prediction = topIndices.gather(-1, choice).squeeze(-1);
                const torch::Tensor confidence =
                    torch::exp(topValues.gather(-1, choice).squeeze(-1) - logits.logsumexp(-1));  // softmax at prediction

                tokens = torch::where(remask, prediction, tokens);
                if (step + 1 < options_.steps) {
                    const double noise = options_.choiceTemperature * (1.0 - times[static_cast<size_t>(step + 1)]);
                    torch::Tensor rank = options_.timeOrder
                                             ? timeRank.expand(confidence.sizes())
                                             : torch::log(torch::clamp_min(confidence.to(torch::kFloat64), 1e-30));
                    if (!options_.timeOrder && noise > 0.0)
                        rank = rank + noise * gumbelNoise(rank.sizes(), generator).to(torch::kFloat64);
                    const torch::Tensor score = torch::where(remask, rank, torch::full_like(rank, kFixedScore));
                    const torch::Tensor k =
                        model::maskCounts(torch::tensor(times[static_cast<size_t>(step + 1)], torch::kFloat64), freeCount);
                    remask = score.argsort(int64_t{1}).argsort(int64_t{1}) < k.unsqueeze(1);
                } else {
                    remask = torch::zeros_like(valid);
                }
                result.stepsCompleted += 1;
                if (onStep) {
                    const torch::Tensor fixed = valid.logical_and(remask.logical_or(pending).logical_not());
                    onStep(snapshot(layout, tokens, fixed, valid, result.stepsCompleted - 1, totalSteps));
                }
            }
        }
        // Slots due for re-masking after a cancelled step are not fixed: report them as MASK (the later
        // stages' slots are MASK still).
        remask = remask.logical_or(pending);
        result.tokens = tokens.masked_fill(remask, config.maskId());
    }
    result.tokens = result.tokens.clone();  // a normal tensor again, usable outside InferenceMode
    return result;
}

}  // namespace momask::generate
