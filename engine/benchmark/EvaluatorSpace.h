#pragma once
// The evaluator and the feature space its inputs live in: its own statistics and the feature codec
// of its skeleton. Every benchmark row hands its motions over as a MotionSet in this space, so that
// real, retrieved, reconstructed and generated motions are embedded the same way.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <torch/torch.h>

#include "engine/features/FeatureCodec.h"
#include "engine/features/FeatureStats.h"
#include "engine/model/MotionTextEvaluator.h"
#include "engine/motion/Motion.h"

namespace momask::benchmark {

// Motions as feature rows normalised with the evaluator's statistics.
struct MotionSet {
    torch::Tensor features;   // [B, T, D] float32 CPU, zero at t >= lengths[b]
    torch::Tensor lengths;    // [B] int64 frames, each >= 1 and <= T
};

struct Embeddings {
    torch::Tensor h0;     // [B, d] raw encoder output (FID, diversity, multimodality)
    torch::Tensor mean;   // [B, d] latent mean (retrieval)
};

class EvaluatorSpace {
public:
    // Reads an evaluator model directory (MotionTextEvaluator.h): weights, caption tokenizer,
    // stats.safetensors and the skeleton of config.json. Errors name the file.
    static EvaluatorSpace load(const std::filesystem::path& dir);
    EvaluatorSpace(model::MotionTextEvaluator evaluator, features::FeatureStats stats, features::FeatureCodec codec);

    const features::FeatureStats& stats() const { return stats_; }
    const features::FeatureCodec& codec() const { return codec_; }
    model::MotionTextEvaluator& evaluator() { return evaluator_; }

    // A motion on the evaluator's skeleton -> its normalised rows [frames, D] (FeatureCodec::encode).
    torch::Tensor rowsOf(const motion::Motion& motion) const;
    // Rows [.., D] normalised with `from` -> normalised with the evaluator's statistics, and back.
    torch::Tensor fromStats(const torch::Tensor& rows, const features::FeatureStats& from) const;
    torch::Tensor toStats(const torch::Tensor& rows, const features::FeatureStats& to) const;

    // Without gradients, in chunks; the evaluator in eval mode.
    Embeddings embedMotions(const MotionSet& motions);
    Embeddings embedTexts(const std::vector<std::string>& captions);

private:
    model::MotionTextEvaluator evaluator_;
    features::FeatureStats stats_;
    features::FeatureCodec codec_;
};

// Motions of possibly different lengths -> one zero-padded MotionSet. rows[i] is [frames_i, D].
MotionSet padMotions(const std::vector<torch::Tensor>& rows);

}  // namespace momask::benchmark
