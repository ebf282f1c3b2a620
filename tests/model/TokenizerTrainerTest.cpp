#include "engine/train/TokenizerTrainer.h"

#include <gtest/gtest.h>

#include "TestData.h"
#include "TrainerTestData.h"
#include "engine/train/TrainingLoop.h"

namespace momask::train {
namespace {

// One batch (the four 64-frame train clips, whole: the crop is the clip) seen over and over.
TEST(TokenizerTrainer, OverfitsOneBatch) {
    const test::TrainerData t = test::trainerData();
    const TrainingOptions options = test::overfitOptions(120, 10);   // minFrames 64 drops the 20-frame clip
    TokenizerTrainer trainer(test::tinyTrainerTokenizer(), t.data, *t.codec, options);
    EXPECT_EQ(trainer.batcher().clipCount(), 4);
    EXPECT_EQ(trainer.batcher().droppedClips(), 1);

    std::vector<TrainingProgress> snapshots;
    const LoopControl control = test::quietLoop(test::scratchDir(), [&](const TrainingProgress& p) { snapshots.push_back(p); });
    const TrainingResult result = TrainingLoop(options, control).run(trainer);

    ASSERT_GE(snapshots.size(), 12u);
    const double first = snapshots.front().loss, last = snapshots[11].loss;
    EXPECT_LT(last, first / 4) << "first " << first << " last " << last;
    EXPECT_GT(snapshots[11].metrics.at("used_codes"), 4.0);
    EXPECT_GT(snapshots[11].metrics.at("perplexity"), 2.0);
    for (const char* name : {"recon", "root", "essential", "commit", "revived_codes"})
        EXPECT_TRUE(snapshots[11].metrics.count(name)) << name;
    const TrainingProgress& validation = snapshots.back();
    EXPECT_TRUE(std::isfinite(result.valLoss));
    for (const char* name : {"recon", "commit", "perplexity", "used_codes", "mpjpe_cm"})
        EXPECT_TRUE(validation.valMetrics.count(name)) << name;
    EXPECT_GT(validation.valMetrics.at("mpjpe_cm"), 0.0);
    EXPECT_LT(validation.valMetrics.at("mpjpe_cm"), 200.0);
}

TEST(TokenizerTrainer, BatchesUseTheTokenizersFrameUnit) {
    const test::TrainerData t = test::trainerData(70);
    TrainingOptions options;
    options.minFrames = 30;
    const model::TokenizerConfig config = test::tinyTrainerTokenizer();
    const BatcherOptions b = tokenizerBatcherOptions(config, options, 1);
    EXPECT_EQ(b.frameUnit, 16);
    EXPECT_EQ(b.minFrames, 32);   // rounded up to the unit
    EXPECT_EQ(b.maxFrames, 64);
    const MotionBatch batch = TokenizerTrainer(config, t.data, *t.codec, options).batcher().batch(0, 4);
    for (int i = 0; i < 4; ++i) EXPECT_EQ(batch.lengths[i].item<int64_t>(), 64);
}

}  // namespace
}  // namespace momask::train
