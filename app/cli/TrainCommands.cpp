// momask train tokenizer|transformer|refiner|evaluator --data DIR --model DIR [--steps N] [--batch B] [--minutes M]
//              [--resume] [--threads T] [--config JSON|FILE] [--t5 DIR]
// momask finetune --base MODEL_DIR --data DIR --out MODEL_DIR [--replay DIR] [--evaluator DIR] [--replay-share S] [--val-share V]
//                 [--steps N] [--minutes M] [--lr LR] [--threads T] [--batch B] [--resume]
// Ctrl-C stops cleanly after the current step with a checkpoint (a second Ctrl-C kills).
// Data-parallel: `momask train` or `momask finetune` started by torchrun's environment contract (RANK, WORLD_SIZE,
// MASTER_ADDR, MASTER_PORT; engine/train/DataParallel.h) is one rank of a run; rank 0 prints and
// writes, the others are silent. scripts/train-distributed.sh N starts N ranks on this machine.
#include <atomic>
#include <csignal>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "app/cli/Command.h"
#include "engine/train/DataParallel.h"
#include "engine/train/FineTune.h"
#include "engine/train/TrainingStage.h"
#include "engine/util/AtomicFile.h"
#include "engine/util/Error.h"

namespace momask::cli {
namespace {

std::atomic<bool> interrupted{false};

void onInterrupt(int) {
    interrupted = true;
    std::signal(SIGINT, SIG_DFL);
}

struct TrainArgs {
    std::string data, model, config, t5;
    int64_t steps = 0;
    int batch = 0, threads = 0;
    double minutes = 0.0;
    bool resume = false;
};

nlohmann::json parseOverrides(const std::string& text) {
    if (text.empty()) return nlohmann::json::object();
    const size_t first = text.find_first_not_of(" \t\r\n");
    const bool inlineJson = first != std::string::npos && text[first] == '{';
    const std::string source = inlineJson ? "--config" : text;
    try {
        return nlohmann::json::parse(inlineJson ? text : readFileBytes(text));
    } catch (const nlohmann::json::exception& e) {
        throw Error(source + ": not valid JSON (" + e.what() + ")");
    }
}

// This process's rank of the data-parallel run the environment describes (DataParallel.h), or null.
std::unique_ptr<train::DataParallel> joinLaunch() {
    const std::optional<train::DistributedLaunch> launch = train::DistributedLaunch::fromEnvironment();
    if (!launch) return nullptr;
    auto parallel = std::make_unique<train::DataParallel>(*launch);
    std::fprintf(stderr, "rank %d of %d (local rank %d), store %s:%d, collective timeout %lld s\n", launch->rank, launch->worldSize,
                 launch->localRank, launch->masterAddress.c_str(), launch->masterPort,
                 static_cast<long long>(launch->timeout.count() / 1000));
    return parallel;
}

void run(train::Stage stage, const TrainArgs& a) {
    train::StageRequest request;
    request.data = a.data;
    request.model = a.model;
    request.overrides = parseOverrides(a.config);
    if (a.steps > 0) request.steps = a.steps;
    if (a.batch > 0) request.batchSize = a.batch;
    if (a.minutes > 0) request.minutes = a.minutes;
    if (a.threads > 0) request.threads = a.threads;
    request.resume = a.resume;
    request.hfT5 = a.t5;
    request.cancel = &interrupted;
    const std::unique_ptr<train::DataParallel> parallel = joinLaunch();
    request.parallel = parallel.get();
    if (parallel && parallel->rank() > 0) request.console = nullptr;
    std::signal(SIGINT, onInterrupt);
    const train::StageReport report = train::runStage(stage, request);
    std::signal(SIGINT, SIG_DFL);
    if (parallel && parallel->rank() > 0) return;

    const train::TrainingResult& r = report.result;
    std::printf("%s: %s at step %lld/%lld in %s (data ready in %.1f s)\n", train::stageName(stage), train::stopReasonName(r.reason),
                static_cast<long long>(r.step), static_cast<long long>(report.options.steps),
                train::formatDuration(r.seconds).c_str(), report.prepareSeconds);
    std::printf("parameters       %.2f M\n", static_cast<double>(report.parameters) / 1e6);
    std::printf("train clips      %lld (%.2f h; %lld dropped, shorter than %d frames), val clips %lld\n",
                static_cast<long long>(report.trainClips), report.trainHours, static_cast<long long>(report.droppedClips),
                report.options.minFrames, static_cast<long long>(report.valClips));
    std::printf("best val loss    %.4f (last %.4f)\n", r.bestValLoss, r.valLoss);
    for (const auto& file : report.written) std::printf("wrote            %s\n", file.c_str());
    std::printf("checkpoints      %s\n", r.latest.parent_path().c_str());
}

void addStage(CLI::App* group, train::Stage stage, const std::string& description, const std::string& sections) {
    static TrainArgs args[4];
    TrainArgs& a = args[static_cast<int>(stage)];
    CLI::App* cmd = group->add_subcommand(train::stageName(stage), description);
    cmd->add_option("--data", a.data, "dataset folder (the --out of `momask dataset build`) or a folder of takes")->required();
    cmd->add_option("--model", a.model, "model directory to train into (created when needed)")->required();
    cmd->add_option("--steps", a.steps, "optimiser steps in all (default: the stage's, see --config)")->check(CLI::PositiveNumber);
    cmd->add_option("--batch", a.batch, "clips per batch, per rank of a data-parallel run (global batch = B x WORLD_SIZE)")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--minutes", a.minutes, "time budget: stop cleanly with a checkpoint after M minutes")->check(CLI::PositiveNumber);
    cmd->add_flag("--resume", a.resume, "continue from MODEL/training/STAGE/latest exactly where it stopped");
    cmd->add_option("--threads", a.threads, "CPU threads for torch, per rank of a data-parallel run (default 2)")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--config", a.config, "JSON overrides, inline or a file, merged onto the defaults: " + sections);
    if (stage == train::Stage::Transformer)
        cmd->add_option("--t5", a.t5, "a Hugging Face T5 v1.1 folder to use frozen instead of training our text encoder")
            ->check(CLI::ExistingDirectory);
    cmd->callback([stage, &a] { run(stage, a); });
}

void printScores(const char* where, const train::ModelScores& s) {
    std::printf("%-22s %4d clips   val loss %.4f -> %.4f (%+.1f %%)   accuracy %.4f -> %.4f\n", where, s.clips, s.base.loss,
                s.tuned.loss, 100.0 * (s.tuned.loss - s.base.loss) / s.base.loss, s.base.accuracy, s.tuned.accuracy);
}

void runFineTune(train::FineTuneRequest request) {
    const std::unique_ptr<train::DataParallel> parallel = joinLaunch();
    request.parallel = parallel.get();
    if (parallel && parallel->rank() > 0) request.console = nullptr;
    request.cancel = &interrupted;
    std::signal(SIGINT, onInterrupt);
    const train::FineTuneReport report = train::fineTune(request);
    std::signal(SIGINT, SIG_DFL);
    if (parallel && parallel->rank() > 0) return;
    const train::TrainingResult& r = report.stage.result;
    std::printf("finetune: %s at step %lld/%lld in %s\n", train::stopReasonName(r.reason), static_cast<long long>(r.step),
                static_cast<long long>(report.stage.options.steps), train::formatDuration(r.seconds).c_str());
    std::printf("local data             %lld train clips, %lld val clips (held-out takes:", static_cast<long long>(report.stage.trainClips),
                static_cast<long long>(report.stage.valClips));
    for (const std::string& take : report.valTakes) std::printf(" %s", take.c_str());
    std::printf(")\n");
    printScores("local held-out takes", report.local);
    if (report.baseTest) printScores("parent's test split", *report.baseTest);
    for (const nlohmann::json& row : report.generated.is_null() ? nlohmann::json::array() : report.generated.at("rows"))
        std::printf("generated: %-11s  R@1 %.3f  matching %.3f  FID %.2f\n", row.at("name").get<std::string>().c_str(),
                    row.at("metrics").at("top1").at("mean").get<double>(), row.at("metrics").at("matching").at("mean").get<double>(),
                    row.at("metrics").at("fid").at("mean").get<double>());
    std::printf("wrote                  %s\n", report.card.c_str());
}

}  // namespace

void addFineTuneCommand(CLI::App& app) {
    static train::FineTuneRequest request;
    static std::string base, data, out, replay, evaluator;
    CLI::App* cmd = app.add_subcommand(
        "finetune", "Fine-tune a model's transformer on your own takes, replaying some of its base data (a new model directory)");
    cmd->add_option("--base", base, "the model directory to start from")->required()->check(CLI::ExistingDirectory);
    cmd->add_option("--data", data, "your takes on the model skeleton (`momask dataset import`), or a dataset folder")
        ->required()->check(CLI::ExistingDirectory);
    cmd->add_option("--out", out, "the new model directory (it appears when the fine-tune is done; with --resume, a stopped one)")->required();
    cmd->add_option("--replay", replay, "the base model's data (default: the folder its config.json records, when present)");
    cmd->add_option("--evaluator", evaluator, "also score generated motions for the held-out takes (e.g. assets/models/evaluator)")
        ->check(CLI::ExistingDirectory);
    cmd->add_option("--replay-share", request.replayShare, "share of every batch drawn from the base data (0: none)")
        ->check(CLI::Range(0.0, 0.95))->capture_default_str();
    cmd->add_option("--val-share", request.valFraction, "share of your takes held out to measure on (at least one)")
        ->check(CLI::Range(0.01, 0.9))->capture_default_str();
    cmd->add_option("--steps", request.steps, "optimiser steps")->check(CLI::PositiveNumber)->capture_default_str();
    cmd->add_option("--minutes", request.minutes, "time budget (stops cleanly with a checkpoint)")->check(CLI::NonNegativeNumber)->capture_default_str();
    cmd->add_option("--lr", request.learningRate, "peak learning rate")->check(CLI::PositiveNumber)->capture_default_str();
    cmd->add_option("--threads", request.threads, "CPU threads for torch, per rank of a data-parallel run")
        ->check(CLI::PositiveNumber)->capture_default_str();
    cmd->add_option("--batch", request.batchSize, "clips per batch, per rank of a data-parallel run (default: the base model's)")
        ->check(CLI::PositiveNumber);
    cmd->add_flag("--resume", request.resume, "continue a stopped fine-tune in --out");
    cmd->callback([] {
        request.base = base;
        request.data = data;
        request.out = out;
        request.replay = replay;
        request.evaluator = evaluator;
        runFineTune(request);
    });
}

void addTrainCommands(CLI::App& app) {
    CLI::App* group = app.add_subcommand("train", "Train the parts of a model directory (tokenizer first, then transformer; refiner any time)");
    group->require_subcommand(1);
    addStage(group, train::Stage::Tokenizer,
             "Train the motion tokenizer (and the caption tokenizer and feature stats when the model has none)",
             "{\"training\": {...}, \"tokenizer\": {...}, \"text_tokenizer\": {\"vocab_size\": N}}");
    addStage(group, train::Stage::Transformer, "Train the masked transformer and its text encoder on the trained tokenizer",
             "{\"training\": {...}, \"transformer\": {...}, \"text_encoder\": {...}}");
    addStage(group, train::Stage::Refiner, "Train the root refiner (root velocity from the body's motion)",
             "{\"training\": {...}, \"refiner\": {...}}");
    addStage(group, train::Stage::Evaluator,
             "Train the motion-text evaluator of `momask eval benchmark` in its own model directory",
             "{\"training\": {...}, \"evaluator\": {...}, \"text_tokenizer\": {\"vocab_size\": N}}");

    static TrainArgs words;
    CLI::App* cmd = group->add_subcommand(
        "words", "Write caption_words.txt (the words the text encoder learnt, which generation rewords prompts into) for a model "
                 "trained before the file existed, from its training data");
    cmd->add_option("--data", words.data, "the dataset the model's transformer was trained on")->required();
    cmd->add_option("--model", words.model, "model directory")->required()->check(CLI::ExistingDirectory);
    cmd->add_option("--threads", words.threads, "CPU threads for torch (default 2)")->check(CLI::PositiveNumber);
    cmd->callback([] {
        train::StageRequest request;
        request.data = words.data;
        request.model = words.model;
        if (words.threads > 0) request.threads = words.threads;
        std::printf("wrote %s\n", train::writeCaptionWords(request).c_str());
    });
}

}  // namespace momask::cli
