// Fine-tuning end to end on tiny synthetic models: a new directory that starts from the parent's
// weights, mixes in the parent's data, measures both models on the same batches and names its parent.
#include "engine/train/FineTune.h"

#include <chrono>
#include <thread>

#include <gtest/gtest.h>

#include "TestData.h"
#include "TrainerTestData.h"
#include "engine/model/ModelDirectory.h"
#include "engine/train/Checkpoint.h"
#include "engine/train/FineTuneJob.h"
#include "engine/util/AtomicFile.h"

namespace momask::train {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

class FineTune : public testing::Test {
protected:
    void SetUp() override {
        const fs::path scratch = test::scratchDir();
        baseData = scratch / "base-data";
        test::writeDatasetFolder(baseData, test::trainerDataset());
        data::Dataset withTest = test::trainerDataset();
        withTest.clips.back().split = data::Split::Test;   // the parent's held-out test clip
        replayData = scratch / "replay-data";
        test::writeDatasetFolder(replayData, withTest);
        localData = scratch / "local-data";
        test::writeDatasetFolder(localData, test::trainerDataset(80));
        base = scratch / "base";
        out = scratch / "tuned";

        test::trainTinyModel(baseData, base, 2);
    }

    FineTuneRequest request(double learningRate, int64_t steps) const {
        FineTuneRequest r;
        r.base = base;
        r.data = localData;
        r.out = out;
        r.replay = replayData;
        r.replayShare = 0.5;
        r.steps = steps;
        r.minutes = 0;
        r.learningRate = learningRate;
        r.console = nullptr;
        return r;
    }

    fs::path baseData, replayData, localData, base, out;
};

TEST_F(FineTune, StartsFromTheParentsWeightsAndNamesItsParent) {
    const std::string parentWeights = readFileBytes(base / "transformer.safetensors");
    // A vanishing learning rate keeps the parent's weights: both models must then score the same.
    const FineTuneReport report = fineTune(request(1e-12, 2));
    EXPECT_EQ(report.stage.result.step, 2);
    ASSERT_EQ(report.valTakes.size(), 1u) << "round(0.2 x 7 takes)";
    EXPECT_EQ(report.local.clips, 1);
    EXPECT_NEAR(report.local.tuned.loss, report.local.base.loss, 1e-4 * report.local.base.loss);
    ASSERT_TRUE(report.baseTest.has_value()) << "the replay data has a test split";
    EXPECT_EQ(report.baseTest->clips, 1);
    EXPECT_NEAR(report.baseTest->tuned.loss, report.baseTest->base.loss, 1e-4 * report.baseTest->base.loss);
    EXPECT_TRUE(report.generated.is_null()) << "no evaluator was given";
    EXPECT_EQ(report.stage.trainClips, 5) << "the local train takes (the 20-frame one is dropped, and never held out)";

    EXPECT_EQ(readFileBytes(base / "transformer.safetensors"), parentWeights) << "the parent is never written";
    const model::ModelDirectory tuned(out);
    const json parent = tuned.section("parent");
    EXPECT_EQ(parent.at("model"), fs::absolute(base).string());
    EXPECT_EQ(parent.at("replay_share"), 0.5);
    EXPECT_EQ(parent.at("val_takes"), json(report.valTakes));
    EXPECT_EQ(parent.at("local_val").at("clips"), 1);
    EXPECT_EQ(tuned.section("training").at("transformer").at("steps"), 2);
    const std::string card = readFileBytes(out / "MODEL.md");
    EXPECT_NE(card.find(fs::absolute(base).string()), std::string::npos);
    EXPECT_NE(card.find("| local held-out takes (1 clips) | validation loss"), std::string::npos) << card;
    EXPECT_NE(card.find("| parent's test split (1 clips)"), std::string::npos) << card;
    EXPECT_NE(card.find("Replay: 50 % of every batch"), std::string::npos) << card;
}

TEST_F(FineTune, TrainsResumesAndRefusesToOverwrite) {
    const FineTuneReport first = fineTune(request(3e-3, 3));
    EXPECT_EQ(first.stage.result.step, 3);
    EXPECT_NE(first.local.tuned.loss, first.local.base.loss) << "the weights moved";

    const std::string again = test::errorOf([&] { fineTune(request(3e-3, 3)); });
    EXPECT_NE(again.find("already exists; choose a new directory, or resume"), std::string::npos) << again;
    FineTuneRequest more = request(3e-3, 5);
    more.resume = true;
    const FineTuneReport resumed = fineTune(more);
    EXPECT_EQ(resumed.stage.result.step, 5) << "continues the checkpoint";
    EXPECT_DOUBLE_EQ(resumed.local.base.loss, first.local.base.loss) << "the parent's score does not depend on the run";
}

TEST_F(FineTune, ClearErrors) {
    FineTuneRequest self = request(1e-4, 2);
    fs::create_directories(base);
    self.out = base;
    EXPECT_NE(test::errorOf([&] { fineTune(self); }).find("needs its own directory"), std::string::npos);
    FineTuneRequest share = request(1e-4, 2);
    share.replayShare = 1.0;
    EXPECT_NE(test::errorOf([&] { fineTune(share); }).find("--replay-share"), std::string::npos);
    FineTuneRequest noParent = request(1e-4, 2);
    noParent.base = base / "missing";
    EXPECT_NE(test::errorOf([&] { fineTune(noParent); }).find("missing"), std::string::npos);
}

// Issue 16, item 6: a fine-tune that fails leaves no OUT and no partial folder, so the corrected
// rerun to the same OUT runs.
TEST_F(FineTune, AFailedRunLeavesNothingBehindAndTheCorrectedRerunRuns) {
    const auto nothingBehind = [&] {
        EXPECT_FALSE(fs::exists(out)) << out;
        for (const fs::directory_entry& entry : fs::directory_iterator(out.parent_path()))
            EXPECT_EQ(entry.path().filename().string().find(".partial-"), std::string::npos) << entry.path();
    };
    // The base model's recorded training data is gone: refused before anything is copied.
    fs::remove_all(baseData);
    FineTuneRequest noBaseData = request(3e-3, 2);
    noBaseData.replay.clear();
    const std::string message = test::errorOf([&] { fineTune(noBaseData); });
    EXPECT_NE(message.find("the base model's training data (" + baseData.string() + ") is not on this machine"), std::string::npos)
        << message;
    nothingBehind();
    // Missing local data and bad options: refused up front too.
    FineTuneRequest noLocal = request(3e-3, 2);
    noLocal.data = localData / "missing";
    EXPECT_NE(test::errorOf([&] { fineTune(noLocal); }).find("neither a dataset folder"), std::string::npos);
    FineTuneRequest noSteps = request(3e-3, 0);
    EXPECT_NE(test::errorOf([&] { fineTune(noSteps); }).find("--steps 0"), std::string::npos);
    nothingBehind();
    // A failure after the model was copied (local takes that give no clip): the partial folder goes.
    FineTuneRequest noClips = request(3e-3, 2);
    noClips.data = out.parent_path() / "no-takes";
    fs::create_directories(noClips.data);
    EXPECT_NE(test::errorOf([&] { fineTune(noClips); }).find(": no clip to write to "), std::string::npos);
    nothingBehind();

    const FineTuneReport report = fineTune(request(3e-3, 2));   // the corrected rerun, same OUT
    EXPECT_EQ(report.stage.result.step, 2);
    EXPECT_EQ(report.card, out / "MODEL.md");
    EXPECT_TRUE(fs::is_regular_file(out / "transformer.safetensors"));
    EXPECT_TRUE(fs::is_regular_file(out / "MODEL.md"));
    EXPECT_TRUE(hasCheckpoint(out / "training" / "transformer" / "latest")) << "resumable after the rename";
    for (const fs::directory_entry& entry : fs::directory_iterator(out.parent_path()))
        EXPECT_EQ(entry.path().filename().string().find(".partial-"), std::string::npos) << entry.path();
}

TEST_F(FineTune, RunsOnAWorkerWithLiveProgressAndCancelKeepsAResumableModel) {
    FineTuneJob job;
    FineTuneRequest endless = request(3e-3, 100000);
    ASSERT_TRUE(job.start(endless));
    EXPECT_FALSE(job.start(endless)) << "one fine-tune at a time";
    while (job.history().empty()) std::this_thread::sleep_for(std::chrono::milliseconds(2));
    job.cancel();
    job.wait();
    ASSERT_EQ(job.state(), FineTuneState::Finished) << job.error();
    std::optional<FineTuneReport> cancelled = job.takeResult();
    ASSERT_TRUE(cancelled.has_value());
    EXPECT_FALSE(job.takeResult().has_value()) << "handed over once";
    EXPECT_EQ(cancelled->stage.result.reason, StopReason::Cancelled);
    EXPECT_LT(cancelled->stage.result.step, 100000);
    EXPECT_GT(job.history().back().step, 0);
    EXPECT_TRUE(fs::exists(out / "MODEL.md")) << "the model at the cancelled step is exported and measured";

    FineTuneRequest resume = request(3e-3, cancelled->stage.result.step + 2);
    resume.resume = true;
    ASSERT_TRUE(job.start(resume));
    job.wait();
    ASSERT_EQ(job.state(), FineTuneState::Finished) << job.error();
    EXPECT_EQ(job.takeResult()->stage.result.step, cancelled->stage.result.step + 2);

    ASSERT_TRUE(job.start(request(3e-3, 2)));   // into the existing folder, without resume
    job.wait();
    EXPECT_EQ(job.state(), FineTuneState::Failed);
    EXPECT_NE(job.error().find("already exists"), std::string::npos) << job.error();
}

}  // namespace
}  // namespace momask::train
