#pragma once
// The nearest-neighbour retrieval baseline: for a test caption, the training caption closest to it
// by the evaluator's text embedding (cosine of the latent means), and that training clip's motion
// from its first frame, at most as long as the test crop (shorter when the clip is).
// This row measures what copying the training set earns: a generator should beat it.
#include <vector>

#include "engine/benchmark/MotionSource.h"
#include "engine/train/FeatureClips.h"

namespace momask::benchmark {

class RetrievalSource : public MotionSource {
public:
    // `train` must be normalised with the evaluator's statistics and outlive the source. Embeds
    // every distinct training caption once.
    RetrievalSource(EvaluatorSpace& space, const train::FeatureClips& train);

    std::string name() const override { return "Nearest-neighbour retrieval"; }
    std::string kind() const override { return "retrieval"; }
    MotionSet motionsFor(const TestBatch& batch, uint64_t seed) override;

    // Index into train.clips of the clip whose caption is closest to each of `captions`.
    std::vector<int> nearestClips(const std::vector<std::string>& captions);

private:
    EvaluatorSpace& space_;
    const train::FeatureClips& train_;
    torch::Tensor captionDirections_;   // [U, d] unit latent means of the distinct training captions
    std::vector<int> captionClip_;      // [U] the clip each belongs to (the first one that has it)
};

}  // namespace momask::benchmark
