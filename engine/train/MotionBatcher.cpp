#include "engine/train/MotionBatcher.h"

#include <algorithm>
#include <numeric>

#include "engine/train/BatchShard.h"
#include "engine/util/Error.h"

namespace momask::train {

namespace {

// SplitMix64: a tiny counter-friendly generator whose output is the same on every platform
// (std::uniform_int_distribution is not).
class SplitMix {
public:
    SplitMix(uint64_t seed, uint64_t stream, uint64_t counter)
        : state_(seed ^ (stream * 0xD1B54A32D192ED03ull) ^ (counter * 0x9E3779B97F4A7C15ull)) {
        next();
    }
    uint64_t next() {
        uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    // Uniform in [0, n), n >= 1 (modulo bias below n / 2^64: negligible for clip and frame counts).
    int64_t below(int64_t n) { return static_cast<int64_t>(next() % static_cast<uint64_t>(n)); }

private:
    uint64_t state_;
};

constexpr uint64_t kShuffleStream = 1, kSampleStream = 2;

std::vector<int> epochOrder(int64_t count, uint64_t seed, int64_t epoch) {
    std::vector<int> order(static_cast<size_t>(count));
    std::iota(order.begin(), order.end(), 0);
    SplitMix rng(seed, kShuffleStream, static_cast<uint64_t>(epoch));
    for (int64_t i = count - 1; i > 0; --i) std::swap(order[i], order[rng.below(i + 1)]);
    return order;
}

}  // namespace

MotionBatcher::MotionBatcher(const FeatureClips& clips, BatcherOptions options, const std::string& split)
    : clips_(clips), options_(options), dim_(clips.layout.dim()) {
    if (options_.frameUnit <= 0) throw Error("batcher: frameUnit must be positive");
    if (options_.maxFrames < options_.frameUnit) throw Error("batcher: maxFrames must be >= frameUnit");
    if (options_.minFrames < options_.frameUnit || options_.minFrames > options_.maxFrames)
        throw Error("batcher: minFrames must be in [frameUnit, maxFrames] = [" + std::to_string(options_.frameUnit) + ", " +
                    std::to_string(options_.maxFrames) + "]");
    for (size_t i = 0; i < clips.clips.size(); ++i) {
        if (clips.clips[i].rows.size(0) >= options_.minFrames)
            usable_.push_back(static_cast<int>(i));
        else
            ++dropped_;
    }
    if (usable_.empty())
        throw Error(split + ": no clip has >= " + std::to_string(options_.minFrames) + " frames (" +
                    std::to_string(clips.clips.size()) + " clips)");
}

MotionBatch MotionBatcher::batch(int64_t index, int batchSize) const {
    if (index < 0 || batchSize <= 0) throw Error("batcher: batch index must be >= 0 and batch size > 0");
    const int64_t count = clipCount();
    struct Sample { int clip; int64_t start, length; size_t caption; };
    std::vector<Sample> samples;
    int64_t epoch = -1;
    std::vector<int> order;
    for (int64_t j = 0; j < batchSize; ++j) {
        const int64_t k = index * batchSize + j;
        if (k / count != epoch) {
            epoch = k / count;
            order = epochOrder(count, options_.seed, epoch);
        }
        const int clip = usable_[static_cast<size_t>(order[static_cast<size_t>(k % count)])];
        const FeatureClip& c = clips_.clips[static_cast<size_t>(clip)];
        const int64_t frames = c.rows.size(0);
        SplitMix rng(options_.seed, kSampleStream, static_cast<uint64_t>(k));
        const size_t caption = static_cast<size_t>(rng.below(static_cast<int64_t>(c.captions.size())));
        const int64_t length = std::min<int64_t>(frames, options_.maxFrames) / options_.frameUnit * options_.frameUnit;
        const int64_t start = rng.below(frames - length + 1);
        samples.push_back({clip, start, length, caption});
    }

    int64_t padded = options_.maxFrames;
    if (options_.padToLongest) {
        padded = 0;
        for (const Sample& s : samples) padded = std::max(padded, s.length);
    }
    MotionBatch out;
    out.features = torch::zeros({batchSize, padded, dim_}, torch::kFloat32);
    out.lengths = torch::empty({batchSize}, torch::kInt64);
    for (int64_t b = 0; b < batchSize; ++b) {
        const Sample& s = samples[static_cast<size_t>(b)];
        const FeatureClip& c = clips_.clips[static_cast<size_t>(s.clip)];
        out.features[b].narrow(0, 0, s.length).copy_(c.rows.narrow(0, s.start, s.length));
        out.lengths[b] = s.length;
        out.captions.push_back(c.captions[s.caption]);
        out.clips.push_back(s.clip);
    }
    return out;
}

MotionBatch shardOf(const MotionBatch& batch, int64_t first, int64_t count) {
    MotionBatch shard;
    shard.captions = shardRows(batch.captions, first, count, "batcher");
    shard.clips = shardRows(batch.clips, first, count, "batcher");
    shard.features = batch.features.narrow(0, first, count);
    shard.lengths = batch.lengths.narrow(0, first, count);
    return shard;
}

MotionBatch joinBatches(const MotionBatch& first, const MotionBatch& second) {
    const int64_t frames = std::max(first.features.size(1), second.features.size(1));
    const auto padded = [frames](const torch::Tensor& f) {
        return torch::constant_pad_nd(f, {0, 0, 0, frames - f.size(1)});
    };
    MotionBatch joined;
    joined.features = torch::cat({padded(first.features), padded(second.features)}, 0);
    joined.lengths = torch::cat({first.lengths, second.lengths}, 0);
    joined.captions = first.captions;
    joined.captions.insert(joined.captions.end(), second.captions.begin(), second.captions.end());
    joined.clips = first.clips;
    joined.clips.insert(joined.clips.end(), second.clips.begin(), second.clips.end());
    return joined;
}

}  // namespace momask::train
