#pragma once
// The clips of one dataset split as normalised feature rows, encoded once before training.
// Every clip is encoded with FeatureCodec::encode without an anchor (canonical placement: root
// starts at XZ = 0 facing +Z, floor at y = 0) and normalised with the statistics of the TRAIN split
// (spec §1.5: the reference uses whole-dataset statistics; ours leave val/test unseen).
#include <optional>
#include <string>
#include <vector>

#include <torch/torch.h>

#include "engine/data/Dataset.h"
#include "engine/features/FeatureCodec.h"
#include "engine/features/FeatureStats.h"

namespace momask::train {

struct FeatureClip {
    std::string id;                      // Clip::id
    std::vector<std::string> captions;   // at least one
    bool humanCaptions = false;          // some caption was written by a person (Caption::human)
    std::optional<data::ClipLabels> labels;   // Clip::labels: lets captions be drafted for a crop
    torch::Tensor rows;                  // [frames, D] float32, normalised
};

struct FeatureClips {
    features::FeatureLayout layout;
    std::vector<FeatureClip> clips;
    int withoutCaptions = 0;             // clips of the split left out because they have no caption
    int64_t frames() const;              // rows of all clips
};

struct TrainingData {
    features::FeatureStats stats;        // what normalised both splits
    FeatureClips train, val;
};

// Encodes the train and val clips of `dataset` on `workers` threads. `stats`: the model's
// statistics (a model directory's stats.safetensors), or null to compute them on the train split.
// Throws momask::Error when the dataset has no train or no val clip, or when `stats` has another
// feature layout than `codec`.
TrainingData prepareTrainingData(const data::Dataset& dataset, const features::FeatureCodec& codec,
                                 const features::FeatureStats* stats, int workers = 2);

// The captioned clips of any split of `dataset`, normalised with `stats` (e.g. the test split for an
// evaluation, with the model's statistics).
FeatureClips prepareSplit(const data::Dataset& dataset, data::Split split, const features::FeatureCodec& codec,
                          const features::FeatureStats& stats, int workers = 2);

// Normalised rows [m, D] (any device) -> their de-normalised values.
features::FeatureRows denormalisedRows(const torch::Tensor& rows, const features::FeatureStats& stats);
// Normalised rows [m, D] (any device) -> the motion FeatureCodec decodes from their de-normalised
// values, at the dataset's 30 fps, in canonical placement.
motion::Motion decodeNormalisedRows(const torch::Tensor& rows, const features::FeatureStats& stats,
                                    const features::FeatureCodec& codec);

}  // namespace momask::train
