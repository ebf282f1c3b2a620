#include "engine/benchmark/EmbeddingMetrics.h"

#include <cmath>

#include <gtest/gtest.h>

#include "engine/benchmark/MeanInterval.h"
#include "engine/util/Error.h"

namespace momask::benchmark {
namespace {

torch::Tensor gaussianRows(int64_t n, int64_t d, uint64_t seed) {
    torch::Generator generator = at::detail::createCPUGenerator(seed);
    return torch::randn({n, d}, generator);
}

TEST(FrechetDistance, IsZeroForTheSameSet) {
    const torch::Tensor a = gaussianRows(500, 8, 1);
    EXPECT_NEAR(frechetDistance(a, a), 0.0, 1e-6);
}

TEST(FrechetDistance, OfAShiftedSetIsTheSquaredShift) {
    const torch::Tensor a = gaussianRows(500, 8, 2);
    const torch::Tensor shift = torch::arange(8, torch::kFloat32) * 0.5;
    // Equal covariances: the trace term vanishes and FID = |shift|^2 = 0.25 * sum(i^2) = 35.
    EXPECT_NEAR(frechetDistance(a, a + shift), 35.0, 1e-3);
}

TEST(FrechetDistance, OfAScaledSetFollowsTheClosedForm) {
    // b = 2a: C_b = 4 C_a, (C_a C_b)^(1/2) = 2 C_a, so FID = |mu_a|^2 + tr(C_a + 4 C_a - 4 C_a) = |mu_a|^2 + tr(C_a).
    const torch::Tensor a = gaussianRows(400, 6, 3) + 1.0;
    const torch::Tensor mean = a.to(torch::kFloat64).mean(0);
    const torch::Tensor centred = a.to(torch::kFloat64) - mean;
    const double traceCov = (centred.pow(2).sum() / (a.size(0) - 1)).item<double>();
    EXPECT_NEAR(frechetDistance(a, 2 * a), mean.pow(2).sum().item<double>() + traceCov, 1e-3);
}

TEST(FrechetDistance, RefusesMismatchedSets) {
    EXPECT_THROW(frechetDistance(gaussianRows(10, 4, 1), gaussianRows(10, 5, 1)), Error);
    EXPECT_THROW(frechetDistance(gaussianRows(1, 4, 1), gaussianRows(10, 4, 1)), Error);
}

TEST(RetrievalScores, MatchedEmbeddingsAreAlwaysFirst) {
    const torch::Tensor text = gaussianRows(250, 16, 4);
    const RetrievalScores s = retrievalScores(text, text, 100);
    EXPECT_EQ(s.samples, 200);   // the partial third pool is dropped
    for (double top : s.topK) EXPECT_DOUBLE_EQ(top, 1.0);
    EXPECT_NEAR(s.matchingScore, 1.0, 1e-9);
    EXPECT_NEAR(s.mmDistance, 0.0, 1e-9);
}

TEST(RetrievalScores, UnrelatedEmbeddingsScoreChance) {
    const RetrievalScores s = retrievalScores(gaussianRows(20000, 16, 5), gaussianRows(20000, 16, 6), 100);
    EXPECT_NEAR(s.topK[0], 0.01, 0.004);
    EXPECT_NEAR(s.topK[1], 0.02, 0.005);
    EXPECT_NEAR(s.topK[2], 0.03, 0.006);
    EXPECT_NEAR(s.matchingScore, 0.0, 0.01);
}

TEST(RetrievalScores, CountsRanksWithinEachPool) {
    // Pool of 2: text 0 is closer to motion 1 than to its own; text 1 is closest to its own.
    const torch::Tensor text = torch::tensor({{1.0f, 0.0f}, {1.0f, 0.2f}});
    const torch::Tensor motion = torch::tensor({{0.0f, 1.0f}, {1.0f, 0.1f}});
    const RetrievalScores s = retrievalScores(text, motion, 2);
    EXPECT_DOUBLE_EQ(s.topK[0], 0.5);
    EXPECT_DOUBLE_EQ(s.topK[1], 1.0);
}

TEST(Diversity, IsZeroForIdenticalRowsAndScalesWithTheEmbedding) {
    EXPECT_DOUBLE_EQ(diversity(torch::ones({50, 4}), 30, 7), 0.0);
    const torch::Tensor x = gaussianRows(50, 4, 8);
    EXPECT_NEAR(diversity(2 * x, 30, 9), 2 * diversity(x, 30, 9), 1e-9);
    EXPECT_THROW(diversity(x, 51, 9), Error);
}

TEST(Multimodality, IsZeroForIdenticalGenerations) {
    const torch::Tensor groups = gaussianRows(5, 3, 10).unsqueeze(1).expand({5, 10, 3}).contiguous();
    EXPECT_DOUBLE_EQ(multimodality(groups, 10, 11), 0.0);
    EXPECT_GT(multimodality(gaussianRows(50, 3, 12).view({5, 10, 3}), 10, 11), 0.5);
}

TEST(MeanInterval, IsTheReferenceFormula) {
    const MeanInterval m = meanInterval({1.0, 2.0, 3.0});
    EXPECT_DOUBLE_EQ(m.mean, 2.0);
    EXPECT_NEAR(m.interval, 1.96 * std::sqrt(2.0 / 3.0) / std::sqrt(3.0), 1e-12);
    EXPECT_EQ(m.repeats, 3);
    EXPECT_THROW(meanInterval({}), Error);
}

}  // namespace
}  // namespace momask::benchmark
