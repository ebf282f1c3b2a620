#pragma once
// A small synthetic dataset for the trainer tests: the Bandai-like character (21 joints, D = 260)
// walking, waving and moving in sinusoids, with captions, in train and val splits.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>

#include "engine/data/Dataset.h"
#include "engine/features/FeatureCodec.h"
#include "engine/model/MotionTokenizer.h"
#include "engine/model/TextEncoder.h"
#include "engine/model/TokenizerConfig.h"
#include "engine/model/TransformerConfig.h"
#include "engine/train/FeatureClips.h"
#include "engine/train/TrainingLoop.h"
#include "engine/train/TrainingOptions.h"

namespace momask::test {

// Train: 4 clips of exactly `frames` frames (walk, wave, two sinusoids) plus one 20-frame clip;
// val: 2 clips of `frames` frames. Every clip has two captions.
data::Dataset trainerDataset(int frames = 64);

struct TrainerData {
    data::Dataset dataset;
    std::unique_ptr<features::FeatureCodec> codec;
    train::TrainingData data;   // stats computed on the train split
};
TrainerData trainerData(int frames = 64);

// Width 32, code dim 16, K 32, scales {4, 2, 1} (16-frame unit), 64 frames, no dropout, for D = 260.
model::TokenizerConfig tinyTrainerTokenizer();

// `dataset` as a dataset folder (its dataset.bin) at `folder`, created when needed.
void writeDatasetFolder(const std::filesystem::path& folder, const data::Dataset& dataset);
// A tiny trained model in `model` (TinyStageOverrides.h: the tokenizer stage, then the transformer
// stage) from the dataset folder `data`, silently.
void trainTinyModel(const std::filesystem::path& data, const std::filesystem::path& model, int threads);

// Puts `tokenizer` in training mode and runs it once on the first four train clips: the first
// training call initialises its codebook from the data, so the tokens of the clips vary.
void initialiseCodebook(model::MotionTokenizer& tokenizer, const train::TrainingData& data);

// The masked transformer of the trainer tests, in `tokenizer`'s layout: token embedding 32, d 64,
// 2 layers, 4 heads, FF 128, no dropout.
model::TransformerConfig tinyTrainerTransformer(const model::TokenizerConfig& tokenizer, int textDim);
// A T5 text encoder trained from scratch with it: d 32, 1 layer, 4 heads, FF 64, no dropout.
model::TextEncoderConfig tinyTrainerText(int vocabSize);

// An overfit-one-batch run on the four 64-frame train clips: batch 4, constant lr 3e-3 after 10
// warm-up steps, a progress record every `logEvery` steps, one validation batch at the last step,
// 2 threads.
train::TrainingOptions overfitOptions(int64_t steps, int64_t logEvery);
// A silent loop that checkpoints into `folder` and reports progress to `onProgress`.
train::LoopControl quietLoop(std::filesystem::path folder,
                             std::function<void(const train::TrainingProgress&)> onProgress = {});

}  // namespace momask::test
