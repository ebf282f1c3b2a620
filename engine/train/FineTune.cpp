#include "engine/train/FineTune.h"

#include <chrono>
#include <cmath>
#include <ctime>
#include <set>
#include <sstream>

#include "engine/benchmark/Benchmark.h"
#include "engine/benchmark/GeneratedSource.h"
#include "engine/benchmark/RealSource.h"
#include "engine/data/Split.h"
#include "engine/features/FeatureCodec.h"
#include "engine/features/FeatureStats.h"
#include "engine/model/ModelDirectory.h"
#include "engine/model/MotionModel.h"
#include "engine/model/MotionTokenizer.h"
#include "engine/model/TensorIO.h"
#include "engine/train/Checkpoint.h"
#include "engine/train/DataParallel.h"
#include "engine/train/FeatureClips.h"
#include "engine/train/TransformerTrainer.h"
#include "engine/util/AtomicFile.h"
#include "engine/util/Error.h"
#include "engine/util/StagedFolder.h"

namespace momask::train {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr int64_t kWarmupSteps = 20;
// How long the other ranks of a data-parallel run wait for rank 0 to copy BASE into OUT.
constexpr std::chrono::seconds kStagingLimit{600};

std::string decimals(double value, int digits) {
    std::ostringstream out;
    out.setf(std::ios::fixed);
    out.precision(digits);
    out << value;
    return out.str();
}

// The model files of `base` (not its training/ folder nor its MODEL.md) into a new `out`.
void copyModelFiles(const fs::path& base, const fs::path& out) {
    fs::create_directories(out);
    for (const fs::directory_entry& entry : fs::directory_iterator(base))
        if (entry.is_regular_file() && entry.path().filename() != "MODEL.md")
            fs::copy_file(entry.path(), out / entry.path().filename(), fs::copy_options::overwrite_existing);
}

fs::path baseData(const FineTuneRequest& r, const model::ModelDirectory& base) {
    if (r.replayShare == 0.0) return {};
    if (!r.replay.empty()) return r.replay;
    const json training = base.hasSection("training") ? base.section("training") : json::object();
    const std::string recorded = training.contains("transformer") ? training["transformer"]["data"].value("source", "") : "";
    if (!recorded.empty() && fs::exists(recorded)) return recorded;
    throw Error(base.configFile().string() + ": the base model's training data (" + (recorded.empty() ? "not recorded" : recorded) +
                ") is not on this machine: give the base data with --replay DIR, or --replay-share 0 to fine-tune without it");
}

TransformerScore scoreModel(const fs::path& modelDir, const FeatureClips& clips, const TrainingOptions& options) {
    const Validation v = validateSavedTransformer(modelDir, clips, options);
    return {v.loss, v.metrics.at("accuracy")};
}

// `tuned`: the model directory being written (OUT, or its partial folder).
ModelScores scoreBoth(const FineTuneRequest& r, const fs::path& tuned, const FeatureClips& clips, const TrainingOptions& options) {
    ModelScores s;
    s.clips = static_cast<int>(clips.clips.size());
    s.base = scoreModel(r.base, clips, options);
    s.tuned = scoreModel(tuned, clips, options);
    return s;
}

json generatedScores(const FineTuneRequest& r, const fs::path& tunedDir, const data::Dataset& local) {
    benchmark::EvaluatorSpace space = benchmark::EvaluatorSpace::load(r.evaluator);
    const FeatureClips val = prepareSplit(local, data::Split::Val, space.codec(), space.stats(), r.threads);
    generate::DecodeOptions decoding;
    decoding.steps = 10;   // as `momask eval benchmark`
    benchmark::RealSource real;
    benchmark::GeneratedSource parent("parent", std::make_shared<model::MotionModel>(model::MotionModel::load(r.base)), decoding, space);
    benchmark::GeneratedSource tuned("fine-tuned", std::make_shared<model::MotionModel>(model::MotionModel::load(tunedDir)), decoding,
                                     space);
    benchmark::BenchmarkOptions options;
    options.repeats = kGeneratedRepeats;
    options.pool = 32;
    options.mmTexts = 0;
    options.console = r.console;
    return benchmark::runBenchmark(space, val, {&real, &parent, &tuned}, options).toJson();
}

std::string generatedRows(const json& report) {
    const auto cell = [](const json& metric) {
        return decimals(metric.at("mean").get<double>(), 3) + " ± " + decimals(metric.at("interval").get<double>(), 3);
    };
    std::string rows = "| row | R@1 | matching (higher is better) | FID |\n|---|---:|---:|---:|\n";
    for (const json& row : report.at("rows")) {
        const json& m = row.at("metrics");
        rows += "| " + row.at("name").get<std::string>() + " | " + cell(m.at("top1")) + " | " +
                cell(m.at("matching")) + " | " + cell(m.at("fid")) + " |\n";
    }
    return rows;
}

json scoresJson(const ModelScores& s) {
    const auto one = [](const TransformerScore& v) { return json{{"loss", v.loss}, {"accuracy", v.accuracy}}; };
    return {{"clips", s.clips}, {"before", one(s.base)}, {"after", one(s.tuned)}};
}

std::string changeText(double before, double after) {
    const double percent = 100.0 * (after - before) / before;
    return (percent >= 0 ? "+" : "") + decimals(percent, 1) + " %";
}

std::string scoreRows(const std::string& where, const ModelScores& s) {
    const double accBefore = s.base.accuracy, accAfter = s.tuned.accuracy;
    return "| " + where + " (" + std::to_string(s.clips) + " clips) | validation loss (nats, lower is better) | " + decimals(s.base.loss, 4) +
           " | " + decimals(s.tuned.loss, 4) + " | " + changeText(s.base.loss, s.tuned.loss) + " |\n| | masked-token accuracy | " +
           decimals(accBefore, 4) + " | " + decimals(accAfter, 4) + " | " + changeText(accBefore, accAfter) + " |\n";
}

std::string today() {
    const std::time_t now = std::time(nullptr);
    char text[16];
    std::strftime(text, sizeof text, "%Y-%m-%d", std::gmtime(&now));
    return text;
}

std::string modelCard(const FineTuneRequest& r, const FineTuneReport& report) {
    const StageReport& st = report.stage;
    const int ranks = r.parallel ? r.parallel->worldSize() : 1;
    const std::string batch = ranks == 1 ? std::to_string(st.options.batchSize) + " clips"
                                         : std::to_string(ranks) + " x " + std::to_string(st.options.batchSize) +
                                               " clips (data-parallel over " + std::to_string(ranks) + " ranks)";
    std::string held;
    for (const std::string& take : report.valTakes) held += (held.empty() ? "" : ", ") + ("`" + take + "`");
    std::string card = "# Fine-tuned model `" + r.out.filename().string() + "`\n\n";
    card += "Fine-tuned on " + today() + " from the parent model **`" + fs::absolute(r.base).string() +
            "`** (its MODEL.md gives the parent's data, licence and training) by\n\n    momask finetune --base " + r.base.string() +
            " --data " + r.data.string() + " --out " + r.out.string() + "\n\n";
    card += "## Data\n\n";
    card += "- Local takes: `" + fs::absolute(r.data).string() + "`: " + std::to_string(st.trainClips) + " train clips (" +
            decimals(st.trainHours * 60.0, 1) + " min), " + std::to_string(st.valClips) + " val clips from the held-out take(s) " + held +
            " (mirrored copies included).\n";
    if (report.replay.empty())
        card += "- No replay of the parent's data.\n";
    else
        card += "- Replay: " + decimals(100.0 * r.replayShare, 0) + " % of every batch from the train split of `" +
                fs::absolute(report.replay).string() + "`, the parent's data, so that the model keeps what it knew.\n";
    card += "- Licence: the local takes' own terms, plus the parent's (its weights and replayed data, see its MODEL.md).\n\n";
    card += "## Training\n\n";
    card += "The transformer and its text encoder, starting from the parent's weights; the motion tokenizer, feature statistics "
            "and root refiner are the parent's, unchanged. " +
            std::to_string(st.result.step) + " of " + std::to_string(st.options.steps) + " steps of " +
            batch + " (" + stopReasonName(st.result.reason) + "), peak learning rate " +
            decimals(st.options.learningRate, 5) + " after " + std::to_string(st.options.warmupSteps) + " warm-up steps, cosine decay, " +
            std::to_string(st.options.threads) + (ranks == 1 ? " threads: " : " threads per rank: ") + formatDuration(st.result.seconds) + ". Validated once, at the end, so the "
            "held-out takes chose no checkpoint.\n\n";
    card += "## Before and after\n\nMasked-token validation of the transformer (fixed batches and masks, the same for both models).\n\n";
    card += "| measured on | metric | parent | fine-tuned | change |\n|---|---|---:|---:|---:|\n";
    card += scoreRows("local held-out takes", report.local);
    if (report.baseTest) card += scoreRows("parent's test split", *report.baseTest);
    if (!report.generated.is_null()) {
        card += "\nGenerated motions for the held-out takes' captions, measured against them with the evaluator `" +
                fs::absolute(r.evaluator).string() + "` (" + std::to_string(kGeneratedRepeats) + " repeats of " +
                std::to_string(report.generated.at("samples_per_repeat").get<int>()) + " samples, pool " +
                std::to_string(report.generated.at("pool").get<int>()) + ", 10 decoding steps, guidance 4; mean ± 95 % interval):\n\n";
        card += generatedRows(report.generated);
    }
    return card;
}

}  // namespace

FineTuneReport fineTune(const FineTuneRequest& r) {
    const model::ModelDirectory base(r.base);
    for (model::ModelPart part : {model::ModelPart::Stats, model::ModelPart::MotionTokenizer, model::ModelPart::Transformer,
                                  model::ModelPart::TextEncoder})
        base.require(part);
    if (fs::exists(r.out) && fs::equivalent(r.out, r.base))
        throw Error(r.out.string() + ": the fine-tuned model needs its own directory, not the base model's");
    if (!(r.replayShare >= 0.0 && r.replayShare < 1.0))
        throw Error("--replay-share " + std::to_string(r.replayShare) + ": must be in [0, 1)");
    if (!(r.valFraction > 0.0 && r.valFraction < 1.0))
        throw Error("--val-share " + std::to_string(r.valFraction) + ": must be in (0, 1)");
    if (r.steps < 1) throw Error("--steps " + std::to_string(r.steps) + ": must be at least 1");
    if (!(r.minutes >= 0.0)) throw Error("--minutes " + std::to_string(r.minutes) + ": must be >= 0 (0: no time limit)");
    if (!(r.learningRate > 0.0)) throw Error("--lr " + std::to_string(r.learningRate) + ": must be > 0");
    if (!r.evaluator.empty() && !fs::is_directory(r.evaluator)) throw Error(r.evaluator.string() + ": no evaluator model directory here");
    // Everything the run reads is checked before OUT is made: a failed start leaves nothing behind.
    const auto requireData = [](const fs::path& path) {
        if (!fs::is_regular_file(path / "dataset.bin") && !fs::is_directory(path))
            throw Error(path.string() + ": neither a dataset folder (with dataset.bin) nor a folder of takes");
    };
    requireData(r.data);
    FineTuneReport report;
    report.replay = baseData(r, base);
    if (!report.replay.empty()) requireData(report.replay);

    // A new OUT is written in a partial folder beside it and renamed at the end (StagedFolder.h); a
    // resumed one is written in place, where its checkpoint is. The other ranks of a data-parallel
    // run train in the folder rank 0 announces.
    const bool lead = !r.parallel || r.parallel->rank() == 0;
    std::optional<StagedFolder> staged;
    fs::path work = r.out;
    if (lead) {
        const bool continuing = r.resume && hasCheckpoint(r.out / "training" / "transformer" / "latest");
        if (!continuing) {
            staged.emplace(r.out, "choose a new directory, or resume a stopped fine-tune into it");
            copyModelFiles(r.base, staged->path());
            work = staged->path();
        }
        if (r.parallel) r.parallel->announce("finetune folder", work.string());
    } else {
        work = r.parallel->awaitRank(0, "finetune folder", kStagingLimit);
    }

    StageRequest s;
    s.data = r.data;
    s.model = work;
    s.overrides = {{"training", {{"learning_rate", r.learningRate}, {"warmup_steps", std::min(kWarmupSteps, r.steps - 1)},
                                 {"validate_every", r.steps}, {"log_every", 10}}}};
    s.steps = r.steps;
    if (r.minutes > 0) s.minutes = r.minutes;
    s.threads = r.threads;
    if (r.batchSize > 0) s.batchSize = r.batchSize;
    s.resume = work == r.out;   // OUT itself only when its checkpoint is resumed
    s.cancel = r.cancel;
    s.onProgress = r.onProgress;
    s.console = lead ? r.console : nullptr;
    s.parallel = r.parallel;
    s.startFromModel = true;
    s.replay = report.replay;
    s.replayShare = report.replay.empty() ? 0.0 : r.replayShare;
    s.takeValFraction = r.valFraction;
    report.stage = runStage(Stage::Transformer, s);
    if (!lead) return report;

    // Scores of both models, on the same clips and batches.
    data::Dataset local = loadStageDataset(r.data, work / "training" / "dataset", nullptr);
    data::splitByTake(local.clips, r.valFraction, report.stage.options.minFrames);
    std::set<std::string> held;
    for (size_t i : local.indicesOf(data::Split::Val)) held.insert(local.clips[i].source);
    report.valTakes.assign(held.begin(), held.end());
    const features::FeatureCodec codec(local.clips.front().motion.skeleton());
    const features::FeatureStats stats = features::FeatureStats::load(base.file(model::ModelPart::Stats));
    report.local = scoreBoth(r, work, prepareSplit(local, data::Split::Val, codec, stats, r.threads), report.stage.options);
    if (!report.replay.empty()) {
        const data::Dataset parentData = loadStageDataset(report.replay, work / "training" / "replay", nullptr);
        const FeatureClips test = prepareSplit(parentData, data::Split::Test, codec, stats, r.threads);
        if (!test.clips.empty()) report.baseTest = scoreBoth(r, work, test, report.stage.options);
    }

    if (!r.evaluator.empty()) report.generated = generatedScores(r, work, local);

    const model::ModelDirectory out(work);
    json parent = {{"model", fs::absolute(r.base).string()},
                   {"data", fs::absolute(r.data).string()},
                   {"replay", report.replay.empty() ? "" : fs::absolute(report.replay).string()},
                   {"replay_share", s.replayShare},
                   {"val_takes", report.valTakes},
                   {"local_val", scoresJson(report.local)}};
    if (report.baseTest) parent["parent_test"] = scoresJson(*report.baseTest);
    if (!report.generated.is_null()) parent["generated"] = report.generated;
    out.setSection("parent", parent);
    writeFileAtomically(work / "MODEL.md", modelCard(r, report));
    if (staged) staged->commit();
    report.card = r.out / "MODEL.md";
    return report;
}

}  // namespace momask::train
