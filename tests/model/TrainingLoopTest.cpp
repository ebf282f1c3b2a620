#include "engine/train/TrainingLoop.h"
#include "engine/train/TrainingTask.h"

#include <fstream>

#include <gtest/gtest.h>

#include "TestData.h"
#include "TrainerTestData.h"
#include "engine/train/Checkpoint.h"
#include "engine/util/Error.h"

namespace momask::train {
namespace {

// Noisy linear regression y = x . w* with a dropout layer, so that a step depends on the data
// draw, torch's global generator and the optimiser state.
class ToyTask : public TrainingTask {
public:
    explicit ToyTask(int width = 8) : net_(torch::nn::Sequential(torch::nn::Linear(width, 16), torch::nn::Dropout(0.1),
                                                                torch::nn::Linear(16, 1))),
                                      width_(width) {
        torch::manual_seed(3);
        for (auto& p : net_->parameters()) torch::nn::init::normal_(p, 0.0, 0.3);
    }
    std::string stage() const override { return "toy"; }
    std::vector<NamedModule> modules() override { return {{"net", net_.ptr()}}; }
    std::vector<torch::Tensor> parameters() override { return net_->parameters(); }
    StepLoss trainStep(int64_t, uint64_t stepSeed, const BatchShard&) override {
        torch::Generator g = at::detail::createCPUGenerator(stepSeed);
        const torch::Tensor x = torch::randn({32, width_}, g);
        const torch::Tensor y = target(x) + 0.01 * torch::randn({32, 1}, g);
        if (nanAtStep >= 0 && steps_++ == nanAtStep) return {torch::full({}, NAN), {}};
        return {torch::mse_loss(net_->forward(x), y), {{"half", 0.5}}};
    }
    Validation validate() override {
        ++validations;
        torch::Generator g = at::detail::createCPUGenerator(99);
        const torch::Tensor x = torch::randn({64, width_}, g);
        return {torch::mse_loss(net_->forward(x), target(x)).item<double>(), {{"probe", 1.0}}};
    }
    nlohmann::json config() const override { return {{"width", width_}}; }

    torch::Tensor flatParameters() {
        std::vector<torch::Tensor> flat;
        for (const auto& p : net_->parameters()) flat.push_back(p.detach().flatten());
        return torch::cat(flat);
    }

    int validations = 0;
    int nanAtStep = -1;

private:
    torch::Tensor target(const torch::Tensor& x) const { return x.sum(1, true) * 0.5 - x.narrow(1, 0, 1); }

    torch::nn::Sequential net_;
    int width_;
    int steps_ = 0;
};

TrainingOptions toyOptions() {
    TrainingOptions o;
    o.steps = 40;
    o.learningRate = 1e-2;
    o.warmupSteps = 5;
    o.logEvery = 5;
    o.validateEvery = 10;
    o.threads = 1;
    return o;
}


using test::errorOf;

TEST(TrainingLoop, LearnsValidatesAndKeepsLatestAndBestCheckpoints) {
    const auto dir = test::scratchDir();
    ToyTask task;
    const double before = task.validate().loss;
    std::vector<TrainingProgress> snapshots;
    LoopControl control = test::quietLoop(dir);
    control.onProgress = [&](const TrainingProgress& p) { snapshots.push_back(p); };
    const TrainingResult result = TrainingLoop(toyOptions(), control).run(task);

    EXPECT_EQ(result.reason, StopReason::Completed);
    EXPECT_EQ(result.step, 40);
    EXPECT_LT(result.bestValLoss, 0.2 * before);
    EXPECT_EQ(task.validations, 1 + 4);
    EXPECT_EQ(readCheckpointState(result.latest).step, 40);
    EXPECT_TRUE(std::filesystem::is_regular_file(result.latest / "net.safetensors"));
    EXPECT_TRUE(std::filesystem::is_regular_file(result.latest / "optimizer.safetensors"));
    const CheckpointState best = readCheckpointState(result.best);
    EXPECT_DOUBLE_EQ(best.valLoss, result.bestValLoss);
    EXPECT_EQ(best.valMetrics.at("probe"), 1.0);
    EXPECT_FALSE(std::filesystem::exists(result.best / "optimizer.safetensors"));

    // 8 log snapshots + 4 validation snapshots, in step order, with metrics and an ETA.
    ASSERT_EQ(snapshots.size(), 12u);
    EXPECT_EQ(snapshots.front().step, 5);
    EXPECT_EQ(snapshots.front().totalSteps, 40);
    EXPECT_TRUE(std::isnan(snapshots.front().valLoss));
    EXPECT_DOUBLE_EQ(snapshots.front().metrics.at("half"), 0.5);
    EXPECT_GT(snapshots.front().stepsPerSecond, 0.0);
    EXPECT_TRUE(std::isfinite(snapshots.front().etaSeconds));
    EXPECT_DOUBLE_EQ(snapshots.front().learningRate, learningRateAt(toyOptions(), 4));
    EXPECT_TRUE(std::isfinite(snapshots.back().valLoss));
    EXPECT_EQ(snapshots.back().step, 40);

    // The log: one line per snapshot and per validation.
    std::ifstream log(dir / "log.jsonl");
    int lines = 0, validations = 0;
    for (std::string line; std::getline(log, line); ++lines)
        if (nlohmann::json::parse(line).contains("val_loss")) ++validations;
    EXPECT_EQ(lines, 12);
    EXPECT_EQ(validations, 4);
}

TEST(TrainingLoop, ResumeContinuesExactlyAsAnUninterruptedRun) {
    ToyTask straight;
    TrainingLoop(toyOptions(), test::quietLoop(test::scratchDir())).run(straight);

    const auto dir = test::scratchDir();
    std::atomic<bool> cancel{false};
    TrainingOptions options = toyOptions();
    options.logEvery = 1;
    ToyTask first;
    LoopControl control = test::quietLoop(dir);
    control.cancel = &cancel;
    control.onProgress = [&](const TrainingProgress& p) {
        if (p.step == 13) cancel = true;
    };
    const TrainingResult stopped = TrainingLoop(options, control).run(first);
    EXPECT_EQ(stopped.reason, StopReason::Cancelled);
    EXPECT_EQ(stopped.step, 13);
    EXPECT_EQ(readCheckpointState(stopped.latest).step, 13);   // the final checkpoint

    ToyTask resumed(8);   // fresh weights: everything comes from the checkpoint
    LoopControl again = test::quietLoop(dir);
    again.resume = true;
    const TrainingResult finished = TrainingLoop(options, again).run(resumed);
    EXPECT_EQ(finished.reason, StopReason::Completed);
    EXPECT_EQ(finished.step, 40);
    EXPECT_TRUE(torch::equal(resumed.flatParameters(), straight.flatParameters()));
}

TEST(TrainingLoop, RefusesToOverwriteOrResumeSomethingElse) {
    const auto dir = test::scratchDir();
    ToyTask task;
    TrainingOptions options = toyOptions();
    options.steps = 3;
    TrainingLoop(options, test::quietLoop(dir)).run(task);
    EXPECT_NE(errorOf([&] { TrainingLoop(options, test::quietLoop(dir)).run(task); }).find("a checkpoint exists (step 3)"),
              std::string::npos);

    LoopControl resume = test::quietLoop(dir);
    resume.resume = true;
    ToyTask wider(9);
    const std::string mismatch = errorOf([&] { TrainingLoop(options, resume).run(wider); });
    EXPECT_NE(mismatch.find("model config differs from the checkpoint's at /width (checkpoint 8, now 9)"), std::string::npos)
        << mismatch;
    LoopControl nothing = test::quietLoop(test::scratchDir());
    nothing.resume = true;
    EXPECT_NE(errorOf([&] { TrainingLoop(options, nothing).run(task); }).find("nothing to resume"), std::string::npos);
}

TEST(TrainingLoop, TimeBudgetStopsWithACheckpointAndThreadsAreSet) {
    const auto dir = test::scratchDir();
    ToyTask task;
    TrainingOptions options = toyOptions();
    options.minutes = 1e-9;
    options.threads = 1;
    const TrainingResult result = TrainingLoop(options, test::quietLoop(dir)).run(task);
    EXPECT_EQ(result.reason, StopReason::TimeBudget);
    EXPECT_EQ(result.step, 0);
    EXPECT_TRUE(hasCheckpoint(result.latest));
    EXPECT_EQ(torch::get_num_threads(), 1);
}

TEST(TrainingLoop, DivergenceIsAnErrorNamingTheStep) {
    ToyTask task;
    task.nanAtStep = 6;
    const std::string message = errorOf([&] { TrainingLoop(toyOptions(), test::quietLoop(test::scratchDir())).run(task); });
    EXPECT_NE(message.find("toy training diverged at step 7"), std::string::npos) << message;
}

TEST(TrainingLoop, ProgressLineAndDurations) {
    TrainingProgress p;
    p.step = 1200;
    p.totalSteps = 6000;
    p.loss = 0.42131;
    p.valLoss = 0.45109;
    p.stepsPerSecond = 3.14;
    p.etaSeconds = 25 * 60 + 40;
    EXPECT_EQ(progressLine(p), "step 1200/6000  loss 0.4213  val 0.4511  3.1 steps/s  ETA 25m40s");
    p.valLoss = NAN;
    p.etaSeconds = NAN;
    EXPECT_EQ(progressLine(p), "step 1200/6000  loss 0.4213  val -  3.1 steps/s  ETA -");
    EXPECT_EQ(formatDuration(45.2), "45s");
    EXPECT_EQ(formatDuration(185), "3m05s");
    EXPECT_EQ(formatDuration(3725), "1h02m");
}

TEST(TrainingOptions, ScheduleWarmsUpThenDecays) {
    TrainingOptions o;
    o.steps = 1100;
    o.learningRate = 1.0;
    o.warmupSteps = 100;
    o.decay = LearningRateDecay::Cosine;
    o.finalLearningRateFactor = 0.1;
    EXPECT_DOUBLE_EQ(learningRateAt(o, 0), 1.0 / 101);
    EXPECT_DOUBLE_EQ(learningRateAt(o, 99), 100.0 / 101);
    EXPECT_DOUBLE_EQ(learningRateAt(o, 100), 1.0);
    EXPECT_NEAR(learningRateAt(o, 600), 0.55, 1e-12);
    EXPECT_NEAR(learningRateAt(o, 1100), 0.1, 1e-12);
    o.decay = LearningRateDecay::Step;
    o.milestones = {0.5, 0.8};
    o.gamma = 0.3;
    EXPECT_DOUBLE_EQ(learningRateAt(o, 599), 1.0);
    EXPECT_DOUBLE_EQ(learningRateAt(o, 600), 0.3);
    EXPECT_NEAR(learningRateAt(o, 900), 0.09, 1e-12);
    o.decay = LearningRateDecay::Constant;
    EXPECT_DOUBLE_EQ(learningRateAt(o, 1000), 1.0);
}

TEST(TrainingOptions, JsonRoundTripAndNamedErrors) {
    TrainingOptions o;
    o.decay = LearningRateDecay::Step;
    o.minutes = 20;
    EXPECT_EQ(TrainingOptions::fromJson(o.toJson()).toJson(), o.toJson());
    nlohmann::json typo = o.toJson();
    typo["learning_rat"] = 1;
    EXPECT_NE(errorOf([&] { TrainingOptions::fromJson(typo, "cfg"); }).find("cfg: field 'learning_rat': unknown field"),
              std::string::npos);
    nlohmann::json bad = o.toJson();
    bad["decay"] = "linear";
    EXPECT_NE(errorOf([&] { TrainingOptions::fromJson(bad, "cfg"); }).find("field 'decay'"), std::string::npos);
    bad = o.toJson();
    bad.erase("seed");
    EXPECT_NE(errorOf([&] { TrainingOptions::fromJson(bad, "cfg"); }).find("field 'seed': missing"), std::string::npos);
}

}  // namespace
}  // namespace momask::train
