// momask eval text-usage --data DATASET [--model DIR] [--batches N] [--threads T]
//   How much the model's transformer uses the text: its masked-token cross-entropy on fixed batches of
//   whole validation clips (TransformerTrainer's validation batches and masks) with the captions, and
//   with the text features zeroed (the unconditional branch of classifier-free guidance). The gap, in
//   nats per masked token, is what the text is worth to the model; 0 means it ignores the prompt.
#include <cstdio>
#include <filesystem>
#include <string>

#include "app/cli/Command.h"
#include "engine/data/Split.h"
#include "engine/features/FeatureCodec.h"
#include "engine/features/FeatureStats.h"
#include "engine/model/ModelDirectory.h"
#include "engine/model/MotionModel.h"
#include "engine/train/FeatureClips.h"
#include "engine/train/TrainingStage.h"
#include "engine/train/TransformerTrainer.h"

namespace momask::cli {
namespace {

namespace fs = std::filesystem;

struct TextUsageArgs {
    std::string data, model;
    int batches = 16, threads = 2;
};

void run(const TextUsageArgs& a) {
    const fs::path modelDir = a.model.empty() ? model::defaultModelDirectory(model::executableDirectory()) : fs::path(a.model);
    const model::ModelDirectory dir(modelDir);
    torch::set_num_threads(a.threads);
    const data::Dataset dataset = train::loadStageDataset(a.data, fs::path(a.data) / "cache", stdout);
    const features::FeatureCodec codec(dataset.clips.front().motion.skeleton());
    const features::FeatureStats stats = features::FeatureStats::load(dir.file(model::ModelPart::Stats));
    const train::FeatureClips val = train::prepareSplit(dataset, data::Split::Val, codec, stats, a.threads);
    train::TrainingOptions options;
    options.validationBatches = a.batches;
    options.threads = a.threads;
    const train::Validation v = train::validateSavedTransformer(modelDir, val, options);
    std::printf("%s on %zu val clips, %d batches of %d: cross-entropy %.4f with the text, %.4f with it zeroed: "
                "text gap %.4f nats per masked token (accuracy %.1f %%)\n",
                modelDir.c_str(), val.clips.size(), a.batches, options.batchSize, v.loss, v.metrics.at("loss_without_text"),
                v.metrics.at("text_gap"), 100.0 * v.metrics.at("accuracy"));
}

}  // namespace

void addEvalTextUsageCommand(CLI::App& evalGroup) {
    static TextUsageArgs a;
    CLI::App* cmd = evalGroup.add_subcommand("text-usage", "How much the transformer uses the text (val cross-entropy with vs without it)");
    cmd->add_option("--data", a.data, "dataset folder (the --out of `momask dataset build`)")->required()->check(CLI::ExistingDirectory);
    cmd->add_option("--model", a.model, "model directory (default: the shipped model)");
    cmd->add_option("--batches", a.batches, "validation batches of 32 clips")->check(CLI::Range(1, 1000));
    cmd->add_option("--threads", a.threads, "CPU threads")->check(CLI::PositiveNumber);
    cmd->callback([] { run(a); });
}

}  // namespace momask::cli
