#pragma once
// The one training loop every model uses (tokenizer, transformer, refiner):
//   per step: learning rate from the schedule (TrainingOptions.h), torch's generator seeded with
//   stepSeed(seed, step), task.trainStep, backward, global gradient-norm clipping, AdamW step;
//   every logEvery steps: a TrainingProgress snapshot -> callback, one line on the console and one
//   JSON line in the log;
//   every validateEvery steps and at the end: task.validate(), checkpoint "latest" (weights,
//   optimiser state, step) and, when the validation loss is the lowest so far, "best" (weights).
// Stops early, with a final validation and checkpoint, when the time budget (options.minutes) is
// spent or the cancel flag is raised (checked before every step). A diverging loss (NaN or inf)
// throws momask::Error naming the step.
//
// Files under LoopControl::folder:
//   latest/, best/   checkpoints (Checkpoint.h)
//   log.jsonl        one object per snapshot: {"step", "lr", "loss", "steps_per_second",
//                    "elapsed_seconds", metrics...} and per validation {"step", "val_loss", "val_*"...}
// Resume: continues from latest/ exactly (same batches and random draws as an uninterrupted run);
// the checkpoint's task config must equal the task's. Starting without resume where latest/
// exists is refused, so that a finished or interrupted run is never overwritten by accident.
#include <atomic>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>

#include "engine/train/TrainingOptions.h"
#include "engine/train/TrainingProgress.h"

namespace momask::train {

class TrainingTask;   // TrainingTask.h (torch)

struct LoopControl {
    std::filesystem::path folder;                         // checkpoints and log (created if needed)
    bool resume = false;                                  // continue from folder/latest
    const std::atomic<bool>* cancel = nullptr;            // raised by another thread: stop after this step
    std::function<void(const TrainingProgress&)> onProgress;   // called on the training thread
    std::FILE* console = stderr;                          // progress lines; nullptr: silent
};

enum class StopReason { Completed, TimeBudget, Cancelled };
const char* stopReasonName(StopReason reason);   // "completed", "time budget", "cancelled"

struct TrainingResult {
    StopReason reason = StopReason::Completed;
    int64_t step = 0;                   // optimiser steps done in all
    double valLoss = NAN;               // at the final validation
    double bestValLoss = NAN;
    double seconds = 0.0;               // wall time of this run
    std::filesystem::path latest, best;   // checkpoint folders (best: where the lowest val loss was saved)
};

// Seed of step `step`'s random draws: a 64-bit mix of (seed, step).
uint64_t stepSeed(uint64_t seed, int64_t step);

class TrainingLoop {
public:
    TrainingLoop(TrainingOptions options, LoopControl control);
    TrainingResult run(TrainingTask& task);

private:
    TrainingOptions options_;
    LoopControl control_;
};

}  // namespace momask::train
