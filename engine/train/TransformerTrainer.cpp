#include "engine/train/TransformerTrainer.h"

#include <cmath>

#include "engine/model/ModelDirectory.h"
#include "engine/model/TensorIO.h"
#include "engine/train/TokenizerTrainer.h"
#include "engine/util/Error.h"

namespace momask::train {

namespace {

constexpr uint64_t kTransformerValidationSeed = 0x7A11DA7Eull, kReplaySeed = 0x2E9E1A75ull;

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
                                       ReplayClips replay, CropSets crops)
    : transformer_(nullptr),
      tokenizer_(frozen(std::move(tokenizer))),
      textEncoder_(std::move(textEncoder)),
      train_(data.train, tokenizerBatcherOptions(tokenizer_->config(), options, options.seed), "train"),
      val_(data.val, tokenizerBatcherOptions(tokenizer_->config(), options, options.seed ^ kTransformerValidationSeed), "val"),
      batchSize_(options.batchSize),
      validationBatches_(options.validationBatches),
      crops_(crops),
      validationSeed_(options.seed ^ kTransformerValidationSeed) {
    if ((crops.train == nullptr) != (crops.val == nullptr)) throw Error("transformer trainer: give both train and val crops, or neither");
    if (crops.train && replay.clips) throw Error("transformer trainer: replay is not available with token crops");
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

TokenBatch TransformerTrainer::tokensOf(const MotionBatch& batch) {
    const model::TokenizerConfig& t = tokenizer_->config();
    TokenBatch out;
    out.tokens = model::flattenTokens(tokenizer_->encode(batch.features, batch.lengths), transformer_->config().layout);
    out.latentLengths = torch::div(batch.lengths, t.downFactor(), "floor");
    out.captions = batch.captions;
    return out;
}

model::TrainingLoss TransformerTrainer::lossOf(const TokenBatch& batch, torch::Generator& generator, bool withText) {
    const model::TextFeatures text = textEncoder_->encode(batch.captions);
    const torch::Tensor features = withText ? text.features : torch::zeros_like(text.features);
    return transformer_->trainingLoss(batch.tokens, batch.latentLengths, features, text.padding, generator);
}

TokenBatch TransformerTrainer::validationBatch(int index) {
    return crops_.val ? crops_.val->batch(index, batchSize_) : tokensOf(val_.batch(index, batchSize_));
}

StepLoss TransformerTrainer::trainStep(int64_t step, uint64_t stepSeed, const BatchShard& shard) {
    const auto rows = [&](auto&& global, int perRank) { return shardOf(global, shard.firstRow(perRank), perRank); };
    if (crops_.train) {
        // The crops' tokens are at hand for the whole global batch: its corruption is drawn whole, from
        // the seed every rank shares, so a rank's loss does not depend on how many ranks share the batch
        // (MaskedTransformer::trainingLoss).
        torch::Generator generator = at::detail::createCPUGenerator(shard.batchSeed);
        const TokenBatch global = crops_.train->batch(step, shard.globalRows(batchSize_));
        const model::BatchRows mine{shard.firstRow(batchSize_), batchSize_};
        const model::TextFeatures text = textEncoder_->encode(shardRows(global.captions, mine.first, mine.count, "captions"));
        const model::TrainingLoss loss =
            transformer_->trainingLoss(global.tokens, global.latentLengths, text.features, text.padding, generator, mine);
        return {loss.loss, {{"accuracy", loss.accuracy}}};
    }
    // Clips are encoded by the tokenizer rank by rank, so each rank corrupts its own rows.
    torch::Generator generator = at::detail::createCPUGenerator(stepSeed);
    const int trainRows = batchSize_ - replayRows_;
    const TokenBatch batch =
        replay_ ? tokensOf(joinBatches(rows(train_.batch(step, shard.globalRows(trainRows)), trainRows),
                                       rows(replay_->batch(step, shard.globalRows(replayRows_)), replayRows_)))
                : tokensOf(rows(train_.batch(step, shard.globalRows(batchSize_)), batchSize_));
    const model::TrainingLoss loss = lossOf(batch, generator);
    return {loss.loss, {{"accuracy", loss.accuracy}}};
}

Validation TransformerTrainer::validate() {
    double loss = 0.0, lossWithoutText = 0.0, accuracy = 0.0;
    for (int i = 0; i < validationBatches_; ++i) {
        const TokenBatch batch = validationBatch(i);
        const uint64_t seed = validationSeed_ + static_cast<uint64_t>(i);
        torch::Generator generator = at::detail::createCPUGenerator(seed), same = at::detail::createCPUGenerator(seed);
        const model::TrainingLoss l = lossOf(batch, generator);
        loss += l.loss.item<double>();
        accuracy += l.accuracy;
        lossWithoutText += lossOf(batch, same, false).loss.item<double>();
    }
    Validation v;
    v.loss = loss / validationBatches_;
    v.metrics = {{"accuracy", accuracy / validationBatches_},
                 {"loss_without_text", lossWithoutText / validationBatches_},
                 {"text_gap", (lossWithoutText - loss) / validationBatches_}};
    return v;
}

Validation validateSavedTransformer(const std::filesystem::path& modelDir, const FeatureClips& clips,
                                    const TrainingOptions& options) {
    const model::ModelDirectory dir(modelDir);
    TrainingData data;
    data.train = clips;
    data.val = clips;
    TransformerTrainer trainer(model::transformerConfigFromJson(dir.section("transformer"), dir.configFile().string() + ": transformer"),
                               model::loadMotionTokenizer(dir), model::TextEncoder(model::TextEncoderImpl::load(modelDir)), data,
                               options);
    model::loadModule(*trainer.transformer(), dir.file(model::ModelPart::Transformer));
    for (auto& module : trainer.modules()) module.second->eval();
    torch::NoGradGuard noGrad;
    return trainer.validate();
}

}  // namespace momask::train
