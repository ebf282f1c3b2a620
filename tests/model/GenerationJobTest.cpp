// The app's worker-thread generation: the caller never waits, results arrive once, cancellation
// keeps nothing half-done, and a bad model directory is a reported failure, not a crash.
#include "engine/generate/GenerationJob.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "GeneratorTestModel.h"
#include "TestData.h"

namespace momask::generate {
namespace {

GenerationRequest walkRequest(int steps = 4, int variants = 1) {
    GenerationRequest r;
    r.prompts = {"a person walks forward"};
    r.seconds = 1.0;
    r.options.decoding.steps = steps;
    r.options.decoding.seed = 5;
    r.options.samplesPerPrompt = variants;
    return r;
}

TEST(GenerationJob, RunsOnTheWorkerAndHandsTheResultOverOnce) {
    const auto dir = test::writeTinyModel(test::scratchDir() / "model");
    GenerationJob job(dir, 1);
    EXPECT_EQ(job.state(), JobState::Idle);
    EXPECT_EQ(job.maxSeconds(), 0.0) << "nothing is loaded before the first start";
    ASSERT_TRUE(job.start(walkRequest(4, 2)));
    job.wait();
    ASSERT_EQ(job.state(), JobState::Finished) << job.error();
    EXPECT_EQ(job.modelDirectory(), dir);
    EXPECT_NEAR(job.maxSeconds(), 64 / 30.0, 1e-9);
    const auto progress = job.progress();
    ASSERT_NE(progress, nullptr);
    EXPECT_EQ(progress->step, 3);
    EXPECT_EQ(progress->prompts.size(), 2u);
    EXPECT_DOUBLE_EQ(progress->promptFraction(0), 1.0);
    std::optional<GenerationResult> result = job.takeResult();
    ASSERT_TRUE(result.has_value());
    EXPECT_EQ(result->motions.size(), 2u);
    EXPECT_FALSE(job.takeResult().has_value()) << "a result is handed over once";
    EXPECT_EQ(job.state(), JobState::Finished);
}

TEST(GenerationJob, RefusesASecondStartWhileBusyAndCancels) {
    const auto dir = test::writeTinyModel(test::scratchDir() / "model");
    GenerationJob job(dir, 1);
    ASSERT_TRUE(job.start(walkRequest(4)));   // loads the model once
    job.wait();
    ASSERT_EQ(job.state(), JobState::Finished) << job.error();
    ASSERT_TRUE(job.start(walkRequest(4000)));   // far more steps than it can finish before the cancel
    EXPECT_FALSE(job.start(walkRequest(4))) << "one generation at a time";
    while (!job.progress()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    job.cancel();
    job.wait();
    EXPECT_EQ(job.state(), JobState::Cancelled);
    EXPECT_FALSE(job.takeResult().has_value());
    EXPECT_LT(job.progress()->step, 3999);
    ASSERT_TRUE(job.start(walkRequest(4))) << "a cancelled job can start again";
    job.wait();
    EXPECT_EQ(job.state(), JobState::Finished);
}

TEST(GenerationJob, AMissingModelIsAFailureNamingTheDirectory) {
    const auto dir = test::scratchDir() / "no-such-model";
    GenerationJob job(dir, 1);
    ASSERT_TRUE(job.start(walkRequest()));
    job.wait();
    EXPECT_EQ(job.state(), JobState::Failed);
    EXPECT_NE(job.error().find("no-such-model"), std::string::npos) << job.error();
    EXPECT_FALSE(job.takeResult().has_value());
}

TEST(GenerationJob, InvalidRequestFailsAndTheJobRecovers) {
    const auto dir = test::writeTinyModel(test::scratchDir() / "model");
    GenerationJob job(dir, 1);
    GenerationRequest bad = walkRequest();
    bad.prompts = {""};
    ASSERT_TRUE(job.start(bad));
    job.wait();
    EXPECT_EQ(job.state(), JobState::Failed);
    EXPECT_FALSE(job.error().empty());
    ASSERT_TRUE(job.start(walkRequest()));
    job.wait();
    EXPECT_EQ(job.state(), JobState::Finished) << job.error();
}

TEST(GenerationJob, DestroyingABusyJobCancelsAndJoins) {
    const auto dir = test::writeTinyModel(test::scratchDir() / "model");
    const auto start = std::chrono::steady_clock::now();
    {
        GenerationJob job(dir, 1);
        ASSERT_TRUE(job.start(walkRequest(100000)));
        while (!job.progress()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 30.0);
}

TEST(GenerationJob, SwitchesModelsBetweenGenerationsOnly) {
    const auto first = test::writeTinyModel(test::scratchDir() / "first");
    const auto second = test::writeTinyModel(first.parent_path() / "second");
    GenerationJob job(first, 1);
    ASSERT_TRUE(job.start(walkRequest(4)));
    job.wait();
    ASSERT_EQ(job.modelDirectory(), first) << job.error();
    ASSERT_TRUE(job.start(walkRequest(4000)));
    EXPECT_FALSE(job.setModelDirectory(second)) << "not while a generation runs";
    job.cancel();
    job.wait();
    ASSERT_TRUE(job.setModelDirectory(second));
    EXPECT_TRUE(job.modelDirectory().empty()) << "the new model loads with the next start";
    EXPECT_EQ(job.maxSeconds(), 0.0);
    ASSERT_TRUE(job.start(walkRequest(4)));
    job.wait();
    EXPECT_EQ(job.state(), JobState::Finished) << job.error();
    EXPECT_EQ(job.modelDirectory(), second);
}

}  // namespace
}  // namespace momask::generate
