#include "engine/train/TrainingStage.h"

#include <chrono>
#include <cmath>
#include <cstdarg>
#include <memory>
#include <set>

#include "engine/data/DatasetBuilder.h"
#include "engine/data/DatasetCache.h"
#include "engine/data/IrrelevantDetail.h"
#include "engine/features/FeatureCodec.h"
#include "engine/features/FeatureStats.h"
#include "engine/lexicon/CaptionVocabulary.h"
#include "engine/model/JsonFields.h"
#include "engine/model/MaskedTransformer.h"
#include "engine/model/ModelDirectory.h"
#include "engine/model/TensorIO.h"
#include "engine/model/TextTokenizer.h"
#include "engine/train/Checkpoint.h"
#include "engine/train/DataParallel.h"
#include "engine/train/EvaluatorTrainer.h"
#include "engine/train/FeatureClips.h"
#include "engine/train/RootRefinerTrainer.h"
#include "engine/train/TokenizerTrainer.h"
#include "engine/train/TransformerTrainer.h"
#include "engine/util/Error.h"
#include "engine/util/SecondsSince.h"

namespace momask::train {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr int kDefaultTextVocabulary = 1000;
// How long a rank of a data-parallel run waits for the one before it to prepare (a first build of
// a large dataset's cache included).
constexpr std::chrono::seconds kPreparationLimit{4 * 3600};

// Whether this process writes the model directory: the only one, or rank 0 of a data-parallel run.
bool leads(const StageRequest& request) { return !request.parallel || request.parallel->rank() == 0; }

void note(std::FILE* console, const char* format, ...) __attribute__((format(printf, 2, 3)));
void note(std::FILE* console, const char* format, ...) {
    if (!console) return;
    va_list args;
    va_start(args, format);
    std::vfprintf(console, format, args);
    va_end(args);
    std::fputc('\n', console);
}

void checkSections(const json& overrides, const std::set<std::string>& known, Stage stage) {
    if (!overrides.is_object()) throw Error("--config: expected a JSON object");
    for (const auto& item : overrides.items()) {
        if (known.count(item.key())) continue;
        std::string list;
        for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
        throw Error("--config: unknown section '" + item.key() + "' for the " + stageName(stage) + " stage (known: " + list + ")");
    }
}

json merged(json base, const json& overrides, const std::string& section) {
    if (overrides.contains(section)) base.merge_patch(overrides.at(section));
    return base;
}

bool sameJoints(const motion::Skeleton& a, const motion::Skeleton& b) {
    if (a.jointCount() != b.jointCount()) return false;
    for (int j = 0; j < a.jointCount(); ++j)
        if (a.joint(j).name != b.joint(j).name || a.parent(j) != b.parent(j)) return false;
    return true;
}

json featuresSection(const features::FeatureLayout& layout) {
    return {{"layout_version", features::FeatureLayout::kVersion}, {"joints", layout.joints}, {"dim", layout.dim()}};
}

// Everything a stage needs before its trainer: the model directory checked against the dataset,
// the features of the train/val clips and the run's options.
struct Prepared {
    std::unique_ptr<features::FeatureCodec> codec;
    TrainingData data;
    bool statsComputed = false;
    FeatureClips replay;                         // train clips of StageRequest::replay
    std::optional<CheckpointState> checkpoint;   // on resume
    TrainingOptions options;
    double seconds = 0.0;
};

Prepared prepare(Stage stage, const StageRequest& request, const model::ModelDirectory& dir, bool requireStats) {
    const auto start = std::chrono::steady_clock::now();
    Prepared p;
    const fs::path folder = request.model / "training" / stageName(stage);
    if (request.resume && hasCheckpoint(folder / "latest")) p.checkpoint = readCheckpointState(folder / "latest");

    const json base = p.checkpoint ? p.checkpoint->training : defaultTrainingOptions(stage).toJson();
    json training = merged(base, request.overrides, "training");
    if (request.steps) training["steps"] = *request.steps;
    if (request.batchSize) training["batch_size"] = *request.batchSize;
    if (request.minutes) training["minutes"] = *request.minutes;
    if (request.threads) training["threads"] = *request.threads;
    p.options = TrainingOptions::fromJson(training, "--config training");

    data::Dataset dataset = loadStageDataset(request.data, request.model / "training" / "dataset", request.console);
    if (dataset.clips.empty()) throw Error(request.data.string() + ": the dataset has no clips");
    if (request.takeValFraction > 0.0) data::splitByTake(dataset.clips, request.takeValFraction, p.options.minFrames);
    const motion::Skeleton& skeleton = dataset.clips.front().motion.skeleton();
    if (dir.hasSection("skeleton") && !sameJoints(dir.skeleton(), skeleton))
        throw Error(dir.configFile().string() + ": the model's skeleton differs from the dataset's (joint names or parents)");
    p.codec = std::make_unique<features::FeatureCodec>(skeleton);
    const features::FeatureLayout layout = p.codec->layout();
    if (dir.hasSection("features") && dir.section("features") != featuresSection(layout))
        throw Error(dir.configFile().string() + ": section 'features' is " + dir.section("features").dump() +
                    ", the dataset gives " + featuresSection(layout).dump());

    std::optional<features::FeatureStats> stats;
    if (dir.has(model::ModelPart::Stats))
        stats = features::FeatureStats::load(dir.file(model::ModelPart::Stats));
    else if (requireStats)
        dir.require(model::ModelPart::Stats);
    torch::set_num_threads(p.options.threads);
    p.data = prepareTrainingData(dataset, *p.codec, stats ? &*stats : nullptr, p.options.threads);
    p.statsComputed = !stats;
    if (!request.replay.empty()) {
        const data::Dataset replay = loadStageDataset(request.replay, request.model / "training" / "replay", request.console);
        if (replay.clips.empty() || !sameJoints(replay.clips.front().motion.skeleton(), skeleton))
            throw Error(request.replay.string() + ": the replay data has no clips on the dataset's skeleton");
        p.replay = prepareSplit(replay, data::Split::Train, *p.codec, p.data.stats, p.options.threads);
    }
    dir.setSkeleton(skeleton, data::kDatasetFps);
    dir.setSection("features", featuresSection(layout));
    if (p.statsComputed) p.data.stats.save(dir.file(model::ModelPart::Stats));
    p.seconds = secondsSince(start);
    note(request.console, "data: %zu train clips (%.2f h), %zu val clips; features %s in %.1f s", p.data.train.clips.size(),
         static_cast<double>(p.data.train.frames()) / data::kDatasetFps / 3600.0, p.data.val.clips.size(),
         p.statsComputed ? "and new stats.safetensors" : "normalised with the model's stats", p.seconds);
    if (!request.replay.empty())
        note(request.console, "replay: %zu train clips of %s, %.0f %% of every batch", p.replay.clips.size(),
             request.replay.c_str(), 100.0 * request.replayShare);
    return p;
}

StageReport trainAndRecord(Stage stage, const StageRequest& request, const model::ModelDirectory& dir, Prepared& p,
                  TrainingTask& task, const MotionBatcher& batcher) {
    StageReport report;
    report.options = p.options;
    report.config = task.config();
    for (const torch::Tensor& t : task.parameters()) report.parameters += t.numel();
    report.trainClips = batcher.clipCount();
    report.droppedClips = batcher.droppedClips();
    report.valClips = static_cast<int64_t>(p.data.val.clips.size());
    report.trainHours = static_cast<double>(p.data.train.frames()) / data::kDatasetFps / 3600.0;
    report.prepareSeconds = p.seconds;
    note(request.console, "%s: %.2f M parameters; %lld train clips (%lld shorter than %d frames dropped); %lld steps of %d",
         stageName(stage), static_cast<double>(report.parameters) / 1e6, static_cast<long long>(report.trainClips),
         static_cast<long long>(report.droppedClips), p.options.minFrames, static_cast<long long>(p.options.steps),
         p.options.batchSize);

    if (request.parallel) {
        request.parallel->announce("preparation");
        request.parallel->awaitRank(request.parallel->worldSize() - 1, "preparation", kPreparationLimit);
    }
    LoopControl control;
    control.folder = request.model / "training" / stageName(stage);
    control.resume = request.resume;
    control.cancel = request.cancel;
    control.onProgress = request.onProgress;
    control.console = request.console;
    control.parallel = request.parallel;
    report.result = TrainingLoop(p.options, control).run(task);
    if (!leads(request)) return report;

    const fs::path chosen = report.result.best.empty() ? report.result.latest : report.result.best;
    loadCheckpoint(chosen, task.modules(), nullptr);
    const CheckpointState state = readCheckpointState(chosen);
    json runs = dir.hasSection("training") ? dir.section("training") : json::object();
    runs[stageName(stage)] = {{"options", p.options.toJson()},
                              {"steps", state.step},
                              {"seconds", state.elapsedSeconds},
                              {"stopped", stopReasonName(report.result.reason)},
                              {"best_val_loss", state.valLoss},
                              {"val_metrics", state.valMetrics},
                              {"parameters", report.parameters},
                              {"data", {{"source", fs::absolute(request.data).string()},
                                        {"train_clips", report.trainClips},
                                        {"val_clips", report.valClips},
                                        {"train_hours", report.trainHours}}}};
    dir.setSection("training", runs);
    note(request.console, "%s: %s after %lld steps; exported the %s checkpoint (step %lld, val %.4f)", stageName(stage),
         stopReasonName(report.result.reason), static_cast<long long>(report.result.step),
         report.result.best.empty() ? "latest" : "best", static_cast<long long>(state.step), state.valLoss);
    return report;
}

std::vector<std::string> captionsOf(const FeatureClips& clips) {
    std::vector<std::string> captions;
    for (const FeatureClip& c : clips.clips) captions.insert(captions.end(), c.captions.begin(), c.captions.end());
    return captions;
}

// Trains the sentencepiece caption tokenizer on `captions` ("text_tokenizer": {"vocab_size"}).
void trainTextTokenizer(const StageRequest& request, const model::ModelDirectory& dir, const std::vector<std::string>& captions) {
    const json textOverrides = request.overrides.value("text_tokenizer", json::object());
    model::JsonFields text(textOverrides, "--config text_tokenizer");
    const int vocabulary = text.getOr<int>("vocab_size", kDefaultTextVocabulary);
    text.rejectUnknown();
    model::TextTokenizer::train(captions, vocabulary, dir.file(model::ModelPart::TextTokenizer));
    const lexicon::CaptionVocabulary words = lexicon::CaptionVocabulary::fromCaptions(captions);
    words.save(dir.file(model::ModelPart::CaptionWords));
    note(request.console, "caption tokenizer: trained on %zu captions (at most %d pieces, %zu distinct words)", captions.size(),
         vocabulary, words.size());
}

// The same when the model has none; true when it did.
bool trainTextTokenizerIfAbsent(const StageRequest& request, const model::ModelDirectory& dir,
                                const std::vector<std::string>& captions) {
    if (dir.has(model::ModelPart::TextTokenizer)) return false;
    trainTextTokenizer(request, dir, captions);
    return true;
}

// The crop options of a fresh transformer run: the model's section "transformer_crops" (written at
// the first run, so that a resumed run rebuilds the same crops) with --config "crops" merged in.
TokenCropOptions cropOptions(const StageRequest& request, const model::ModelDirectory& dir, const TrainingOptions& options) {
    TokenCropOptions o;
    json given = dir.hasSection("transformer_crops") ? dir.section("transformer_crops") : json::object();
    if (request.overrides.contains("crops")) given.merge_patch(request.overrides.at("crops"));
    model::JsonFields f(given, "--config crops");
    o.cropsPerClip = f.getOr<int>("crops_per_clip", o.cropsPerClip);
    o.minFrames = f.getOr<int>("min_frames", o.minFrames);
    o.expressiveCaptions = f.getOr<int>("expressive_captions", o.expressiveCaptions);
    o.coreCaptions = f.getOr<int>("core_captions", o.coreCaptions);
    o.balancePower = f.getOr<double>("balance_power", o.balancePower);
    o.detailShare = f.getOr<double>("detail_share", o.detailShare);
    o.lengthBuckets = f.getOr<int>("length_buckets", o.lengthBuckets);
    f.rejectUnknown();
    if (o.lengthBuckets < 1) throw Error("--config crops: length_buckets must be >= 1");
    o.seed = options.seed;
    o.threads = options.threads;
    dir.setSection("transformer_crops", {{"crops_per_clip", o.cropsPerClip}, {"min_frames", o.minFrames},
                                         {"expressive_captions", o.expressiveCaptions}, {"core_captions", o.coreCaptions},
                                         {"balance_power", o.balancePower}, {"detail_share", o.detailShare},
                                         {"length_buckets", o.lengthBuckets}});
    return o;
}

// " run 9% walk 8% ...": the contents drawn at least 2 % of the time.
std::string largestShares(const TokenCrops& crops) {
    std::string out;
    for (const auto& [content, share] : crops.contentShares())
        if (share >= 0.02)
            out += " " + (content.empty() ? std::string("(none)") : content) + " " + std::to_string(std::lround(100 * share)) + "%";
    return out;
}

// Captions for the caption vocabulary: the crops' and a sample of irrelevant-detail sentences.
std::vector<std::string> vocabularyCorpus(const TokenCrops& crops) {
    std::vector<std::string> corpus = crops.captions();
    for (uint64_t i = 0; i < 4000; ++i) corpus.push_back(data::irrelevantDetail(i));
    return corpus;
}

model::TokenizerConfig trainedTokenizerConfig(const model::ModelDirectory& dir) {
    dir.require(model::ModelPart::MotionTokenizer);
    return model::TokenizerConfig::fromJson(dir.section("tokenizer"), dir.configFile().string() + ": tokenizer");
}

model::MotionTokenizer trainedTokenizer(const model::ModelDirectory& dir) {
    model::MotionTokenizer tokenizer(trainedTokenizerConfig(dir));
    tokenizer->load(dir.file(model::ModelPart::MotionTokenizer));
    return tokenizer;
}

StageReport tokenizerStage(const StageRequest& request, const model::ModelDirectory& dir) {
    checkSections(request.overrides, {"training", "tokenizer", "text_tokenizer"}, Stage::Tokenizer);
    Prepared p = prepare(Stage::Tokenizer, request, dir, false);
    const int joints = p.codec->layout().joints;
    const json base = p.checkpoint ? p.checkpoint->config : model::TokenizerConfig::cpuDefault(joints).toJson();
    const model::TokenizerConfig config =
        model::TokenizerConfig::fromJson(merged(base, request.overrides, "tokenizer"), "--config tokenizer");

    std::vector<fs::path> written;
    if (trainTextTokenizerIfAbsent(request, dir, captionsOf(p.data.train))) written.push_back(dir.file(model::ModelPart::TextTokenizer));
    if (p.statsComputed) written.push_back(dir.file(model::ModelPart::Stats));

    TokenizerTrainer trainer(config, p.data, *p.codec, p.options);
    StageReport report = trainAndRecord(Stage::Tokenizer, request, dir, p, trainer, trainer.batcher());
    if (!leads(request)) return report;
    trainer.tokenizer()->save(dir.file(model::ModelPart::MotionTokenizer));
    dir.setSection("tokenizer", config.toJson());
    written.push_back(dir.file(model::ModelPart::MotionTokenizer));
    report.written = written;
    return report;
}

StageReport transformerStage(const StageRequest& request, const model::ModelDirectory& dir) {
    checkSections(request.overrides, request.startFromModel ? std::set<std::string>{"training"}
                                                            : std::set<std::string>{"training", "transformer", "text_encoder",
                                                                                    "text_tokenizer", "crops"},
                  Stage::Transformer);
    if (request.startFromModel && !request.hfT5.empty())
        throw Error("--t5: a model being fine-tuned keeps its own text encoder");
    const model::TokenizerConfig tokenizerConfig = trainedTokenizerConfig(dir);
    model::MotionTokenizer tokenizer = trainedTokenizer(dir);
    Prepared p = prepare(Stage::Transformer, request, dir, true);

    const bool fromModel = request.startFromModel && !p.checkpoint;
    // A fresh run trains on crops with their own captions (TokenCrops.h); a fine-tune on whole clips.
    std::unique_ptr<TokenCrops> trainCrops, valCrops;
    if (!request.startFromModel) {
        TokenCropOptions o = cropOptions(request, dir, p.options);
        trainCrops = std::make_unique<TokenCrops>(p.data.train, p.data.stats, *p.codec, tokenizer, o, "train");
        o.seed ^= 0x7A11DA7Eull;
        o.detailShare = 0.0;
        o.lengthBuckets = 1;
        valCrops = std::make_unique<TokenCrops>(p.data.val, p.data.stats, *p.codec, tokenizer, o, "val");
        note(request.console, "crops: %lld train (%lld clips too short), %lld val, tokens and captions in %.1f s; draws by content:%s",
             static_cast<long long>(trainCrops->size()), static_cast<long long>(trainCrops->droppedClips()),
             static_cast<long long>(valCrops->size()), trainCrops->seconds() + valCrops->seconds(),
             largestShares(*trainCrops).c_str());
        // The caption vocabulary of a fresh run: trained on the crops' captions when the model has
        // none, or anew when --config has a "text_tokenizer" section.
        if (leads(request) && request.hfT5.empty() && !p.checkpoint &&
            (!dir.has(model::ModelPart::TextTokenizer) || request.overrides.contains("text_tokenizer")))
            trainTextTokenizer(request, dir, vocabularyCorpus(*trainCrops));
    }
    model::TextEncoder text{nullptr};
    if (fromModel) {
        dir.require(model::ModelPart::Transformer);
        text = model::TextEncoder(model::TextEncoderImpl::load(dir.path()));
    } else if (!request.hfT5.empty()) {
        if (request.overrides.contains("text_encoder"))
            throw Error("--config: section 'text_encoder' cannot change a Hugging Face T5 (given with --t5)");
        text = model::TextEncoderImpl::fromHfT5(request.hfT5);
    } else {
        dir.require(model::ModelPart::TextTokenizer);
        model::SentencePiece pieces = model::SentencePiece::load(dir.file(model::ModelPart::TextTokenizer));
        const json base = p.checkpoint ? p.checkpoint->config.at("text_encoder")
                                       : model::TextEncoderConfig::scratch(pieces.vocabSize()).toJson();
        text = model::TextEncoder(
            model::TextEncoderConfig::fromJson(merged(base, request.overrides, "text_encoder"), "--config text_encoder"),
            pieces);
    }
    model::TransformerConfig defaults;
    defaults.layout = tokenizerConfig.layout();
    defaults.codebookSize = tokenizerConfig.codebookSize;
    defaults.textDim = static_cast<int>(text->featureDim());
    const json base = p.checkpoint ? p.checkpoint->config.at("transformer")
                      : fromModel  ? dir.section("transformer")
                                   : model::toJson(defaults);
    const model::TransformerConfig config =
        model::transformerConfigFromJson(merged(base, request.overrides, "transformer"), "--config transformer");

    TransformerTrainer trainer(config, tokenizer, text, p.data, p.options,
                               {request.replay.empty() ? nullptr : &p.replay, request.replayShare},
                               {trainCrops.get(), valCrops.get()});
    if (fromModel) model::loadModule(*trainer.transformer(), dir.file(model::ModelPart::Transformer));
    StageReport report = trainAndRecord(Stage::Transformer, request, dir, p, trainer, trainer.batcher());
    if (!leads(request)) return report;
    model::saveModule(*trainer.transformer(), dir.file(model::ModelPart::Transformer),
                      {{"config", model::toJson(config).dump()}});
    trainer.textEncoder()->save(dir.path());
    dir.setSection("transformer", model::toJson(config));
    dir.setSection("text_encoder", trainer.textEncoder()->config().toJson());
    report.written = {dir.file(model::ModelPart::Transformer), dir.file(model::ModelPart::TextEncoder)};
    return report;
}

StageReport refinerStage(const StageRequest& request, const model::ModelDirectory& dir) {
    checkSections(request.overrides, {"training", "refiner"}, Stage::Refiner);
    Prepared p = prepare(Stage::Refiner, request, dir, false);
    model::RootRefinerConfig defaults;
    defaults.featureDim = p.codec->layout().dim();
    const json base = p.checkpoint ? p.checkpoint->config : defaults.toJson();
    const model::RootRefinerConfig config =
        model::RootRefinerConfig::fromJson(merged(base, request.overrides, "refiner"), "--config refiner");

    RootRefinerTrainer trainer(config, p.data, p.options);
    StageReport report = trainAndRecord(Stage::Refiner, request, dir, p, trainer, trainer.batcher());
    if (!leads(request)) return report;
    trainer.refiner()->save(dir.file(model::ModelPart::Refiner));
    dir.setSection("refiner", config.toJson());
    report.written = {dir.file(model::ModelPart::Refiner)};
    if (p.statsComputed) report.written.push_back(dir.file(model::ModelPart::Stats));
    return report;
}

StageReport evaluatorStage(const StageRequest& request, const model::ModelDirectory& dir) {
    checkSections(request.overrides, {"training", "evaluator", "text_tokenizer"}, Stage::Evaluator);
    Prepared p = prepare(Stage::Evaluator, request, dir, false);
    std::vector<fs::path> written;
    if (trainTextTokenizerIfAbsent(request, dir, captionsOf(p.data.train))) written.push_back(dir.file(model::ModelPart::TextTokenizer));
    if (p.statsComputed) written.push_back(dir.file(model::ModelPart::Stats));
    model::EvaluatorConfig defaults;
    defaults.motionDim = p.codec->layout().essentialDim();
    const json base = p.checkpoint ? p.checkpoint->config : defaults.toJson();
    const model::EvaluatorConfig config =
        model::EvaluatorConfig::fromJson(merged(base, request.overrides, "evaluator"), "--config evaluator");
    model::TextTokenizer tokenizer = model::TextTokenizer::load(dir.file(model::ModelPart::TextTokenizer), config.maxTextTokens);

    EvaluatorTrainer trainer(config, tokenizer, p.data, p.options);
    StageReport report = trainAndRecord(Stage::Evaluator, request, dir, p, trainer, trainer.batcher());
    if (!leads(request)) return report;
    trainer.evaluator()->save(dir.path());
    dir.setSection("evaluator", config.toJson());
    written.push_back(dir.file(model::ModelPart::Evaluator));
    report.written = written;
    return report;
}

}  // namespace

data::Dataset loadStageDataset(const fs::path& path, const fs::path& cacheDir, std::FILE* console) {
    if (fs::is_regular_file(path / "dataset.bin")) return data::readDatasetCache(path / "dataset.bin");
    if (!fs::is_directory(path))
        throw Error(path.string() + ": neither a dataset folder (with dataset.bin) nor a folder of takes");
    data::DatasetBuildOptions options;
    options.root = path;
    options.cacheDir = cacheDir;
    int shown = -1;
    const data::LoadedDataset loaded = data::DatasetBuilder(options).load([&](int done, int total) {
        const int percent = total > 0 ? done * 10 / total * 10 : 100;
        if (percent != shown) note(console, "  reading takes: %d%%", shown = percent);
    });
    note(console, "dataset %s %s", loaded.origin == data::DatasetOrigin::Cache ? "loaded from" : "built and cached in",
         cacheDir.c_str());
    return loaded.dataset;
}

const char* stageName(Stage stage) {
    switch (stage) {
        case Stage::Tokenizer: return "tokenizer";
        case Stage::Transformer: return "transformer";
        case Stage::Refiner: return "refiner";
        case Stage::Evaluator: return "evaluator";
    }
    return "?";
}

TrainingOptions defaultTrainingOptions(Stage stage) {
    TrainingOptions o;
    switch (stage) {
        case Stage::Tokenizer:   // spec §2.6: lr 3e-4, wd 0, clip 0.5
            o.learningRate = 3e-4;
            o.weightDecay = 0.0;
            o.gradientClip = 0.5;
            break;
        case Stage::Transformer:   // spec §3.5: lr 2e-4, wd 1e-5, no clipping (we clip at 1 for the joint text encoder)
            o.learningRate = 2e-4;
            o.weightDecay = 1e-5;
            o.gradientClip = 1.0;
            break;
        case Stage::Refiner:   // spec §4.4: lr 2e-4, wd 1e-5, clip 0.5
            o.learningRate = 2e-4;
            o.weightDecay = 1e-5;
            o.gradientClip = 0.5;
            break;
        case Stage::Evaluator:   // spec §5.2: lr 2e-4, wd 1e-5, clip 0.5
            o.learningRate = 2e-4;
            o.weightDecay = 1e-5;
            o.gradientClip = 0.5;
            break;
    }
    return o;
}

StageReport runStage(Stage stage, const StageRequest& given) {
    StageRequest request = given;
    if (request.overrides.is_null()) request.overrides = json::object();   // no overrides
    const model::ModelDirectory dir(request.model);
    if (request.parallel && request.parallel->rank() > 0)
        request.parallel->awaitRank(request.parallel->rank() - 1, "preparation", kPreparationLimit);
    // A model directory this run creates is removed again when the run fails before its first
    // checkpoint (bad overrides, missing data or parts): nothing half-made is left to confuse the
    // rerun. Once a checkpoint exists it stays, for --resume.
    const bool newModel = !fs::exists(fs::symlink_status(request.model));
    fs::create_directories(request.model);
    try {
        switch (stage) {
            case Stage::Tokenizer: return tokenizerStage(request, dir);
            case Stage::Transformer: return transformerStage(request, dir);
            case Stage::Refiner: return refinerStage(request, dir);
            case Stage::Evaluator: return evaluatorStage(request, dir);
        }
        throw Error("unknown training stage");
    } catch (...) {
        if (newModel && !hasCheckpoint(request.model / "training" / stageName(stage) / "latest")) {
            std::error_code ignored;
            fs::remove_all(request.model, ignored);
        }
        throw;
    }
}

fs::path writeCaptionWords(const StageRequest& request) {
    const model::ModelDirectory dir(request.model);
    dir.require(model::ModelPart::TextTokenizer);
    dir.require(model::ModelPart::Transformer);
    model::MotionTokenizer tokenizer = trainedTokenizer(dir);
    // The transformer run's own options (its seed draws the crops and their captions).
    StageRequest asTrained = request;
    asTrained.resume = false;
    const json runs = dir.hasSection("training") ? dir.section("training") : json::object();
    if (runs.contains("transformer") && runs["transformer"].contains("options"))
        asTrained.overrides["training"] = runs["transformer"]["options"];
    Prepared p = prepare(Stage::Transformer, asTrained, dir, true);
    const TokenCrops crops(p.data.train, p.data.stats, *p.codec, tokenizer, cropOptions(asTrained, dir, p.options), "train");
    const std::vector<std::string> corpus = vocabularyCorpus(crops);
    const lexicon::CaptionVocabulary words = lexicon::CaptionVocabulary::fromCaptions(corpus);
    words.save(dir.file(model::ModelPart::CaptionWords));
    note(request.console, "caption words: %zu distinct words in %zu captions of %lld crops", words.size(), corpus.size(),
         static_cast<long long>(crops.size()));
    return dir.file(model::ModelPart::CaptionWords);
}

}  // namespace momask::train
