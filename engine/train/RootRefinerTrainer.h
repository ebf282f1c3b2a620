#pragma once
// Trains the root refiner (spec §4.4, GMR) to predict the normalised root XZ velocity (dims 1..2)
// from the other features.
//
// Batches: MotionBatcher windows of config.windowFrames frames (frameUnit 1; shorter clips give
// shorter, zero-padded windows). Input noise per step: features + N(0, 1) * u * inputNoise with one
// u ~ U(0, 1) per batch (drawn from the step seed); the target is the clean dims 1..2.
// Loss: SmoothL1 (beta 1) mean over the valid frames and both dims. Step metric: none beyond the
// loss. Validation (clean inputs, fixed batches): loss as above, "velocity_error_cm_s": mean
// absolute error of the de-normalised XZ velocity, cm per second.
#include <torch/torch.h>

#include "engine/features/FeatureStats.h"
#include "engine/model/RootRefiner.h"
#include "engine/train/FeatureClips.h"
#include "engine/train/MotionBatcher.h"
#include "engine/train/TrainingOptions.h"
#include "engine/train/TrainingTask.h"

namespace momask::train {

class RootRefinerTrainer : public TrainingTask {
public:
    // `data` must outlive the trainer.
    RootRefinerTrainer(const model::RootRefinerConfig& config, const TrainingData& data, const TrainingOptions& options);

    std::string stage() const override { return "refiner"; }
    std::vector<NamedModule> modules() override { return {{"refiner", refiner_.ptr()}}; }
    std::vector<torch::Tensor> parameters() override { return refiner_->parameters(); }
    StepLoss trainStep(int64_t step, uint64_t stepSeed, const BatchShard& shard) override;
    Validation validate() override;
    nlohmann::json config() const override { return refiner_->config().toJson(); }

    model::RootRefiner& refiner() { return refiner_; }
    const MotionBatcher& batcher() const { return train_; }

private:
    const TrainingData& data_;
    model::RootRefiner refiner_;
    MotionBatcher train_, val_;
    int batchSize_, validationBatches_;
};

}  // namespace momask::train
