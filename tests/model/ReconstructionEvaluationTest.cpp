// The tokenizer evaluation on a tiny random model: which clips count, the token rates of every
// scale prefix, errors that are exact where the answer is known, and the gait of a walking clip.
#include "engine/train/ReconstructionEvaluation.h"

#include <cmath>

#include <gtest/gtest.h>

#include "GeneratorTestModel.h"
#include "TestData.h"
#include "engine/SteppingMotion.h"
#include "engine/data/MotionFacts.h"
#include "engine/model/MotionModel.h"

namespace momask::train {
namespace {

FeatureClip clipOf(const std::string& id, torch::Tensor rows) {
    FeatureClip c;
    c.id = id;
    c.captions = {"a clip"};
    c.rows = std::move(rows);
    return c;
}

TEST(ReconstructionEvaluation, CountsWholeFrameUnitsAndEveryScalePrefix) {
    model::MotionModel m = model::MotionModel::load(test::writeTinyModel(test::scratchDir() / "model"));
    const int dim = m.codec().layout().dim();
    torch::manual_seed(3);
    FeatureClips clips;
    clips.layout = m.codec().layout();
    clips.clips.push_back(clipOf("long", 0.3 * torch::randn({100, dim})));   // cut to 64 frames (maxFrames)
    clips.clips.push_back(clipOf("mid", 0.3 * torch::randn({40, dim})));     // cut to 32 frames (2 units of 16)
    clips.clips.push_back(clipOf("short", 0.3 * torch::randn({10, dim})));   // less than one unit: skipped

    const ReconstructionReport r = evaluateReconstruction(m.tokenizer(), clips, m.stats(), m.codec());
    EXPECT_EQ(r.clips, 2);
    EXPECT_EQ(r.skippedClips, 1);
    EXPECT_DOUBLE_EQ(r.seconds, (64 + 32) / 30.0);
    ASSERT_EQ(r.prefixes.size(), 3u);   // scales {4, 2, 1}, 4x down-sampling: 7.5 latent steps per second
    EXPECT_NEAR(r.prefixes[0].tokensPerSecond, 7.5 / 4, 1e-9);
    EXPECT_NEAR(r.prefixes[1].tokensPerSecond, 7.5 / 4 + 7.5 / 2, 1e-9);
    EXPECT_NEAR(r.prefixes[2].tokensPerSecond, 7.5 / 4 + 7.5 / 2 + 7.5, 1e-9);
    for (const ScalePrefixError& e : r.prefixes) {
        EXPECT_GT(e.mpjpeCm, 0.0) << "a random tokenizer does not reconstruct exactly";
        EXPECT_GT(e.bodyMpjpeCm, 0.0);
        EXPECT_TRUE(std::isfinite(e.mpjpeCm) && std::isfinite(e.bodyMpjpeCm));
    }
}

TEST(ReconstructionEvaluation, AWalkingClipIsJudgedByItsOwnStepsAndPlantingStopsTheSkate) {
    model::MotionModel m = model::MotionModel::load(test::writeTinyModel(test::scratchDir() / "model"));
    const motion::Motion walk = test::steppingMotion(test::bandaiLikeCharacter(), test::Gait{});   // 1.1 m/s, planted
    features::FeatureRows rows = m.codec().encode(walk);
    m.stats().normalise(rows);
    FeatureClips clips;
    clips.layout = m.codec().layout();
    clips.clips.push_back(clipOf("walk", torch::from_blob(rows.values.data(), {rows.frames, rows.layout.dim()}).clone()));

    const ReconstructionReport r = evaluateReconstruction(m.tokenizer(), clips, m.stats(), m.codec());
    const int64_t evaluated = m.tokenizer()->config().maxFrames;   // the clip is cut to this
    ASSERT_GT(clips.clips[0].rows.size(0), evaluated);
    const data::MotionFacts truth =
        data::analyseMotion(decodeNormalisedRows(clips.clips[0].rows.narrow(0, 0, evaluated), m.stats(), m.codec()));
    ASSERT_TRUE(truth.stepping) << "the synthetic walk must step for this test to mean anything";
    EXPECT_EQ(r.gait.steppingClips, 1);
    EXPECT_NEAR(r.gait.truthFootSkateCmPerSecond, truth.footSkateCmPerSecond, 1e-3);
    EXPECT_NEAR(r.gait.truthSpeedMetersPerSecond, truth.meanSpeedMetersPerSecond(), 1e-5);
    EXPECT_LE(r.gait.stillStepping, 1);
    EXPECT_LE(r.gait.steppingPlanted, 1);
    EXPECT_LE(r.gait.plantedFootSkateCmPerSecond, r.gait.reconstructionFootSkateCmPerSecond + 1e-3);
    // Every prefix of scales is judged too; the last one is the gait above.
    for (const ScalePrefixError& e : r.prefixes) {
        EXPECT_LE(e.stillStepping, r.gait.steppingClips);
        EXPECT_LE(e.steppingPlanted, r.gait.steppingClips);
    }
    EXPECT_EQ(r.prefixes.back().stillStepping, r.gait.stillStepping);
    EXPECT_EQ(r.prefixes.back().steppingPlanted, r.gait.steppingPlanted);
}

TEST(ReconstructionEvaluation, AnEmptySplitGivesZerosNotNaNs) {
    model::MotionModel m = model::MotionModel::load(test::writeTinyModel(test::scratchDir() / "model"));
    FeatureClips none;
    none.layout = m.codec().layout();
    const ReconstructionReport r = evaluateReconstruction(m.tokenizer(), none, m.stats(), m.codec());
    EXPECT_EQ(r.clips, 0);
    EXPECT_EQ(r.gait.steppingClips, 0);
    EXPECT_EQ(r.gait.truthFootSkateCmPerSecond, 0.0);
    for (const ScalePrefixError& e : r.prefixes) {
        EXPECT_EQ(e.mpjpeCm, 0.0);
        EXPECT_EQ(e.tokensPerSecond, 0.0);
    }
}

}  // namespace
}  // namespace momask::train
