#pragma once
// What the shared TrainingLoop needs from one model's trainer: its trainable modules, the loss of
// one step, a validation pass and the configuration a checkpoint must match.
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>
#include <torch/torch.h>

#include "engine/train/BatchShard.h"

namespace momask::train {

struct StepLoss {
    torch::Tensor loss;                       // 0-dim, to back-propagate
    std::map<std::string, double> metrics;    // reported as the mean over each log interval; the same
                                              // names at every step (a data-parallel run averages them by position)
};

struct Validation {
    double loss = 0.0;                        // decides the "best" checkpoint (lower is better)
    std::map<std::string, double> metrics;
};

using NamedModule = std::pair<std::string, std::shared_ptr<torch::nn::Module>>;

class TrainingTask {
public:
    virtual ~TrainingTask() = default;

    // "tokenizer", "transformer", "refiner".
    virtual std::string stage() const = 0;
    // Modules whose parameters and buffers a checkpoint holds, by file stem (NAME.safetensors).
    // The loop switches them to train() for steps and eval() for validation.
    virtual std::vector<NamedModule> modules() = 0;
    // The parameters the optimiser updates, always in the same order (optimiser state is saved by index).
    virtual std::vector<torch::Tensor> parameters() = 0;
    // The loss of 0-based step `step` over `shard`'s rows of the step's batch (BatchShard.h), scaled so
    // that the mean over the ranks is the whole batch's loss, as the loop averages the ranks' gradients
    // (for a loss that is a mean over rows: the mean over those rows). Every random
    // draw must come from `stepSeed` (the loop has already seeded torch's global generator with it,
    // for dropout; each rank of a data-parallel run gets its own; a draw over the whole global batch
    // comes from shard.batchSeed, the same on every rank) and the batch from `step`, so that a resumed
    // run repeats an uninterrupted one exactly.
    virtual StepLoss trainStep(int64_t step, uint64_t stepSeed, const BatchShard& shard) = 0;
    // A deterministic pass over fixed validation batches, without gradients (modules in eval()).
    virtual Validation validate() = 0;
    // Model hyper-parameters; a checkpoint resumed must have been written with the same.
    virtual nlohmann::json config() const = 0;
};

}  // namespace momask::train
