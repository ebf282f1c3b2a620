#pragma once
// Trains the motion tokenizer (spec §2.5-2.6) on a split's normalised feature crops.
//
// Batches: MotionBatcher with maxFrames = config.maxFrames and frameUnit = config.frameMultiple()
// (so every scale's token count is an integer). Loss: TokenizerLoss over MotionTokenizer::forward.
// Step metrics: "recon" (SmoothL1 over all dims), "root", "essential", "commit", "perplexity",
// "used_codes", "revived_codes".
// Validation (fixed val batches, eval mode: nearest codes, no codebook update): loss = the
// weighted total, metrics "recon", "commit", "perplexity", "used_codes" (mean per batch) and
// "mpjpe_cm": mean world joint-position error in cm of the reconstruction after de-normalising
// and FeatureCodec::decode (canonical placement, no root alignment), against the same decode of
// the input crop.
#include <torch/torch.h>

#include "engine/features/FeatureCodec.h"
#include "engine/model/MotionTokenizer.h"
#include "engine/model/TokenizerLoss.h"
#include "engine/train/FeatureClips.h"
#include "engine/train/MotionBatcher.h"
#include "engine/train/TrainingOptions.h"
#include "engine/train/TrainingTask.h"

namespace momask::train {

class TokenizerTrainer : public TrainingTask {
public:
    // `data` and `codec` must outlive the trainer; options give the batch size, minimum clip
    // length, validation batches and seed.
    TokenizerTrainer(const model::TokenizerConfig& config, const TrainingData& data, const features::FeatureCodec& codec,
                     const TrainingOptions& options);

    std::string stage() const override { return "tokenizer"; }
    std::vector<NamedModule> modules() override { return {{"tokenizer", tokenizer_.ptr()}}; }
    std::vector<torch::Tensor> parameters() override { return tokenizer_->parameters(); }
    StepLoss trainStep(int64_t step, uint64_t stepSeed, const BatchShard& shard) override;
    Validation validate() override;
    nlohmann::json config() const override { return tokenizer_->config().toJson(); }

    model::MotionTokenizer& tokenizer() { return tokenizer_; }
    const MotionBatcher& batcher() const { return train_; }

private:
    // Mean world joint-position error (cm) of reconstruction vs target crops [B, T, D] normalised.
    double positionErrorCm(const torch::Tensor& reconstruction, const torch::Tensor& target, const torch::Tensor& lengths) const;

    const TrainingData& data_;
    const features::FeatureCodec& codec_;
    model::MotionTokenizer tokenizer_;
    model::TokenizerLoss loss_;
    MotionBatcher train_, val_;
    int batchSize_, validationBatches_;
};

// The batcher options for crops of `config`: maxFrames, frameUnit = frameMultiple(), the minimum
// clip length rounded up to the unit.
BatcherOptions tokenizerBatcherOptions(const model::TokenizerConfig& config, const TrainingOptions& options, uint64_t seed);

}  // namespace momask::train
