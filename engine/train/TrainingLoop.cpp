#include "engine/train/TrainingLoop.h"

#include "engine/train/TrainingTask.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>

#include "engine/model/JsonFields.h"
#include "engine/train/Checkpoint.h"
#include "engine/train/DataParallel.h"
#include "engine/util/Error.h"
#include "engine/util/SecondsSince.h"

namespace momask::train {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

void setTraining(const std::vector<NamedModule>& modules, bool on) {
    for (const auto& item : modules) item.second->train(on);
}

// "the model config differs from the checkpoint's at /width (checkpoint 256, now 128)".
std::string configDifference(const nlohmann::json& saved, const nlohmann::json& now) {
    const nlohmann::json patch = nlohmann::json::diff(saved, now);
    if (patch.empty()) return "";
    const std::string pointer = patch[0].value("path", "");
    const nlohmann::json::json_pointer at(pointer);
    const std::string before = saved.contains(at) ? saved.at(at).dump() : "absent";
    const std::string after = now.contains(at) ? now.at(at).dump() : "absent";
    return pointer + " (checkpoint " + before + ", now " + after + ")";
}

std::string metricsText(const std::map<std::string, double>& metrics) {
    std::string text;
    char item[96];
    for (const auto& [name, value] : metrics) {
        std::snprintf(item, sizeof item, "  %s %.4g", name.c_str(), value);
        text += item;
    }
    return text;
}

std::vector<torch::Tensor> buffersOf(const std::vector<NamedModule>& modules) {
    std::vector<torch::Tensor> buffers;
    for (const auto& item : modules)
        for (const torch::Tensor& b : item.second->buffers()) buffers.push_back(b);
    return buffers;
}

// One all-reduce of every gradient and the step's scalars, averaged over the ranks: the gradients
// are written back (an undefined one counts as zeros), the scalars returned averaged.
std::vector<double> averageGradients(DataParallel& parallel, std::vector<torch::Tensor>& parameters,
                                     const std::vector<double>& scalars, int64_t step) {
    std::vector<torch::Tensor> pieces;
    for (const torch::Tensor& p : parameters)
        pieces.push_back(p.grad().defined() ? p.grad().reshape({-1}) : torch::zeros({p.numel()}, p.options()));
    pieces.push_back(torch::tensor(scalars, torch::kFloat64).to(torch::kFloat32));
    torch::Tensor flat = torch::cat(pieces);
    parallel.average(flat, "the gradient all-reduce of step " + std::to_string(step + 1));
    int64_t offset = 0;
    for (torch::Tensor& p : parameters) {
        const torch::Tensor averaged = flat.narrow(0, offset, p.numel()).view(p.sizes());
        if (p.grad().defined()) p.mutable_grad().copy_(averaged);
        else p.mutable_grad() = averaged.clone();
        offset += p.numel();
    }
    const torch::Tensor tail = flat.narrow(0, offset, static_cast<int64_t>(scalars.size())).to(torch::kFloat64).contiguous();
    return std::vector<double>(tail.data_ptr<double>(), tail.data_ptr<double>() + tail.numel());
}

class JsonLog {
public:
    JsonLog(const fs::path& path, bool append) : file_(std::fopen(path.c_str(), append ? "a" : "w")) {
        if (!file_) throw Error(path.string() + ": cannot open the training log for writing");
    }
    ~JsonLog() { std::fclose(file_); }
    JsonLog(const JsonLog&) = delete;
    JsonLog& operator=(const JsonLog&) = delete;
    void write(const nlohmann::json& record) {
        std::fprintf(file_, "%s\n", record.dump().c_str());
        std::fflush(file_);
    }

private:
    std::FILE* file_;
};

}  // namespace

const char* stopReasonName(StopReason reason) {
    switch (reason) {
        case StopReason::Completed: return "completed";
        case StopReason::TimeBudget: return "time budget";
        case StopReason::Cancelled: return "cancelled";
    }
    return "?";
}

uint64_t stepSeed(uint64_t seed, int64_t step) {
    // splitmix64 of the pair: well spread for neighbouring steps and seeds.
    uint64_t z = seed * 0x9E3779B97F4A7C15ull + static_cast<uint64_t>(step) + 0x632BE59BD9B4E019ull;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return (z ^ (z >> 31)) & 0x7FFFFFFFFFFFFFFFull;   // torch seeds are used as int64 in places
}

TrainingLoop::TrainingLoop(TrainingOptions options, LoopControl control)
    : options_(std::move(options)), control_(std::move(control)) {
    options_.validate();
}

TrainingResult TrainingLoop::run(TrainingTask& task) {
    torch::set_num_threads(options_.threads);
    DataParallel* parallel = control_.parallel;
    const bool lead = !parallel || parallel->rank() == 0;   // writes checkpoints, the log and progress
    std::FILE* console = lead ? control_.console : nullptr;
    const BatchShard shard = parallel ? BatchShard{parallel->rank(), parallel->worldSize()} : BatchShard{};
    fs::create_directories(control_.folder);
    TrainingResult result;
    result.latest = control_.folder / "latest";
    const fs::path bestFolder = control_.folder / "best";

    const std::vector<NamedModule> modules = task.modules();
    std::vector<torch::Tensor> parameters = task.parameters();
    torch::optim::AdamW optimizer(parameters, torch::optim::AdamWOptions(options_.learningRate)
                                                  .betas({options_.beta1, options_.beta2})
                                                  .weight_decay(options_.weightDecay));

    CheckpointState state;
    state.stage = task.stage();
    state.config = task.config();
    state.training = options_.toJson();
    double priorSeconds = 0.0;
    if (control_.resume) {
        if (!hasCheckpoint(result.latest)) throw Error(result.latest.string() + ": nothing to resume (no checkpoint here)");
        const CheckpointState saved = readCheckpointState(result.latest);
        if (saved.stage != state.stage)
            throw Error(result.latest.string() + ": a " + saved.stage + " checkpoint, not a " + state.stage + " one");
        const std::string difference = configDifference(saved.config, state.config);
        if (!difference.empty())
            throw Error(result.latest.string() + ": the model config differs from the checkpoint's at " + difference);
        loadCheckpoint(result.latest, modules, &optimizer);
        state.step = saved.step;
        state.valLoss = saved.valLoss;
        state.bestValLoss = saved.bestValLoss;
        priorSeconds = saved.elapsedSeconds;
    } else if (hasCheckpoint(result.latest)) {
        throw Error(result.latest.string() + ": a checkpoint exists (step " + std::to_string(readCheckpointState(result.latest).step) +
                    "); resume it (--resume) or delete " + control_.folder.string() + " to start over");
    }
    if (hasCheckpoint(bestFolder)) result.best = bestFolder;
    std::unique_ptr<JsonLog> log = lead ? std::make_unique<JsonLog>(control_.folder / "log.jsonl", control_.resume) : nullptr;
    const std::vector<torch::Tensor> buffers = buffersOf(modules);
    if (parallel) {
        std::vector<torch::Tensor> start = parameters;
        start.insert(start.end(), buffers.begin(), buffers.end());
        torch::NoGradGuard noGrad;
        parallel->broadcastFromRankZero(start, "the start (rank 0's parameters to every rank)");
    }

    const auto start = Clock::now();
    const int64_t firstStep = state.step;
    int64_t step = state.step;
    int64_t checkpointStep = control_.resume ? step : -1;
    TrainingProgress progress;
    progress.stage = state.stage;
    progress.totalSteps = options_.steps;
    progress.valLoss = state.valLoss;
    progress.bestValLoss = state.bestValLoss;
    double lossSum = 0.0, trainSeconds = 0.0, allReduceSeconds = 0.0;
    int64_t interval = 0;
    std::map<std::string, double> metricSums;

    const double budget = options_.minutes > 0 ? options_.minutes * 60.0 : std::numeric_limits<double>::infinity();
    const auto publish = [&] {
        progress.step = step;
        progress.elapsedSeconds = secondsSince(start);
        const double rate = step > firstStep ? static_cast<double>(step - firstStep) / progress.elapsedSeconds : 0.0;
        progress.etaSeconds = rate > 0 ? std::min(static_cast<double>(options_.steps - step) / rate,
                                                  std::max(budget - progress.elapsedSeconds, 0.0))
                                       : NAN;
        if (console) std::fprintf(console, "%s\n", progressLine(progress).c_str());
        if (lead && control_.onProgress) control_.onProgress(progress);
    };
    const auto snapshot = [&] {
        progress.loss = lossSum / static_cast<double>(interval);
        progress.stepsPerSecond = trainSeconds > 0 ? static_cast<double>(interval) / trainSeconds : 0.0;
        progress.metrics.clear();
        for (const auto& [name, sum] : metricSums) progress.metrics[name] = sum / static_cast<double>(interval);
        if (parallel) progress.metrics["allreduce_ms"] = 1000.0 * allReduceSeconds / static_cast<double>(interval);
        nlohmann::json record = {{"step", step},
                                 {"lr", progress.learningRate},
                                 {"loss", progress.loss},
                                 {"steps_per_second", progress.stepsPerSecond},
                                 {"elapsed_seconds", priorSeconds + secondsSince(start)}};
        for (const auto& [name, value] : progress.metrics) record[name] = value;
        if (log) log->write(record);
        lossSum = trainSeconds = allReduceSeconds = 0.0;
        interval = 0;
        metricSums.clear();
        publish();
    };
    const auto validateAndSave = [&] {
        setTraining(modules, false);
        Validation validation;
        {
            torch::NoGradGuard noGrad;
            validation = task.validate();
        }
        const bool improved = std::isfinite(validation.loss) &&
                              (!std::isfinite(state.bestValLoss) || validation.loss < state.bestValLoss);
        state.step = step;
        state.valLoss = validation.loss;
        state.valMetrics = validation.metrics;
        if (improved) state.bestValLoss = validation.loss;
        state.elapsedSeconds = priorSeconds + secondsSince(start);
        if (improved) {
            if (lead) saveCheckpoint(bestFolder, modules, nullptr, state);
            result.best = bestFolder;
        }
        if (lead) saveCheckpoint(result.latest, modules, &optimizer, state);
        checkpointStep = step;

        nlohmann::json record = {{"step", step}, {"val_loss", model::numberOrNull(validation.loss)}};
        for (const auto& [name, value] : validation.metrics) record["val_" + name] = value;
        if (log) log->write(record);
        progress.valLoss = validation.loss;
        progress.bestValLoss = state.bestValLoss;
        progress.valMetrics = validation.metrics;
        publish();
        if (console)
            std::fprintf(console, "  validation%s%s\n", metricsText(validation.metrics).c_str(),
                         improved ? "  (best so far, saved)" : "");
    };

    const auto stopWanted = [&]() -> std::optional<StopReason> {
        if (control_.cancel && control_.cancel->load()) return StopReason::Cancelled;
        if (secondsSince(start) >= budget) return StopReason::TimeBudget;
        return std::nullopt;
    };
    result.reason = StopReason::Completed;
    bool stopping = false;
    while (step < options_.steps && !stopping) {
        if (!parallel) {
            if (const std::optional<StopReason> reason = stopWanted()) {
                result.reason = *reason;
                break;
            }
        }
        const auto stepStart = Clock::now();
        progress.learningRate = learningRateAt(options_, step);
        for (auto& group : optimizer.param_groups())
            static_cast<torch::optim::AdamWOptions&>(group.options()).lr(progress.learningRate);
        BatchShard stepShard = shard;
        stepShard.batchSeed = stepSeed(options_.seed, step);
        const uint64_t seed = shard.ranks == 1 ? stepShard.batchSeed : stepSeed(stepShard.batchSeed, shard.rank);
        torch::manual_seed(seed);
        setTraining(modules, true);
        optimizer.zero_grad();
        const StepLoss loss = task.trainStep(step, seed, stepShard);
        double value = loss.loss.item<double>();
        std::map<std::string, double> metrics = loss.metrics;
        if (std::isfinite(value)) loss.loss.backward();
        if (parallel) {
            // [loss, cancelled, time budget spent, metrics in name order]: averaged, a flag is > 0 when any rank raised it.
            const std::optional<StopReason> reason = stopWanted();
            std::vector<double> scalars = {value, reason == StopReason::Cancelled ? 1.0 : 0.0, reason == StopReason::TimeBudget ? 1.0 : 0.0};
            for (const auto& [name, metric] : metrics) scalars.push_back(metric);
            const auto reduceStart = Clock::now();
            const std::vector<double> averaged = averageGradients(*parallel, parameters, scalars, step);
            allReduceSeconds += secondsSince(reduceStart);
            value = averaged[0];
            if (averaged[1] > 0 || averaged[2] > 0) {
                stopping = true;
                result.reason = averaged[1] > 0 ? StopReason::Cancelled : StopReason::TimeBudget;
            }
            size_t i = 3;
            for (auto& item : metrics) item.second = averaged[i++];
        }
        if (!std::isfinite(value))
            throw Error(state.stage + " training diverged at step " + std::to_string(step + 1) + " (loss " + std::to_string(value) +
                        "); lower training.learning_rate or resume from " + result.latest.string());
        if (options_.gradientClip > 0) torch::nn::utils::clip_grad_norm_(parameters, options_.gradientClip);
        optimizer.step();
        if (parallel && !buffers.empty()) parallel->broadcastFromRankZero(buffers, "the buffers of step " + std::to_string(step + 1));
        ++step;
        trainSeconds += secondsSince(stepStart);
        lossSum += value;
        ++interval;
        for (const auto& [name, metric] : metrics) metricSums[name] += metric;
        if (step % options_.logEvery == 0 || step == options_.steps) snapshot();
        if (step % options_.validateEvery == 0 || step == options_.steps) validateAndSave();
    }
    if (interval > 0) snapshot();
    if (step != checkpointStep) validateAndSave();
    if (parallel) parallel->barrier("the end (rank 0 writes the final checkpoint)");

    result.step = step;
    result.valLoss = state.valLoss;
    result.bestValLoss = state.bestValLoss;
    result.seconds = secondsSince(start);
    return result;
}

}  // namespace momask::train
