#pragma once
// A training checkpoint: one folder holding
//   NAME.safetensors      every parameter and buffer of each task module (TensorIO.h names)
//   optimizer.safetensors AdamW state by parameter index: "exp_avg.I", "exp_avg_sq.I" (the
//                         parameter's shape) and "step" I64 [P] (-1: no state yet); optional
//   state.json            {"stage", "step", "val_loss", "val_metrics", "best_val_loss",
//                          "elapsed_seconds", "config" (the task's), "training" (TrainingOptions)}
// Written into FOLDER.tmp first and then renamed over FOLDER, so a crash leaves the previous
// checkpoint intact.
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <torch/torch.h>

#include "engine/train/TrainingTask.h"

namespace momask::train {

struct CheckpointState {
    std::string stage;
    int64_t step = 0;                 // optimiser steps done
    double valLoss = NAN;             // validation loss at `step` (NaN when none)
    std::map<std::string, double> valMetrics;   // the other validation numbers at `step`
    double bestValLoss = NAN;         // lowest validation loss up to `step`
    double elapsedSeconds = 0.0;      // training wall time of all runs up to `step`
    nlohmann::json config;            // TrainingTask::config()
    nlohmann::json training;          // TrainingOptions::toJson()

    nlohmann::json toJson() const;
    static CheckpointState fromJson(const nlohmann::json& json, const std::string& where);
};

// `optimizer` may be null (the "best" checkpoint keeps weights only).
void saveCheckpoint(const std::filesystem::path& folder, const std::vector<NamedModule>& modules,
                    const torch::optim::AdamW* optimizer, const CheckpointState& state);
// Reads state.json only; throws momask::Error naming the file when it is missing or malformed.
CheckpointState readCheckpointState(const std::filesystem::path& folder);
// Loads the module weights (and the optimiser state when `optimizer` is given and the file exists)
// into the given objects; errors name the file and the tensor.
void loadCheckpoint(const std::filesystem::path& folder, const std::vector<NamedModule>& modules,
                    torch::optim::AdamW* optimizer);
bool hasCheckpoint(const std::filesystem::path& folder);

}  // namespace momask::train
