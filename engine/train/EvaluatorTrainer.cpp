#include "engine/train/EvaluatorTrainer.h"

#include "engine/benchmark/EmbeddingMetrics.h"
#include "engine/util/Error.h"

namespace momask::train {

namespace {

constexpr uint64_t kEvaluatorValidationSeed = 0xE7A10A7Eull;

BatcherOptions cropOptions(const model::EvaluatorConfig& config, const TrainingOptions& options, uint64_t seed) {
    BatcherOptions b;
    b.maxFrames = config.maxFrames;
    b.frameUnit = config.patchFrames;
    b.minFrames = options.minFrames;
    b.seed = seed;
    return b;
}

}  // namespace

EvaluatorTrainer::EvaluatorTrainer(const model::EvaluatorConfig& config, model::TextTokenizer tokenizer,
                                   const TrainingData& data, const TrainingOptions& options)
    : evaluator_(config, std::move(tokenizer)),
      train_(data.train, cropOptions(config, options, options.seed), "train"),
      val_(data.val, cropOptions(config, options, options.seed ^ kEvaluatorValidationSeed), "val"),
      batchSize_(options.batchSize),
      validationBatches_(options.validationBatches),
      validationSeed_(options.seed ^ kEvaluatorValidationSeed) {
    if (data.train.layout.dim() < config.motionDim)
        throw Error("evaluator config: field 'motion_dim': " + std::to_string(config.motionDim) + " exceeds the features' " +
                    std::to_string(data.train.layout.dim()) + " dims");
}

StepLoss EvaluatorTrainer::trainStep(int64_t step, uint64_t stepSeed, const BatchShard& shard) {
    const MotionBatch batch = shardOf(train_.batch(step, shard.globalRows(batchSize_)), shard.firstRow(batchSize_), batchSize_);
    torch::Generator generator = at::detail::createCPUGenerator(stepSeed);
    const model::EvaluatorLoss loss = evaluator_->trainingLoss(batch.features, batch.lengths, batch.captions, generator);
    return {loss.loss, {{"recon", loss.reconstruction}, {"kl", loss.kl}, {"align", loss.alignment}, {"nce", loss.contrastive}}};
}

Validation EvaluatorTrainer::validate() {
    double loss = 0.0, top1 = 0.0, top3 = 0.0;
    for (int i = 0; i < validationBatches_; ++i) {
        const MotionBatch batch = val_.batch(i, batchSize_);
        torch::Generator generator = at::detail::createCPUGenerator(validationSeed_ + static_cast<uint64_t>(i));
        loss += evaluator_->trainingLoss(batch.features, batch.lengths, batch.captions, generator).loss.item<double>();
        const torch::Tensor text = evaluator_->encodeText(batch.captions).mean;
        const torch::Tensor motion = evaluator_->encodeMotion(batch.features, batch.lengths).mean;
        const benchmark::RetrievalScores scores = benchmark::retrievalScores(text, motion, static_cast<int>(batch.captions.size()));
        top1 += scores.topK[0];
        top3 += scores.topK[2];
    }
    Validation v;
    v.loss = loss / validationBatches_;
    v.metrics = {{"top1", top1 / validationBatches_}, {"top3", top3 / validationBatches_}};
    return v;
}

}  // namespace momask::train
