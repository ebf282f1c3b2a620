#include "TrainerTestData.h"

#include "engine/SyntheticMotion.h"
#include "TinyStageOverrides.h"
#include "engine/data/DatasetCache.h"
#include "engine/train/MotionBatcher.h"
#include "engine/train/TrainingStage.h"

namespace momask::test {

namespace {

data::Clip clip(const std::string& id, motion::Motion motion, data::Split split, std::vector<std::string> captions) {
    data::Clip c;
    c.id = id;
    c.source = id + ".bvh";
    c.dataset = "synthetic";
    c.scenario = "synthetic/" + id;
    c.endFrame = motion.frameCount();
    c.motion = std::move(motion);
    for (std::string& text : captions) c.captions.push_back({std::move(text), true});
    c.split = split;
    return c;
}

}  // namespace

data::Dataset trainerDataset(int frames) {
    const SyntheticCharacter character = bandaiLikeCharacter();
    const float fps = 30.0f;
    data::Dataset d;
    using data::Split;
    d.clips.push_back(clip("walk", walkingMotion(character, frames, fps), Split::Train,
                           {"a person walks forward.", "someone walks straight ahead."}));
    d.clips.push_back(clip("wave", wavingMotion(character, frames, fps), Split::Train,
                           {"a person waves the right hand.", "someone stands and waves."}));
    d.clips.push_back(clip("wiggle1", sinusoidMotion(character.skeleton, frames, fps, 1, 20.0f), Split::Train,
                           {"a person wiggles every joint.", "someone moves strangely."}));
    d.clips.push_back(clip("wiggle2", sinusoidMotion(character.skeleton, frames, fps, 2, 20.0f), Split::Train,
                           {"a person sways slowly.", "someone rocks back and forth."}));
    d.clips.push_back(clip("short", walkingMotion(character, 20, fps), Split::Train, {"a short walk.", "two steps."}));
    d.clips.push_back(clip("walk-val", walkingMotion(character, frames + 8, fps).slice(8, frames), Split::Val,
                           {"a person walks on.", "someone keeps walking."}));
    d.clips.push_back(clip("wiggle-val", sinusoidMotion(character.skeleton, frames, fps, 3, 20.0f), Split::Val,
                           {"a person wiggles.", "someone twists."}));
    d.takes = static_cast<int>(d.clips.size());
    return d;
}

TrainerData trainerData(int frames) {
    TrainerData t;
    t.dataset = trainerDataset(frames);
    t.codec = std::make_unique<features::FeatureCodec>(t.dataset.clips.front().motion.skeleton());
    t.data = train::prepareTrainingData(t.dataset, *t.codec, nullptr, 1);
    return t;
}

void writeDatasetFolder(const std::filesystem::path& folder, const data::Dataset& dataset) {
    std::filesystem::create_directories(folder);
    data::writeDatasetCache(dataset, 1, folder / "dataset.bin");
}

void trainTinyModel(const std::filesystem::path& data, const std::filesystem::path& model, int threads) {
    train::StageRequest r;
    r.data = data;
    r.model = model;
    r.threads = threads;
    r.console = nullptr;
    r.overrides = tinyTokenizerStage();
    train::runStage(train::Stage::Tokenizer, r);
    r.overrides = tinyTransformerStage();
    train::runStage(train::Stage::Transformer, r);
}

void initialiseCodebook(model::MotionTokenizer& tokenizer, const train::TrainingData& data) {
    tokenizer->train();
    const train::MotionBatch batch = train::MotionBatcher(data.train, train::BatcherOptions{64, 16, 64, true, 1}).batch(0, 4);
    tokenizer->forward(batch.features, batch.lengths);
}

model::TokenizerConfig tinyTrainerTokenizer() {
    model::TokenizerConfig c = model::TokenizerConfig::cpuDefault(21);
    c.width = 32;
    c.codeDim = 16;
    c.codebookSize = 32;
    c.attentionHeads = 2;
    c.maxFrames = 64;
    c.scales = {4, 2, 1};
    c.dropout = 0.0;
    c.attentionDropout = 0.0;
    return c;
}

model::TransformerConfig tinyTrainerTransformer(const model::TokenizerConfig& tokenizer, int textDim) {
    model::TransformerConfig c;
    c.codebookSize = tokenizer.codebookSize;
    c.layout = tokenizer.layout();
    c.textDim = textDim;
    c.tokenEmbeddingDim = 32;
    c.modelDim = 64;
    c.layers = 2;
    c.heads = 4;
    c.feedForwardDim = 128;
    c.dropout = 0.0;
    c.maxPositions = 128;
    return c;
}

model::TextEncoderConfig tinyTrainerText(int vocabSize) {
    model::TextEncoderConfig c = model::TextEncoderConfig::scratch(vocabSize);
    c.t5.dModel = 32;
    c.t5.dKv = 8;
    c.t5.numHeads = 4;
    c.t5.dFf = 64;
    c.t5.numLayers = 1;
    c.t5.dropoutRate = 0.0;
    return c;
}

train::TrainingOptions overfitOptions(int64_t steps, int64_t logEvery) {
    train::TrainingOptions o;
    o.batchSize = 4;
    o.minFrames = 64;
    o.steps = steps;
    o.learningRate = 3e-3;
    o.warmupSteps = 10;
    o.decay = train::LearningRateDecay::Constant;
    o.logEvery = logEvery;
    o.validateEvery = steps;
    o.validationBatches = 1;
    o.threads = 2;
    return o;
}

train::LoopControl quietLoop(std::filesystem::path folder, std::function<void(const train::TrainingProgress&)> onProgress) {
    train::LoopControl c;
    c.folder = std::move(folder);
    c.console = nullptr;
    c.onProgress = std::move(onProgress);
    return c;
}

}  // namespace momask::test
