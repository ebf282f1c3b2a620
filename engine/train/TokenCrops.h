#pragma once
// Training examples for the masked transformer: random crops of a split's clips, each with captions
// drafted from what that crop does, and its motion tokens encoded once by the frozen tokenizer.
//
// Why crops: trained on whole clips, the transformer can read the content off the length (Bandai
// runs last 2-3 s, waves 6 s, walking backwards 6-13 s) instead of off the text; crops of random
// length, captioned for what they contain, leave the text as the only reliable cue. Why once: the
// tokenizer is frozen, so encoding every crop at every step would redo the same work.
//
// Crops of one clip with labels and drafted captions (data::draftCaptions needs the labels):
// `cropsPerClip` of them, crop 0 of length m0 = min(frames, maxFrames) rounded down to frameUnit at
// a uniform start (the whole clip, as MotionBatcher takes it), crop k > 0 of a length uniform among
// the multiples of frameUnit in [minFrames, m0] at a uniform start; each gets `expressiveCaptions`
// long (30-60 words) and `coreCaptions` short drafted captions of its own motion. A clip with a
// caption written by a person, or without labels, gives crop 0 alone with the clip's own captions.
// Clips shorter than minFrames give none.
//
// Sampling: batch b draws its B crops with replacement from (seed, b) only, crop i with weight
// n(c_i)^-balancePower, n(c) = crops of content label c ("" for none), so that rare contents (a bow,
// walking backwards: 0.5 % of the clips) come every few batches; then a caption uniformly, and with
// probability detailShare (drafted captions only) one irrelevant-detail sentence (IrrelevantDetail.h)
// inserted into it.
//
// Length buckets: with lengthBuckets = k > 1, batches come in groups of k. Group g = index / k draws
// k·B crops as above from (seed, g), sorts them by length and gives batch g·k + r the r-th run of B
// of them, the runs in an order shuffled by (seed, g). Every crop keeps its weight, but a batch holds
// crops of similar length, and the transformer computes up to the longest crop of a batch: with
// k = 4, most batches no longer pay for one 10-s clip among 1.6-s crops.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <torch/torch.h>

#include "engine/features/FeatureCodec.h"
#include "engine/model/MotionTokenizer.h"
#include "engine/train/FeatureClips.h"

namespace momask::train {

struct TokenCropOptions {
    int cropsPerClip = 4;
    int minFrames = 48;            // shortest crop (1.6 s at 30 fps); rounded up to frameUnit
    int expressiveCaptions = 2;    // long drafted captions per crop
    int coreCaptions = 2;          // short drafted captions per crop
    double balancePower = 0.5;     // weight of a crop = (crops with its content)^-balancePower; 0 = uniform
    double detailShare = 0.3;      // of the drafted captions drawn, with an irrelevant detail added
    int lengthBuckets = 1;         // k: batches per group sorted by length (1 = no sorting)
    uint64_t seed = 1;
    int threads = 2;               // drafting threads
};

struct TokenBatch {
    torch::Tensor tokens;                // [B, S] int64 in the transformer's slot layout, -1 past the valid slots
    torch::Tensor latentLengths;         // [B] int64 n = frames / tokenizer downFactor
    std::vector<std::string> captions;   // [B]
};

// Rows [first, first + count) of `batch` (tokens keep the batch's S). Throws momask::Error when
// they are not all in the batch.
TokenBatch shardOf(const TokenBatch& batch, int64_t first, int64_t count);

class TokenCrops {
public:
    // Throws momask::Error naming the clip when a crop cannot be captioned, and "SPLIT: no clip has
    // >= N frames" when nothing is left.
    TokenCrops(const FeatureClips& clips, const features::FeatureStats& stats, const features::FeatureCodec& codec,
               model::MotionTokenizer& tokenizer, const TokenCropOptions& options, const std::string& split = "train");

    // Batch `index` (>= 0) of `batchSize` crops. Thread-safe (const).
    TokenBatch batch(int64_t index, int batchSize) const;

    int64_t size() const { return static_cast<int64_t>(crops_.size()); }
    int64_t droppedClips() const { return dropped_; }
    double seconds() const { return seconds_; }   // time the constructor took
    // Every caption of every crop (e.g. to train the caption vocabulary on).
    std::vector<std::string> captions() const;
    // Share of the draws that falls on each content label (sums to 1).
    std::map<std::string, double> contentShares() const;

private:
    struct Crop {
        int64_t latentLength = 0;
        std::string content;
        std::vector<std::string> captions;
        bool drafted = false;
    };
    std::vector<Crop> crops_;
    torch::Tensor tokens_;              // [N, S] int64
    std::vector<double> cumulative_;    // cumulative sampling weights [N]
    TokenCropOptions options_;
    int64_t dropped_ = 0;
    double seconds_ = 0.0;
};

}  // namespace momask::train
