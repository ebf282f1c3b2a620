#include "engine/train/TransformerTrainer.h"

#include <cmath>

#include "engine/train/TokenizerTrainer.h"
#include "engine/util/Error.h"

namespace momask::train {

namespace {

constexpr uint64_t kValidationSeed = 0x7A11DA7Eull, kReplaySeed = 0x2E9E1A75ull;

void requireMatch(bool same, const std::string& field, const std::string& what) {
    if (!same) throw Error("transformer config: field '" + field + "': must equal " + what);
}

model::MotionTokenizer frozen(model::MotionTokenizer tokenizer) {
    tokenizer->eval();
    for (auto& p : tokenizer->parameters()) p.set_requires_grad(false);
    return tokenizer;
}

}  // namespace

TransformerTrainer::TransformerTrainer(const model::TransformerConfig& config, model::MotionTokenizer tokenizer,
                                       model::TextEncoder textEncoder, const TrainingData& data, const TrainingOptions& options,
                                       ReplayClips replay)
    : transformer_(nullptr),
      tokenizer_(frozen(std::move(tokenizer))),
      textEncoder_(std::move(textEncoder)),
      train_(data.train, tokenizerBatcherOptions(tokenizer_->config(), options, options.seed), "train"),
      val_(data.val, tokenizerBatcherOptions(tokenizer_->config(), options, options.seed ^ kValidationSeed), "val"),
      batchSize_(options.batchSize),
      validationBatches_(options.validationBatches),
      validationSeed_(options.seed ^ kValidationSeed) {
    const model::TokenizerConfig& t = tokenizer_->config();
    requireMatch(config.layout.scales == t.scales, "scales", "the tokenizer's scales");
    requireMatch(config.layout.maxLatent == t.layout().maxLatent, "max_latent",
                 "the tokenizer's maxFrames / 2^downSampling = " + std::to_string(t.layout().maxLatent));
    requireMatch(config.codebookSize == t.codebookSize, "codebook_size",
                 "the tokenizer's codebookSize " + std::to_string(t.codebookSize));
    requireMatch(config.textDim == textEncoder_->featureDim(), "text_dim",
                 "the text encoder's width " + std::to_string(textEncoder_->featureDim()));
    transformer_ = model::MaskedTransformer(config);
    if (replay.clips) {
        if (!(replay.share >= 0.0 && replay.share < 1.0))
            throw Error("replay share " + std::to_string(replay.share) + ": must be in [0, 1)");
        replayRows_ = std::min(batchSize_ - 1, static_cast<int>(std::lround(replay.share * batchSize_)));
        if (replayRows_ > 0)
            replay_.emplace(*replay.clips, tokenizerBatcherOptions(t, options, options.seed ^ kReplaySeed), "replay");
    }
}

std::vector<NamedModule> TransformerTrainer::modules() {
    std::vector<NamedModule> m = {{"transformer", transformer_.ptr()}};
    if (!textEncoder_->config().frozen) m.emplace_back("text_encoder", textEncoder_.ptr());
    return m;
}

std::vector<torch::Tensor> TransformerTrainer::parameters() {
    std::vector<torch::Tensor> p = transformer_->parameters();
    if (!textEncoder_->config().frozen)
        for (const torch::Tensor& t : textEncoder_->parameters()) p.push_back(t);
    return p;
}

nlohmann::json TransformerTrainer::config() const {
    return {{"transformer", model::toJson(transformer_->config())}, {"text_encoder", textEncoder_->config().toJson()}};
}

std::pair<torch::Tensor, torch::Tensor> TransformerTrainer::tokensOf(const MotionBatch& batch) {
    const model::TokenizerConfig& t = tokenizer_->config();
    const torch::Tensor tokens = model::flattenTokens(tokenizer_->encode(batch.features, batch.lengths), transformer_->config().layout);
    return {tokens, torch::div(batch.lengths, t.downFactor(), "floor")};
}

model::TrainingLoss TransformerTrainer::lossOf(const MotionBatch& batch, torch::Generator& generator) {
    const auto [tokens, latentLengths] = tokensOf(batch);
    const model::TextFeatures text = textEncoder_->encode(batch.captions);
    return transformer_->trainingLoss(tokens, latentLengths, text.features, text.padding, generator);
}

StepLoss TransformerTrainer::trainStep(int64_t step, uint64_t stepSeed) {
    torch::Generator generator = at::detail::createCPUGenerator(stepSeed);
    const MotionBatch batch = replay_ ? joinBatches(train_.batch(step, batchSize_ - replayRows_), replay_->batch(step, replayRows_))
                                      : train_.batch(step, batchSize_);
    const model::TrainingLoss loss = lossOf(batch, generator);
    return {loss.loss, {{"accuracy", loss.accuracy}}};
}

Validation TransformerTrainer::validate() {
    double loss = 0.0, accuracy = 0.0;
    for (int i = 0; i < validationBatches_; ++i) {
        torch::Generator generator = at::detail::createCPUGenerator(validationSeed_ + static_cast<uint64_t>(i));
        const model::TrainingLoss l = lossOf(val_.batch(i, batchSize_), generator);
        loss += l.loss.item<double>();
        accuracy += l.accuracy;
    }
    Validation v;
    v.loss = loss / validationBatches_;
    v.metrics = {{"accuracy", accuracy / validationBatches_}};
    return v;
}

}  // namespace momask::train
