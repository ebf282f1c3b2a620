#include "engine/train/TrainingOptions.h"

#include <algorithm>
#include <cmath>

#include "engine/model/JsonFields.h"
#include "engine/util/Error.h"

namespace momask::train {

namespace {

LearningRateDecay decayFromName(const std::string& name, const std::string& where) {
    for (LearningRateDecay d : {LearningRateDecay::Cosine, LearningRateDecay::Step, LearningRateDecay::Constant})
        if (name == decayName(d)) return d;
    throw model::fieldError(where, "decay", "unknown schedule '" + name + "' (cosine, step or constant)");
}

}  // namespace

const char* decayName(LearningRateDecay decay) {
    switch (decay) {
        case LearningRateDecay::Cosine: return "cosine";
        case LearningRateDecay::Step: return "step";
        case LearningRateDecay::Constant: return "constant";
    }
    return "?";
}

void TrainingOptions::validate(const std::string& where) const {
    if (steps <= 0) throw model::fieldError(where, "steps", "must be positive");
    if (batchSize <= 0) throw model::fieldError(where, "batch_size", "must be positive");
    if (minFrames <= 0) throw model::fieldError(where, "min_frames", "must be positive");
    if (!(learningRate > 0)) throw model::fieldError(where, "learning_rate", "must be > 0");
    if (!(beta1 >= 0 && beta1 < 1)) throw model::fieldError(where, "beta1", "must be in [0, 1)");
    if (!(beta2 >= 0 && beta2 < 1)) throw model::fieldError(where, "beta2", "must be in [0, 1)");
    if (!(weightDecay >= 0)) throw model::fieldError(where, "weight_decay", "must be >= 0");
    if (warmupSteps < 0) throw model::fieldError(where, "warmup_steps", "must be >= 0");
    for (size_t i = 0; i < milestones.size(); ++i) {
        if (!(milestones[i] > 0 && milestones[i] < 1)) throw model::fieldError(where, "milestones", "every entry must be in (0, 1)");
        if (i > 0 && !(milestones[i] > milestones[i - 1])) throw model::fieldError(where, "milestones", "must be ascending");
    }
    if (!(gamma > 0 && gamma <= 1)) throw model::fieldError(where, "gamma", "must be in (0, 1]");
    if (!(finalLearningRateFactor >= 0 && finalLearningRateFactor <= 1))
        throw model::fieldError(where, "final_learning_rate_factor", "must be in [0, 1]");
    if (!(gradientClip >= 0)) throw model::fieldError(where, "gradient_clip", "must be >= 0 (0 = off)");
    if (logEvery <= 0) throw model::fieldError(where, "log_every", "must be positive");
    if (validateEvery <= 0) throw model::fieldError(where, "validate_every", "must be positive");
    if (validationBatches <= 0) throw model::fieldError(where, "validation_batches", "must be positive");
    if (!(minutes >= 0)) throw model::fieldError(where, "minutes", "must be >= 0 (0 = no limit)");
    if (threads <= 0) throw model::fieldError(where, "threads", "must be positive");
}

nlohmann::json TrainingOptions::toJson() const {
    return {{"steps", steps},
            {"batch_size", batchSize},
            {"min_frames", minFrames},
            {"learning_rate", learningRate},
            {"beta1", beta1},
            {"beta2", beta2},
            {"weight_decay", weightDecay},
            {"warmup_steps", warmupSteps},
            {"decay", decayName(decay)},
            {"milestones", milestones},
            {"gamma", gamma},
            {"final_learning_rate_factor", finalLearningRateFactor},
            {"gradient_clip", gradientClip},
            {"log_every", logEvery},
            {"validate_every", validateEvery},
            {"validation_batches", validationBatches},
            {"minutes", minutes},
            {"seed", seed},
            {"threads", threads}};
}

TrainingOptions TrainingOptions::fromJson(const nlohmann::json& json, const std::string& where) {
    model::JsonFields f(json, where);
    TrainingOptions o;
    o.steps = f.get<int64_t>("steps");
    o.batchSize = f.get<int>("batch_size");
    o.minFrames = f.get<int>("min_frames");
    o.learningRate = f.get<double>("learning_rate");
    o.beta1 = f.get<double>("beta1");
    o.beta2 = f.get<double>("beta2");
    o.weightDecay = f.get<double>("weight_decay");
    o.warmupSteps = f.get<int64_t>("warmup_steps");
    o.decay = decayFromName(f.get<std::string>("decay"), where);
    o.milestones = f.get<std::vector<double>>("milestones");
    o.gamma = f.get<double>("gamma");
    o.finalLearningRateFactor = f.get<double>("final_learning_rate_factor");
    o.gradientClip = f.get<double>("gradient_clip");
    o.logEvery = f.get<int64_t>("log_every");
    o.validateEvery = f.get<int64_t>("validate_every");
    o.validationBatches = f.get<int>("validation_batches");
    o.minutes = f.get<double>("minutes");
    o.seed = f.get<uint64_t>("seed");
    o.threads = f.get<int>("threads");
    f.rejectUnknown();
    o.validate(where);
    return o;
}

double learningRateAt(const TrainingOptions& o, int64_t step) {
    if (step < o.warmupSteps) return o.learningRate * static_cast<double>(step + 1) / static_cast<double>(o.warmupSteps + 1);
    const int64_t decaySteps = std::max<int64_t>(o.steps - o.warmupSteps, 1);
    const double p = std::clamp(static_cast<double>(step - o.warmupSteps) / static_cast<double>(decaySteps), 0.0, 1.0);
    switch (o.decay) {
        case LearningRateDecay::Cosine: {
            const double f = o.finalLearningRateFactor;
            return o.learningRate * (f + (1.0 - f) * 0.5 * (1.0 + std::cos(M_PI * p)));
        }
        case LearningRateDecay::Step: {
            const auto passed = std::count_if(o.milestones.begin(), o.milestones.end(), [&](double m) { return m <= p; });
            return o.learningRate * std::pow(o.gamma, static_cast<double>(passed));
        }
        case LearningRateDecay::Constant: return o.learningRate;
    }
    return o.learningRate;
}

}  // namespace momask::train
