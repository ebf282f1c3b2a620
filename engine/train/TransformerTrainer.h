#pragma once
// Trains the masked transformer (spec §3.4-3.5) on tokens of a frozen motion tokenizer, with the
// text encoder either trained jointly (our from-scratch T5-style encoder) or frozen (a user's HF T5).
//
// Per step: a MotionBatcher batch (crops as for the tokenizer: frameUnit = the tokenizer's
// frameMultiple()); tokens from the frozen tokenizer's encode() on those crops (computed per batch:
// every crop is new, and the encoder costs a fraction of a training step); text features of the
// batch's captions from the text encoder; MaskedTransformer::trainingLoss with a corruption
// generator seeded by the step seed. Step metrics: "accuracy" (top-1 over the masked slots).
// Validation: fixed val batches and fixed corruption seeds; loss = mean cross-entropy, metric
// "accuracy".
//
// Crops (TokenCrops.h, what `momask train transformer` uses): with CropSets, train batches come from
// the train crops (precomputed tokens, captions of each crop, balanced by content) and validation
// batches from the val crops; replay is then not available.
//
// Validation also measures how much the text is used: the same batches and masks scored with the
// text features zeroed (the unconditional branch of classifier-free guidance): metrics
// "loss_without_text" and "text_gap" = loss_without_text - loss (nats per masked token).
//
// Replay (fine-tuning, FineTune.h): with ReplayClips, round(share * B) rows of every train batch
// come from a second batcher over the replay clips (the base model's data, its own seed) and the
// rest from the train split, so that the model keeps what it knew. Validation uses the val split only.
//
// The transformer's config must match the tokenizer (layout, codebookSize) and the text encoder
// (textDim); the constructor throws momask::Error naming the field otherwise.
#include <filesystem>
#include <optional>

#include <torch/torch.h>

#include "engine/model/MaskedTransformer.h"
#include "engine/model/MotionTokenizer.h"
#include "engine/model/TextEncoder.h"
#include "engine/train/FeatureClips.h"
#include "engine/train/MotionBatcher.h"
#include "engine/train/TokenCrops.h"
#include "engine/train/TrainingOptions.h"
#include "engine/train/TrainingTask.h"

namespace momask::train {

struct CropSets {
    const TokenCrops* train = nullptr;   // null: MotionBatcher crops of the whole clips; both or neither
    const TokenCrops* val = nullptr;     // must outlive the trainer
};

struct ReplayClips {
    const FeatureClips* clips = nullptr;   // null: no replay; must outlive the trainer
    double share = 0.0;                    // of each train batch's rows, in [0, 1)
};

class TransformerTrainer : public TrainingTask {
public:
    // `data` must outlive the trainer. The tokenizer is switched to eval mode and never trained.
    TransformerTrainer(const model::TransformerConfig& config, model::MotionTokenizer tokenizer,
                       model::TextEncoder textEncoder, const TrainingData& data, const TrainingOptions& options,
                       ReplayClips replay = {}, CropSets crops = {});

    std::string stage() const override { return "transformer"; }
    // "transformer", plus "text_encoder" when it is trained (a frozen one is not checkpointed).
    std::vector<NamedModule> modules() override;
    std::vector<torch::Tensor> parameters() override;
    StepLoss trainStep(int64_t step, uint64_t stepSeed, const BatchShard& shard) override;
    Validation validate() override;
    // {"transformer": ..., "text_encoder": ...}
    nlohmann::json config() const override;

    model::MaskedTransformer& transformer() { return transformer_; }
    model::TextEncoder& textEncoder() { return textEncoder_; }
    const MotionBatcher& batcher() const { return train_; }

    // A batch's tokens [B, S] in the transformer's slot layout (-1 past the valid ones), latent
    // lengths [B] and captions.
    TokenBatch tokensOf(const MotionBatch& batch);

private:
    model::TrainingLoss lossOf(const TokenBatch& batch, torch::Generator& generator, bool withText = true);
    TokenBatch validationBatch(int index);

    model::MaskedTransformer transformer_;
    model::MotionTokenizer tokenizer_;
    model::TextEncoder textEncoder_;
    MotionBatcher train_, val_;
    std::optional<MotionBatcher> replay_;
    int replayRows_ = 0;
    int batchSize_, validationBatches_;
    CropSets crops_;
    uint64_t validationSeed_;
};

// The saved transformer (and text encoder) of `modelDir` scored on whole `clips` as validate()
// without crops does (fixed batches and masks of options.seed, options.validationBatches of
// options.batchSize), in eval mode.
Validation validateSavedTransformer(const std::filesystem::path& modelDir, const FeatureClips& clips,
                                    const TrainingOptions& options);

}  // namespace momask::train
