#pragma once
// Per-dim mean and standard deviation of feature rows over a dataset (spec §1.5), used to
// normalise model inputs: x_norm = (x - mean) / std, and back.
//
// std is the population standard deviation (numpy's default, ddof = 0), accumulated in double.
// Dims that are (nearly) constant over the data — the root's own local x/z position and velocity
// are identically 0, contacts may never fire — would divide by ~0: any std below kMinStd (in the
// dim's own units: cm, cm/frame, radians or 6D components) is replaced by 1, so such a dim is
// only centred.
//
// File: `stats.safetensors` with tensors "mean" and "std", both F32 of shape [D], and metadata
// "feature_layout_version" (FeatureLayout::kVersion), "joints" (J), "dim" (D) and "frames"
// (rows that went into the statistics).
#include <cstdint>
#include <filesystem>
#include <vector>

#include "engine/features/FeatureCodec.h"

namespace momask::features {

class FeatureStats {
public:
    static constexpr float kMinStd = 1e-3f;

    // Streams clips in, so a whole dataset need not be held in memory.
    class Accumulator {
    public:
        explicit Accumulator(FeatureLayout layout);
        // Throws momask::Error if the rows have another layout.
        void add(const FeatureRows& rows);
        int64_t frames() const { return frames_; }
        // Throws momask::Error if no rows were added.
        FeatureStats finish() const;

    private:
        FeatureLayout layout_;
        int64_t frames_ = 0;
        std::vector<double> shift_, sum_, sumSquares_;   // sums of (x - shift), shift = the first row
    };

    FeatureStats() = default;
    // mean and stddev of size layout.dim(); throws momask::Error otherwise or if any stddev is not finite and > 0.
    FeatureStats(FeatureLayout layout, std::vector<float> mean, std::vector<float> stddev, int64_t frames = 0);

    static FeatureStats compute(const std::vector<FeatureRows>& clips);

    const FeatureLayout& layout() const { return layout_; }
    const std::vector<float>& mean() const { return mean_; }   // [D]
    const std::vector<float>& stddev() const { return stddev_; }   // [D], > 0 (>= kMinStd when computed)
    int64_t frames() const { return frames_; }

    // In place; throws momask::Error if the rows have another layout.
    void normalise(FeatureRows& rows) const;
    void denormalise(FeatureRows& rows) const;

    // Atomic write of stats.safetensors (see above).
    void save(const std::filesystem::path& path) const;
    // Throws momask::Error naming the file and the field when a tensor or metadata entry is
    // missing, has the wrong shape or dtype, or the layout version differs from this build's.
    static FeatureStats load(const std::filesystem::path& path);

private:
    void checkLayout(const FeatureRows& rows) const;

    FeatureLayout layout_;
    std::vector<float> mean_, stddev_;
    int64_t frames_ = 0;
};

}  // namespace momask::features
