#pragma once
// Trains the motion-text evaluator (spec §5.2) on the train split's clips and captions.
//
// Batches: MotionBatcher crops (frameUnit = the evaluator's patchFrames, at most maxFrames frames,
// one random caption per clip). Step metrics: the unweighted loss terms "recon", "kl", "align",
// "nce". Validation (fixed val batches and sampling seeds): loss = the training loss; metrics
// "top1", "top3": text-to-motion R-precision inside each batch (pool = batch size, mean latents)
// — the spec selects its checkpoint by top-1; we keep the lowest loss, whose contrastive term
// tracks the same thing, and report both.
#include <torch/torch.h>

#include "engine/model/MotionTextEvaluator.h"
#include "engine/train/FeatureClips.h"
#include "engine/train/MotionBatcher.h"
#include "engine/train/TrainingOptions.h"
#include "engine/train/TrainingTask.h"

namespace momask::train {

class EvaluatorTrainer : public TrainingTask {
public:
    // `data` must outlive the trainer. Throws momask::Error when the features have fewer dims than
    // config.motionDim.
    EvaluatorTrainer(const model::EvaluatorConfig& config, model::TextTokenizer tokenizer, const TrainingData& data,
                     const TrainingOptions& options);

    std::string stage() const override { return "evaluator"; }
    std::vector<NamedModule> modules() override { return {{"evaluator", evaluator_.ptr()}}; }
    std::vector<torch::Tensor> parameters() override { return evaluator_->parameters(); }
    StepLoss trainStep(int64_t step, uint64_t stepSeed, const BatchShard& shard) override;
    Validation validate() override;
    nlohmann::json config() const override { return evaluator_->config().toJson(); }

    model::MotionTextEvaluator& evaluator() { return evaluator_; }
    const MotionBatcher& batcher() const { return train_; }

private:
    model::MotionTextEvaluator evaluator_;
    MotionBatcher train_, val_;
    int batchSize_, validationBatches_;
    uint64_t validationSeed_;
};

}  // namespace momask::train
