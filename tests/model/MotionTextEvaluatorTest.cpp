#include "engine/model/MotionTextEvaluator.h"

#include <cmath>

#include <gtest/gtest.h>

#include "TestData.h"
#include "TinyEvaluator.h"
#include "TextTestCorpus.h"
#include "TrainerTestData.h"
#include "engine/benchmark/EmbeddingMetrics.h"
#include "engine/model/ModelDirectory.h"
#include "engine/train/EvaluatorTrainer.h"
#include "engine/train/TrainingLoop.h"
#include "engine/util/Error.h"

namespace momask::model {
namespace {

TextTokenizer testTokenizer(const std::filesystem::path& dir) {
    return TextTokenizer::load(test::trainTestTokenizer(dir), test::tinyEvaluator().maxTextTokens);
}

TEST(EvaluatorConfig, RoundTripsAndRejectsUnknownFields) {
    const EvaluatorConfig c = test::tinyEvaluator();
    EXPECT_EQ(EvaluatorConfig::fromJson(c.toJson(), "test").toJson(), c.toJson());
    nlohmann::json extra = c.toJson();
    extra["widht"] = 3;
    try {
        EvaluatorConfig::fromJson(extra, "config.json: evaluator");
        FAIL() << "accepted an unknown field";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("config.json: evaluator: field 'widht'"), std::string::npos) << e.what();
    }
    nlohmann::json odd = c.toJson();
    odd["heads"] = 3;
    EXPECT_THROW(EvaluatorConfig::fromJson(odd, "test"), Error);
}

TEST(GaussianKl, MatchesTheClosedForm) {
    const torch::Tensor zeros = torch::zeros({4, 3});
    EXPECT_NEAR(gaussianKl(zeros, zeros, zeros, zeros).item<double>(), 0.0, 1e-9);
    // KL(N(1, 1) || N(0, 1)) = 1/2 per element.
    EXPECT_NEAR(gaussianKl(torch::ones({4, 3}), zeros, zeros, zeros).item<double>(), 0.5, 1e-6);
    // KL(N(0, e) || N(0, 1)) = (e - 1 - 1) / 2.
    EXPECT_NEAR(gaussianKl(zeros, torch::ones({4, 3}), zeros, zeros).item<double>(), (std::exp(1.0) - 2.0) / 2.0, 1e-6);
}

TEST(MotionTextEvaluator, IgnoresFramesPastTheLength) {
    torch::manual_seed(1);
    MotionTextEvaluator evaluator(test::tinyEvaluator(), testTokenizer(test::scratchDir()));
    evaluator->eval();
    torch::NoGradGuard noGrad;
    const torch::Tensor motion = torch::randn({2, 64, 260});
    const torch::Tensor lengths = torch::tensor({40, 64}, torch::kInt64);
    torch::Tensor garbage = motion.clone();
    garbage[0].narrow(0, 40, 24).fill_(100.0f);
    const LatentDistribution a = evaluator->encodeMotion(motion, lengths);
    const LatentDistribution b = evaluator->encodeMotion(garbage, lengths);
    EXPECT_TRUE(torch::allclose(a.mean, b.mean, 1e-5, 1e-5));
    EXPECT_TRUE(torch::allclose(a.h0, b.h0, 1e-5, 1e-5));
    EXPECT_EQ(a.mean.sizes(), (std::vector<int64_t>{2, 32}));
    const torch::Tensor decoded = evaluator->decode(a.mean, lengths, 64);
    EXPECT_EQ(decoded.sizes(), (std::vector<int64_t>{2, 64, 130}));
    EXPECT_EQ(decoded[0].narrow(0, 40, 24).abs().sum().item<float>(), 0.0f);
}

TEST(MotionTextEvaluator, SavesAndLoadsTheSameEmbeddings) {
    const std::filesystem::path dir = test::scratchDir();
    torch::manual_seed(2);
    MotionTextEvaluator evaluator(test::tinyEvaluator(), testTokenizer(dir));
    evaluator->eval();
    evaluator->save(dir);
    MotionTextEvaluator loaded(MotionTextEvaluatorImpl::load(dir));
    torch::NoGradGuard noGrad;
    const std::vector<std::string> captions = {"a person walks forward slowly.", "someone waves."};
    EXPECT_TRUE(torch::equal(evaluator->encodeText(captions).mean, loaded->encodeText(captions).mean));
    EXPECT_EQ(loaded->config().toJson(), test::tinyEvaluator().toJson());
}

TEST(MotionTextEvaluator, LoadNamesTheMissingFile) {
    const std::filesystem::path dir = test::scratchDir();
    try {
        MotionTextEvaluatorImpl::load(dir);
        FAIL() << "loaded an empty directory";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("evaluator.safetensors"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("momask train evaluator"), std::string::npos) << e.what();
    }
}

TEST(EvaluatorTrainer, LearnsToMatchCaptionsAndMotions) {
    const test::TrainerData t = test::trainerData();
    train::TrainingOptions options = test::overfitOptions(120, 20);
    options.minFrames = 64;   // the four 64-frame clips
    torch::manual_seed(3);
    train::EvaluatorTrainer trainer(test::tinyEvaluator(), testTokenizer(test::scratchDir()), t.data, options);
    std::vector<train::TrainingProgress> snapshots;
    train::TrainingLoop(options, test::quietLoop(test::scratchDir(), [&](const train::TrainingProgress& p) {
                            snapshots.push_back(p);
                        })).run(trainer);
    ASSERT_GE(snapshots.size(), 2u);
    EXPECT_LT(snapshots.back().loss, snapshots.front().loss * 0.7)
        << "first " << snapshots.front().loss << " last " << snapshots.back().loss;

    // Every train clip's caption now retrieves its own motion among the four.
    MotionTextEvaluator& evaluator = trainer.evaluator();
    evaluator->eval();
    torch::NoGradGuard noGrad;
    std::vector<std::string> captions;
    std::vector<torch::Tensor> rows;
    for (const train::FeatureClip& clip : t.data.train.clips) {
        if (clip.rows.size(0) != 64) continue;
        captions.push_back(clip.captions.front());
        rows.push_back(clip.rows);
    }
    ASSERT_EQ(captions.size(), 4u);
    const torch::Tensor motion = evaluator->encodeMotion(torch::stack(rows), torch::full({4}, 64, torch::kInt64)).mean;
    const benchmark::RetrievalScores s = benchmark::retrievalScores(evaluator->encodeText(captions).mean, motion, 4);
    EXPECT_DOUBLE_EQ(s.topK[0], 1.0);
}

}  // namespace
}  // namespace momask::model
