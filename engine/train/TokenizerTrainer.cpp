#include "engine/train/TokenizerTrainer.h"

#include <algorithm>

#include "engine/data/Clip.h"
#include "engine/features/RoundTrip.h"

namespace momask::train {

namespace {

constexpr uint64_t kTokenizerValidationSeed = 0x5EED0FA1ull;

}  // namespace

BatcherOptions tokenizerBatcherOptions(const model::TokenizerConfig& config, const TrainingOptions& options, uint64_t seed) {
    BatcherOptions b;
    b.maxFrames = config.maxFrames;
    b.frameUnit = config.frameMultiple();
    b.minFrames = std::min((options.minFrames + b.frameUnit - 1) / b.frameUnit * b.frameUnit, b.maxFrames);
    b.seed = seed;
    return b;
}

TokenizerTrainer::TokenizerTrainer(const model::TokenizerConfig& config, const TrainingData& data,
                                   const features::FeatureCodec& codec, const TrainingOptions& options)
    : data_(data),
      codec_(codec),
      tokenizer_(config),
      loss_(config),
      train_(data.train, tokenizerBatcherOptions(config, options, options.seed), "train"),
      val_(data.val, tokenizerBatcherOptions(config, options, options.seed ^ kTokenizerValidationSeed), "val"),
      batchSize_(options.batchSize),
      validationBatches_(options.validationBatches) {}

StepLoss TokenizerTrainer::trainStep(int64_t step, uint64_t, const BatchShard& shard) {
    const MotionBatch batch = shardOf(train_.batch(step, shard.globalRows(batchSize_)), shard.firstRow(batchSize_), batchSize_);
    const model::TokenizerOutput out = tokenizer_->forward(batch.features, batch.lengths);
    const model::TokenizerLossTerms terms = loss_(out.reconstruction, batch.features, batch.lengths, out.commitLoss);
    StepLoss result;
    result.loss = terms.total;
    result.metrics = {{"recon", terms.all.item<double>()},
                      {"root", terms.root.item<double>()},
                      {"essential", terms.essential.item<double>()},
                      {"commit", terms.commit.item<double>()},
                      {"perplexity", out.perplexity.item<double>()},
                      {"used_codes", static_cast<double>(out.usedCodes)},
                      {"revived_codes", static_cast<double>(out.revivedCodes)}};
    return result;
}

double TokenizerTrainer::positionErrorCm(const torch::Tensor& reconstruction, const torch::Tensor& target,
                                         const torch::Tensor& lengths) const {
    double sum = 0.0;
    for (int64_t b = 0; b < target.size(0); ++b) {
        const int64_t m = lengths[b].item<int64_t>();
        const motion::Motion truth = decodeNormalisedRows(target[b].narrow(0, 0, m), data_.stats, codec_);
        const motion::Motion guess = decodeNormalisedRows(reconstruction[b].narrow(0, 0, m), data_.stats, codec_);
        sum += features::comparePositions(truth, guess).meanCm;
    }
    return sum / static_cast<double>(target.size(0));
}

Validation TokenizerTrainer::validate() {
    Validation v;
    double loss = 0.0, recon = 0.0, commit = 0.0, perplexity = 0.0, used = 0.0, mpjpe = 0.0;
    for (int i = 0; i < validationBatches_; ++i) {
        const MotionBatch batch = val_.batch(i, batchSize_);
        const model::TokenizerOutput out = tokenizer_->forward(batch.features, batch.lengths);
        const model::TokenizerLossTerms terms = loss_(out.reconstruction, batch.features, batch.lengths, out.commitLoss);
        loss += terms.total.item<double>();
        recon += terms.all.item<double>();
        commit += terms.commit.item<double>();
        perplexity += out.perplexity.item<double>();
        used += static_cast<double>(out.usedCodes);
        mpjpe += positionErrorCm(out.reconstruction, batch.features, batch.lengths);
    }
    const double n = validationBatches_;
    v.loss = loss / n;
    v.metrics = {{"recon", recon / n}, {"commit", commit / n}, {"perplexity", perplexity / n},
                 {"used_codes", used / n}, {"mpjpe_cm", mpjpe / n}};
    return v;
}

}  // namespace momask::train
