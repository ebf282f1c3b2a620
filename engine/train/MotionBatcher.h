#pragma once
// Training batches from a split's FeatureClips (spec §1.7), deterministic for a seed.
//
// Clips shorter than minFrames are dropped (the reference drops clips under 128 frames; our
// default keeps shorter ones, see BatcherOptions). Sample k of the stream (batch b holds samples
// [b B, (b + 1) B)) lies in epoch e = k / N at position k % N of a shuffle of the N clips drawn from
// (seed, e): every clip once per epoch, in a new order each epoch. Each sample draws, from (seed, k):
//   a caption, uniformly among the clip's captions;
//   its length m = min(clip frames, maxFrames) rounded down to a multiple of frameUnit;
//   its start, uniformly in [0, clip frames - m].
// Rows t >= m are zero (the mean pose in normalised space). A batch only depends on (seed, b).
#include <cstdint>
#include <string>
#include <vector>

#include <torch/torch.h>

#include "engine/train/FeatureClips.h"

namespace momask::train {

struct BatcherOptions {
    int maxFrames = 320;    // T_max: longest crop (spec 320 = 10.7 s at 30 fps)
    int frameUnit = 16;     // m is a multiple of this: 2^downSampling * max(scales) for the tokenizer
    int minFrames = 64;     // clips with fewer frames are dropped (>= frameUnit)
    bool padToLongest = true;   // pad to the longest crop of the batch instead of maxFrames (less work)
    uint64_t seed = 1;
};

struct MotionBatch {
    torch::Tensor features;              // [B, T, D] float32 normalised, zero at t >= lengths[b];
                                         // T = max(lengths) (padToLongest) or maxFrames
    torch::Tensor lengths;               // [B] int64 frames m, multiples of frameUnit
    std::vector<std::string> captions;   // [B]
    std::vector<int> clips;              // [B] indices into the batcher's clips
};

class MotionBatcher {
public:
    // Keeps a reference to `clips` (it must outlive the batcher). Throws momask::Error for
    // inconsistent options or when no clip is long enough ("SPLIT: no clip has >= N frames").
    MotionBatcher(const FeatureClips& clips, BatcherOptions options, const std::string& split = "train");

    // Batch number `index` (>= 0) of `batchSize` samples. Thread-safe (const, no cached state).
    MotionBatch batch(int64_t index, int batchSize) const;

    const BatcherOptions& options() const { return options_; }
    int64_t clipCount() const { return static_cast<int64_t>(usable_.size()); }   // clips kept
    int64_t droppedClips() const { return dropped_; }                           // shorter than minFrames
    int64_t featureDim() const { return dim_; }

private:
    const FeatureClips& clips_;
    BatcherOptions options_;
    std::vector<int> usable_;   // indices into clips_.clips with at least minFrames rows
    int64_t dropped_ = 0;
    int64_t dim_ = 0;
};

// Rows [first, first + count) of `batch` (features keep the batch's T, so a row is computed as in
// the whole batch). Throws momask::Error when they are not all in the batch.
MotionBatch shardOf(const MotionBatch& batch, int64_t first, int64_t count);

// The rows of `first` then those of `second` (same feature width), padded with zero rows to the
// longer T; `clips` keeps each part's indices into its own batcher's clips.
MotionBatch joinBatches(const MotionBatch& first, const MotionBatch& second);

}  // namespace momask::train
