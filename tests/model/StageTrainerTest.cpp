// The three training stages end to end on a tiny synthetic dataset, as `momask train` runs them.
#include "engine/train/TrainingStage.h"

#include <gtest/gtest.h>

#include "TestData.h"
#include "TinyStageOverrides.h"
#include "TrainerTestData.h"
#include "engine/data/DatasetCache.h"
#include "engine/model/ModelDirectory.h"
#include "engine/model/MotionTokenizer.h"
#include "engine/model/RootRefiner.h"
#include "engine/model/TextEncoder.h"
#include "engine/util/Error.h"

namespace momask::train {
namespace {

using nlohmann::json;

const json kTraining = test::tinyStageTraining();

class StageTrainer : public testing::Test {
protected:
    void SetUp() override {
        const std::filesystem::path scratch = test::scratchDir();   // (a second call would empty it again)
        dataDir = scratch / "data";
        std::filesystem::create_directories(dataDir);
        data::writeDatasetCache(test::trainerDataset(), 1, dataDir / "dataset.bin");
        modelDir = scratch / "model";
    }
    StageRequest request(const json& overrides) const {
        StageRequest r;
        r.data = dataDir;
        r.model = modelDir;
        r.overrides = overrides;
        r.threads = 2;
        r.console = nullptr;
        return r;
    }
    std::string errorOf(Stage stage, const StageRequest& r) const {
        try {
            runStage(stage, r);
        } catch (const Error& e) {
            return e.what();
        }
        return "(no error)";
    }
    std::filesystem::path dataDir, modelDir;
};

const json kTokenizer = test::tinyTokenizerStage();

TEST_F(StageTrainer, TokenizerThenTransformerThenRefinerFillTheModelDirectory) {
    const StageReport tokenizer = runStage(Stage::Tokenizer, request(kTokenizer));
    EXPECT_EQ(tokenizer.result.step, 2);
    EXPECT_EQ(tokenizer.trainClips, 4);
    EXPECT_EQ(tokenizer.droppedClips, 1);
    EXPECT_EQ(tokenizer.valClips, 2);
    EXPECT_EQ(tokenizer.written.size(), 3u);
    const model::ModelDirectory dir(modelDir);
    for (auto part : {model::ModelPart::Stats, model::ModelPart::TextTokenizer, model::ModelPart::MotionTokenizer})
        EXPECT_TRUE(dir.has(part)) << dir.file(part);
    EXPECT_EQ(dir.section("tokenizer").at("width"), 32);
    EXPECT_EQ(dir.section("features").at("dim"), 260);
    EXPECT_EQ(dir.skeleton().jointCount(), 21);
    EXPECT_EQ(dir.section("training").at("tokenizer").at("steps"), 2);
    EXPECT_TRUE(dir.section("training").at("tokenizer").at("val_metrics").contains("mpjpe_cm"));
    model::MotionTokenizer loaded(model::TokenizerConfig::fromJson(dir.section("tokenizer"), "test"));
    loaded->load(dir.file(model::ModelPart::MotionTokenizer));
    EXPECT_TRUE(loaded->quantizer()->initialised());

    const StageReport t = runStage(Stage::Transformer, request(test::tinyTransformerStage()));
    EXPECT_EQ(t.result.step, 2);
    EXPECT_TRUE(dir.has(model::ModelPart::Transformer));
    EXPECT_TRUE(dir.has(model::ModelPart::TextEncoder));
    EXPECT_EQ(dir.section("transformer").at("text_dim"), 24);   // follows the text encoder
    EXPECT_EQ(dir.section("transformer").at("codebook_size"), 32);
    EXPECT_EQ(dir.section("transformer").at("scales"), json({4, 2, 1}));
    EXPECT_EQ(model::TextEncoderImpl::load(modelDir)->featureDim(), 24);

    const StageReport r = runStage(Stage::Refiner, request({{"training", kTraining}, {"refiner", {{"width", 16}, {"window_frames", 32}}}}));
    EXPECT_EQ(r.result.step, 2);
    EXPECT_EQ(dir.section("refiner").at("width"), 16);
    model::RootRefiner refiner(model::RootRefinerConfig::fromJson(dir.section("refiner")));
    refiner->load(dir.file(model::ModelPart::Refiner));
    EXPECT_EQ(dir.section("training").size(), 3u);

    // Resume continues the checkpoint (and may extend it); a changed model config is refused.
    StageRequest more = request({{"training", kTraining}, {"refiner", {{"width", 16}, {"window_frames", 32}}}});
    more.resume = true;
    more.steps = 4;
    EXPECT_EQ(runStage(Stage::Refiner, more).result.step, 4);
    StageRequest changed = request({{"refiner", {{"width", 24}}}});
    changed.resume = true;
    EXPECT_NE(errorOf(Stage::Refiner, changed).find("differs from the checkpoint's at /width"), std::string::npos);
    EXPECT_NE(errorOf(Stage::Refiner, request({})).find("a checkpoint exists"), std::string::npos);
}

TEST_F(StageTrainer, ClearErrorsForMissingPartsAndBadOverrides) {
    const std::string noTokenizer = errorOf(Stage::Transformer, request({}));
    EXPECT_NE(noTokenizer.find("has no tokenizer.safetensors: run `momask train tokenizer"), std::string::npos) << noTokenizer;
    const std::string section = errorOf(Stage::Refiner, request({{"tokenizer", json::object()}}));
    EXPECT_NE(section.find("unknown section 'tokenizer' for the refiner stage"), std::string::npos) << section;
    const std::string field = errorOf(Stage::Refiner, request({{"refiner", {{"widht", 3}}}}));
    EXPECT_NE(field.find("--config refiner: field 'widht': unknown field"), std::string::npos) << field;
    const std::string training = errorOf(Stage::Refiner, request({{"training", {{"steps", -1}}}}));
    EXPECT_NE(training.find("--config training: field 'steps'"), std::string::npos) << training;
    StageRequest missing = request({});
    missing.data = dataDir / "nothing";
    EXPECT_NE(errorOf(Stage::Refiner, missing).find("neither a dataset folder"), std::string::npos);
}

// Issue 16, item 6: a run that fails before it trained anything leaves no new model directory; the
// corrected rerun trains into it, and a directory that existed before a failure stays.
TEST_F(StageTrainer, AFailedStartLeavesNoNewModelDirectory) {
    EXPECT_NE(errorOf(Stage::Tokenizer, request({{"bogus", json::object()}})).find("unknown section 'bogus'"), std::string::npos);
    EXPECT_FALSE(std::filesystem::exists(modelDir));
    EXPECT_NE(errorOf(Stage::Tokenizer, request({{"training", {{"steps", -1}}}})).find("--config training"), std::string::npos);
    EXPECT_FALSE(std::filesystem::exists(modelDir));
    StageRequest missing = request(kTokenizer);
    missing.data = dataDir / "nothing";
    EXPECT_NE(errorOf(Stage::Tokenizer, missing).find("neither a dataset folder"), std::string::npos);
    EXPECT_FALSE(std::filesystem::exists(modelDir));
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(modelDir.parent_path()), std::filesystem::directory_iterator()), 1)
        << "only data/";

    EXPECT_EQ(runStage(Stage::Tokenizer, request(kTokenizer)).result.step, 2);   // the corrected rerun
    EXPECT_TRUE(std::filesystem::is_regular_file(modelDir / "tokenizer.safetensors"));
    // The model exists now: a failing stage leaves it as it was.
    EXPECT_NE(errorOf(Stage::Refiner, request({{"bogus", json::object()}})).find("unknown section"), std::string::npos);
    EXPECT_TRUE(std::filesystem::is_regular_file(modelDir / "tokenizer.safetensors"));
}

}  // namespace
}  // namespace momask::train
