#pragma once
// Every setting of one training run (shared by the tokenizer, transformer and refiner trainers),
// serialised under "training" in --config overrides and in each checkpoint's state.json.
//
// Optimiser: AdamW(learningRate, betas (beta1, beta2), weightDecay) over the task's parameters.
// Learning rate at step s (0-based, see learningRateAt):
//   warm-up   s < warmupSteps:  lr * (s + 1) / (warmupSteps + 1)      (spec §2.6: lr (it+1)/2001)
//   then, with progress p = (s - warmupSteps) / (steps - warmupSteps) in [0, 1]:
//     "cosine"    lr * (f + (1 - f) (1 + cos(pi p)) / 2), f = finalLearningRateFactor
//     "step"      lr * gamma^(number of milestones <= p)   (milestones are fractions of the decay
//                 phase, so a shorter --steps run keeps the shape; spec MultiStepLR)
//     "constant"  lr
// Gradients are clipped to a global L2 norm of gradientClip (0: no clipping).
// Randomness: step s draws everything (batch, crops, captions, dropout, corruption) from seeds that
// are a function of (seed, s) only, so a resumed run continues exactly as an uninterrupted one.
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace momask::train {

enum class LearningRateDecay { Cosine, Step, Constant };
const char* decayName(LearningRateDecay decay);   // "cosine", "step", "constant"

struct TrainingOptions {
    int64_t steps = 1000;              // optimiser steps in all (a resumed run counts the earlier ones)
    int batchSize = 32;                // clips per batch
    int minFrames = 64;                // clips shorter than this are not trained on (MotionBatcher.h)
    double learningRate = 2e-4;        // peak learning rate after warm-up
    double beta1 = 0.9, beta2 = 0.99;  // AdamW betas (spec: 0.9 / 0.99 for every model)
    double weightDecay = 0.0;          // AdamW decoupled weight decay
    int64_t warmupSteps = 200;         // linear warm-up steps
    LearningRateDecay decay = LearningRateDecay::Cosine;
    std::vector<double> milestones = {0.6, 0.85};   // "step": fractions of the decay phase, ascending in (0, 1)
    double gamma = 0.3;                // "step": factor per milestone passed
    double finalLearningRateFactor = 0.05;   // "cosine": lr at the last step / peak lr
    double gradientClip = 0.5;         // max global gradient L2 norm; 0 = no clipping
    int64_t logEvery = 50;             // progress line, log record and callback every N steps
    int64_t validateEvery = 500;       // validation + "latest" checkpoint (+ "best" if improved) every N steps
    int validationBatches = 8;         // fixed batches of the val split per validation
    double minutes = 0.0;              // time budget for this run (0: none): stops cleanly with a checkpoint
    uint64_t seed = 10306;             // base of every random draw (spec seed)
    int threads = 2;                   // torch::set_num_threads for the run

    // Throws momask::Error "WHERE: field 'NAME': WHY" for an invalid value.
    void validate(const std::string& where = "training") const;

    // One key per field (snake_case, "decay" as its name).
    nlohmann::json toJson() const;
    // Strict: every field required, unknown ones rejected, result validated.
    static TrainingOptions fromJson(const nlohmann::json& json, const std::string& where = "training");
};

// The learning rate of 0-based step `step` (see above).
double learningRateAt(const TrainingOptions& options, int64_t step);

}  // namespace momask::train
