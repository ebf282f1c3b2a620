#include "engine/train/RootRefinerTrainer.h"

#include <algorithm>

#include "engine/data/Clip.h"
#include "engine/model/ConvBlocks.h"
#include "engine/util/Error.h"

namespace momask::train {

namespace {

constexpr uint64_t kRootRefinerValidationSeed = 0x6E0F1E5ull;

BatcherOptions windowOptions(const model::RootRefinerConfig& config, const TrainingOptions& options, uint64_t seed) {
    BatcherOptions b;
    b.maxFrames = config.windowFrames;
    b.frameUnit = 1;
    b.minFrames = std::min(options.minFrames, config.windowFrames);
    b.seed = seed;
    return b;
}

// [B, T, 1] float mask of the valid frames.
torch::Tensor validFrames(const MotionBatch& batch) {
    return model::validFrameMask(batch.lengths, batch.features.size(1), torch::kFloat32);
}

// SmoothL1 (beta 1) mean over valid frames and the two velocity dims; prediction [B, T, 2].
torch::Tensor velocityLoss(const torch::Tensor& prediction, const MotionBatch& batch) {
    const torch::Tensor mask = validFrames(batch);
    const torch::Tensor target = batch.features.narrow(2, 1, 2);
    const torch::Tensor elementwise = torch::smooth_l1_loss(prediction, target, at::Reduction::None, 1.0);
    return (elementwise * mask).sum() / (mask.sum() * 2.0);
}

}  // namespace

RootRefinerTrainer::RootRefinerTrainer(const model::RootRefinerConfig& config, const TrainingData& data,
                                       const TrainingOptions& options)
    : data_(data),
      refiner_(config),
      train_(data.train, windowOptions(config, options, options.seed), "train"),
      val_(data.val, windowOptions(config, options, options.seed ^ kRootRefinerValidationSeed), "val"),
      batchSize_(options.batchSize),
      validationBatches_(options.validationBatches) {
    if (data.train.layout.dim() != config.featureDim)
        throw Error("refiner config: field 'feature_dim': is " + std::to_string(config.featureDim) + ", the features have " +
                    std::to_string(data.train.layout.dim()) + " dims");
}

StepLoss RootRefinerTrainer::trainStep(int64_t step, uint64_t stepSeed, const BatchShard& shard) {
    const MotionBatch batch = shardOf(train_.batch(step, shard.globalRows(batchSize_)), shard.firstRow(batchSize_), batchSize_);
    torch::Generator generator = at::detail::createCPUGenerator(stepSeed);
    const double u = torch::rand({1}, generator).item<double>();
    const torch::Tensor noisy =
        batch.features + torch::randn(batch.features.sizes(), generator) * (u * refiner_->config().inputNoise);
    return {velocityLoss(refiner_->forward(noisy), batch), {}};
}

Validation RootRefinerTrainer::validate() {
    const std::vector<float>& stddev = data_.stats.stddev();
    const torch::Tensor scale = torch::tensor({stddev[1], stddev[2]}).view({1, 1, 2}) * data::kDatasetFps;
    double loss = 0.0, velocityError = 0.0;
    for (int i = 0; i < validationBatches_; ++i) {
        const MotionBatch batch = val_.batch(i, batchSize_);
        const torch::Tensor prediction = refiner_->forward(batch.features);
        loss += velocityLoss(prediction, batch).item<double>();
        const torch::Tensor mask = validFrames(batch);
        const torch::Tensor error = (prediction - batch.features.narrow(2, 1, 2)).abs() * scale * mask;
        velocityError += (error.sum() / (mask.sum() * 2.0)).item<double>();
    }
    Validation v;
    v.loss = loss / validationBatches_;
    v.metrics = {{"velocity_error_cm_s", velocityError / validationBatches_}};
    return v;
}

}  // namespace momask::train
