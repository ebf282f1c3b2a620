#include "engine/train/RootRefinerTrainer.h"

#include <gtest/gtest.h>

#include "TestData.h"
#include "TrainerTestData.h"
#include "engine/train/TrainingLoop.h"

namespace momask::train {
namespace {

model::RootRefinerConfig tinyRefiner() {
    model::RootRefinerConfig c;
    c.featureDim = 260;
    c.width = 32;
    c.dilations = {3, 1};
    c.dropout = 0.1;
    c.windowFrames = 48;
    return c;
}

TrainingOptions refinerOptions() { return test::overfitOptions(150, 15); }

LoopControl quiet(std::function<void(const TrainingProgress&)> onProgress = {}) {
    return test::quietLoop(test::scratchDir(), std::move(onProgress));
}

TEST(RootRefinerTrainer, OverfitsOneBatch) {
    const test::TrainerData t = test::trainerData();
    torch::manual_seed(4);
    RootRefinerTrainer trainer(tinyRefiner(), t.data, refinerOptions());
    EXPECT_EQ(trainer.batcher().batch(0, 4).features.size(1), 48);
    std::vector<TrainingProgress> snapshots;
    TrainingLoop(refinerOptions(), quiet([&](const TrainingProgress& p) { snapshots.push_back(p); })).run(trainer);
    ASSERT_EQ(snapshots.size(), 11u);
    const double first = snapshots.front().loss, last = snapshots[9].loss;
    EXPECT_LT(last, first / 5) << "first " << first << " last " << last;
    const double error = snapshots.back().valMetrics.at("velocity_error_cm_s");
    EXPECT_GT(error, 0.0);
    EXPECT_TRUE(std::isfinite(error));
}

TEST(RootRefinerTrainer, ResumesExactlyWithNoiseAndDropout) {
    const test::TrainerData t = test::trainerData();
    TrainingOptions options = refinerOptions();
    options.steps = 12;
    options.logEvery = 1;
    options.validateEvery = 4;
    torch::manual_seed(5);
    RootRefinerTrainer straight(tinyRefiner(), t.data, options);
    TrainingLoop(options, quiet()).run(straight);

    std::atomic<bool> cancel{false};
    LoopControl first = quiet([&](const TrainingProgress& p) {
        if (p.step == 6) cancel = true;
    });
    first.cancel = &cancel;
    torch::manual_seed(5);
    RootRefinerTrainer interrupted(tinyRefiner(), t.data, options);
    EXPECT_EQ(TrainingLoop(options, first).run(interrupted).step, 6);
    LoopControl again = first;   // the same folder (quiet() would empty this test's scratch folder again)
    again.cancel = nullptr;
    again.onProgress = {};
    again.resume = true;
    torch::manual_seed(6);   // other initial weights: the checkpoint must bring the state back
    RootRefinerTrainer resumed(tinyRefiner(), t.data, options);
    TrainingLoop(options, again).run(resumed);
    const auto a = straight.refiner()->parameters(), b = resumed.refiner()->parameters();
    for (size_t i = 0; i < a.size(); ++i) EXPECT_TRUE(torch::equal(a[i], b[i])) << i;
}

}  // namespace
}  // namespace momask::train
