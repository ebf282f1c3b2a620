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
// Data-parallel (LoopControl::parallel, DataParallel.h): every rank runs this loop on its shard of
// each step's batch (BatchShard.h: the global batch is parallel->worldSize() * batchSize rows, drawn
// as a one-process run with that batch size draws it); rank r's step seed is stepSeed(stepSeed(seed,
// step), r). Before the first step every parameter and buffer is set to rank 0's (also after a
// resume); after each backward one flat all-reduce averages the gradients, the loss and the metrics
// (so clipping, the optimiser step and the reported loss are the global batch's and the same on
// every rank), and the buffers (e.g. the quantizer's codebook statistics) are set to rank 0's again
// after the optimiser step. Every rank validates (the same model on the same fixed batches: the same
// numbers, no idle ranks); rank 0 alone writes checkpoints, log.jsonl, progress lines and callbacks,
// and the others wait for its final checkpoint at a barrier. The cancel flag and the time budget are
// combined over the ranks in the step's all-reduce, so every rank stops after the same step (one step
// later than a one-process run would). The log gains "allreduce_ms" (the gradient all-reduce's
// mean time per step). The learning rate depends on the step only, so a run with the same global
// batch follows the same schedule at any world size, and resumes at any world size; resuming needs
// the folder (the same path) on every rank.
//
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
class DataParallel;   // DataParallel.h (c10d)

struct LoopControl {
    std::filesystem::path folder;                         // checkpoints and log (created if needed)
    bool resume = false;                                  // continue from folder/latest
    const std::atomic<bool>* cancel = nullptr;            // raised by another thread: stop after this step
    std::function<void(const TrainingProgress&)> onProgress;   // called on the training thread
    std::FILE* console = stderr;                          // progress lines; nullptr: silent
    DataParallel* parallel = nullptr;                     // null: this process alone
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
