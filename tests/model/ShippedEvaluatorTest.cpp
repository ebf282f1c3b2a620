// The shipped evaluator (assets/models/evaluator) tells walking, bowing and waving takes apart by
// their descriptions, and loads with the default model's skeleton and features.
#include <gtest/gtest.h>

#include "TestData.h"
#include "engine/benchmark/EmbeddingMetrics.h"
#include "engine/benchmark/EvaluatorSpace.h"
#include "engine/model/ModelDirectory.h"
#include "engine/motion/Bvh.h"

namespace momask::benchmark {
namespace {

std::filesystem::path shippedEvaluator() { return test::assetsDir() / "models" / "evaluator"; }

TEST(ShippedEvaluator, SharesTheDefaultModelsFeatures) {
    const model::ModelDirectory evaluator(shippedEvaluator()), generator(test::assetsDir() / "models" / "default");
    EXPECT_EQ(evaluator.section("features"), generator.section("features"));
    EXPECT_EQ(evaluator.section("skeleton"), generator.section("skeleton"));
    EvaluatorSpace space = EvaluatorSpace::load(shippedEvaluator());
    EXPECT_EQ(space.evaluator()->config().motionDim, space.codec().layout().essentialDim());
}

TEST(ShippedEvaluator, MatchesBandaiTakesToTheirDescriptions) {
    MOMASK_REQUIRE_MOCAP(mocap);
    EvaluatorSpace space = EvaluatorSpace::load(shippedEvaluator());
    const std::filesystem::path data = mocap / "bandai-namco" / "dataset-1" / "data";
    std::vector<torch::Tensor> rows;
    for (const char* take : {"dataset-1_walk_normal_001.bvh", "dataset-1_bow_normal_001.bvh", "dataset-1_bye_normal_001.bvh"}) {
        const motion::Motion m = motion::readBvh(data / take);
        rows.push_back(space.rowsOf(m.slice(0, std::min(m.frameCount(), 320))));
    }
    const Embeddings motions = space.embedMotions(padMotions(rows));
    const Embeddings texts = space.embedTexts({"A person walks straight ahead at a normal pace.",
                                               "A person stands in place and bends forward at the waist in a bow.",
                                               "A person stands and waves goodbye with the right hand."});
    const RetrievalScores scores = retrievalScores(texts.mean, motions.mean, 3);
    EXPECT_DOUBLE_EQ(scores.topK[0], 1.0);
}

}  // namespace
}  // namespace momask::benchmark
