#pragma once
// One training stage of a model directory, end to end: the dataset, the feature statistics, the
// configuration (defaults, or the checkpoint's on resume, with overrides), the TrainingLoop, and
// the export of the best weights into the model directory (ModelDirectory.h). The `momask train`
// commands and the app's fine-tune panel call this.
//
//   tokenizer    trains the sentencepiece caption tokenizer on the train captions when the model
//                has none (vocabulary: "text_tokenizer": {"vocab_size"}), computes
//                stats.safetensors when absent, trains the motion tokenizer;
//                writes tokenizer.model, stats.safetensors, tokenizer.safetensors.
//   transformer  needs tokenizer.safetensors (and tokenizer.model unless a HF T5 is given);
//                trains the masked transformer with our text encoder (jointly) or a frozen HF T5;
//                writes transformer.safetensors and text_encoder.{json,safetensors} (and, when it
//                trains the caption tokenizer anew on the crops' captions, tokenizer.model and
//                caption_words.txt).
//   refiner      trains the root refiner; writes refiner.safetensors.
//   evaluator    the motion-text evaluator, in its own model directory: trains its caption
//                tokenizer and computes stats.safetensors when absent (as the tokenizer stage);
//                writes tokenizer.model, stats.safetensors, evaluator.safetensors.
// A stage that trains the caption tokenizer also writes caption_words.txt, the words of its captions.
// Every stage records the skeleton, fps, "features" ({"layout_version", "joints", "dim"}), its
// part's config section and a "training" entry ({"<stage>": {"options", "steps", "seconds",
// "stopped", "best_val_loss", "val_metrics", "parameters", "data"}}) in config.json. Statistics
// already in the model directory are reused, so every part sees the same normalisation; a model
// directory made for another skeleton is refused.
//
// Checkpoints and the log live in MODEL/training/<stage>/ (TrainingLoop.h); they are not part of
// the shared model. A run that creates MODEL and fails before its first checkpoint (a bad --config,
// missing data) removes MODEL again; once a checkpoint is written MODEL stays, to be resumed. A dataset given as a root of takes is built once and cached in
// MODEL/training/dataset/.
#include <atomic>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/data/Dataset.h"
#include "engine/train/TrainingLoop.h"
#include "engine/train/TrainingOptions.h"

namespace momask::train {

enum class Stage { Tokenizer, Transformer, Refiner, Evaluator };
const char* stageName(Stage stage);   // "tokenizer", "transformer", "refiner", "evaluator"

// The default TrainingOptions of each stage (sized for a 2-core CPU; see the .cpp for the numbers).
TrainingOptions defaultTrainingOptions(Stage stage);

struct StageRequest {
    std::filesystem::path data;    // a dataset folder (dataset.bin) or a root of takes
    std::filesystem::path model;   // the model directory (created when needed; removed again when a
                                   // run that created it fails before its first checkpoint)
    // Merged onto the defaults (or, on resume, the checkpoint's settings) as a JSON merge patch:
    // {"training": {...}} plus, per stage, "tokenizer" and "text_tokenizer" | "transformer" and
    // "text_encoder" | "refiner" | "evaluator" and "text_tokenizer". Unknown keys and fields are errors naming them.
    nlohmann::json overrides = nlohmann::json::object();
    std::optional<int64_t> steps;        // shortcuts for training.steps, .batch_size, .minutes, .threads
    std::optional<int> batchSize;
    std::optional<double> minutes;
    std::optional<int> threads;
    bool resume = false;
    std::filesystem::path hfT5;    // transformer: a Hugging Face T5 v1.1 folder, used frozen
    // Fine-tuning (FineTune.h), transformer stage only:
    bool startFromModel = false;   // start from the model directory's transformer and text encoder
                                   // (their configs: no "transformer"/"text_encoder" overrides)
    std::filesystem::path replay;  // base data whose train split is replayed (TransformerTrainer.h)
    double replayShare = 0.0;      // of each train batch's rows
    double takeValFraction = 0.0;  // > 0: `data` is split by take instead (data::splitByTake)
    const std::atomic<bool>* cancel = nullptr;
    std::function<void(const TrainingProgress&)> onProgress;
    std::FILE* console = stderr;   // notes and progress lines; nullptr: silent
    // Data-parallel training (TrainingLoop.h, DataParallel.h): rank r prepares after rank r - 1 (so
    // that rank 0 alone builds the dataset cache, stats and caption tokenizer, which the others then
    // read), every rank waits for the last one before the first step, and ranks other than 0 write
    // nothing into the model directory after training (rank 0 exports). null: one process.
    DataParallel* parallel = nullptr;
};

struct StageReport {
    TrainingResult result;
    TrainingOptions options;
    nlohmann::json config;                          // the part's hyper-parameters as trained
    int64_t parameters = 0;                         // trainable parameters
    int64_t trainClips = 0, valClips = 0;           // clips the batchers use
    int64_t droppedClips = 0;                       // train clips shorter than min_frames
    double trainHours = 0.0;                        // of the train clips, at 30 fps
    double prepareSeconds = 0.0;                    // dataset + features before the first step
    std::vector<std::filesystem::path> written;     // model files written
};

// The dataset at `path`: a dataset folder (dataset.bin), or a root of takes, built once and cached
// in `cacheDir` (progress notes on `console` when not null).
data::Dataset loadStageDataset(const std::filesystem::path& path, const std::filesystem::path& cacheDir, std::FILE* console);

// Throws momask::Error for user errors (missing inputs, bad overrides, a checkpoint that does not
// match); the message names the file or field. A rank other than 0 returns the result of its loop;
// its `written` is empty.
StageReport runStage(Stage stage, const StageRequest& request);

// caption_words.txt (CaptionVocabulary.h) for a model whose transformer was trained before the
// caption tokenizer wrote it: the captions of its train crops drafted again from `request.data` with
// the run's recorded options and "transformer_crops" (same seed, same captions) and the
// irrelevant-detail sample the vocabulary was trained on. Returns the file written.
std::filesystem::path writeCaptionWords(const StageRequest& request);

}  // namespace momask::train
