#pragma once
// Fine-tunes a trained model on a user's takes (`momask finetune`):
//   0. first every input is checked: BASE's parts, the options, the local data and the base data
//      (below); a failure here writes nothing;
//   1. OUT starts as a copy of BASE's model files (not its training/ folder nor its MODEL.md), made
//      in a partial folder beside OUT (StagedFolder.h) that is renamed to OUT once MODEL.md is
//      written, so a run that fails leaves no OUT to block its rerun; with `resume`, OUT's
//      transformer checkpoint continues in place instead (a cancelled run finishes and is renamed,
//      so its checkpoint in OUT/training/transformer/ is there to resume);
//   2. the transformer stage (TrainingStage.h) starts from BASE's transformer and text encoder and
//      trains on the local takes, split by take (data::splitByTake: `valFraction` of the takes
//      validate), with `replayShare` of every batch's rows drawn from the base data's train split so
//      that the model does not forget; the motion tokenizer, statistics and refiner stay BASE's;
//   3. it validates only when it stops, so no checkpoint is chosen on the local val takes and the
//      numbers on them are held out;
//   4. before and after: the transformer's validation loss (masked-token cross-entropy, nats) and
//      token accuracy (TransformerTrainer::validate, fixed batches and masks) of BASE and of OUT on
//      the local val takes and on the base data's test split;
//      with an evaluator (MotionTextEvaluator.h), also the motions both models generate for the
//      held-out takes' captions, measured against them: the benchmark (benchmark/Benchmark.h) on the
//      local val clips with a real, a parent and a fine-tuned row (R-precision inside pools of at
//      most 32, matching score, FID; kGeneratedRepeats repeats of fresh crops and captions);
//   5. OUT/config.json gets a "parent" section and OUT/MODEL.md names the parent, the data, the
//      steps, the time and the before/after table.
// The base data: `replay`, else the folder BASE's config.json records for its transformer when it
// exists on this machine. Errors (momask::Error) name the folder or file.
// Data-parallel (`parallel`, DataParallel.h; every rank calls fineTune with the same request, OUT on
// a folder all of them reach): rank 0 alone checks nothing less but writes everything: it stages OUT
// (step 1) and announces the folder, where the others then train with it (step 2, TrainingStage.h:
// global batch = batchSize x ranks, the transformer stage's rules); after training the other ranks
// return (their report holds the stage only) and rank 0 alone measures, writes MODEL.md and renames.
#include <atomic>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/train/TrainingStage.h"

namespace momask::train {

constexpr int kGeneratedRepeats = 10;

struct FineTuneRequest {
    std::filesystem::path base;      // a trained model directory
    std::filesystem::path data;      // the local takes (plain layout) or a dataset folder
    std::filesystem::path out;       // the new model directory (must not exist, or be empty, unless resuming)
    std::filesystem::path replay;    // base data; empty: BASE's recorded transformer data
    std::filesystem::path evaluator; // optional: score generated motions too (step 4)
    double replayShare = 0.5;        // of every batch's rows, in [0, 1); 0: no base data at all
    double valFraction = 0.2;        // of the local takes (at least one)
    int64_t steps = 200;
    double minutes = 15.0;           // time budget (0: none)
    double learningRate = 5e-5;      // peak, after a 20-step warm-up, cosine decay
    int threads = 2;
    int batchSize = 0;               // clips per batch (per rank when data-parallel); 0: the base's
    bool resume = false;
    DataParallel* parallel = nullptr;   // null: this process alone
    const std::atomic<bool>* cancel = nullptr;
    std::function<void(const TrainingProgress&)> onProgress;
    std::FILE* console = stderr;
};

struct TransformerScore {
    double loss = 0.0;       // masked-token cross-entropy, nats
    double accuracy = 0.0;   // top-1 over the masked slots
};

struct ModelScores {
    TransformerScore base, tuned;   // BASE's and OUT's
    int clips = 0;            // of the split they were measured on
};

struct FineTuneReport {
    StageReport stage;
    ModelScores local;                   // on the local val takes
    std::optional<ModelScores> baseTest; // on the base data's test split (when there is base data)
    nlohmann::json generated;            // BenchmarkReport::toJson of step 4; null without an evaluator
    std::vector<std::string> valTakes;   // the local takes held out
    std::filesystem::path replay;        // the base data used (empty: none)
    std::filesystem::path card;          // OUT/MODEL.md
};

FineTuneReport fineTune(const FineTuneRequest& request);

}  // namespace momask::train
