#include <gtest/gtest.h>

#include <torch/torch.h>

#include "engine/model/MultiScaleQuantizer.h"
#include "engine/model/TokenLayout.h"
#include "engine/util/Error.h"
#include "MotionTokenizerFixtures.h"

using namespace momask::model;

namespace {

QuantizerOptions options(std::vector<int> scales, int k, int c) {
    QuantizerOptions o;
    o.scales = std::move(scales);
    o.codebookSize = k;
    o.codeDim = c;
    return o;
}

// Smooth random latents [B, C, N]: a random walk along time, so that coarse scales carry signal.
torch::Tensor smoothLatents(int64_t b, int64_t c, int64_t n, uint64_t seed) {
    auto gen = at::detail::createCPUGenerator(seed);
    return torch::randn({b, c, n}, gen).cumsum(2) * 0.3;
}

void setCodebook(MultiScaleQuantizer& q, const torch::Tensor& values) {
    torch::NoGradGuard noGrad;
    const_cast<torch::Tensor&>(q->codebook()).copy_(values);
}

torch::Tensor buffer(MultiScaleQuantizer& q, const std::string& name) {
    for (const auto& item : q->named_buffers())
        if (item.key() == name) return item.value();
    ADD_FAILURE() << "no buffer " << name;
    return {};
}

}  // namespace

TEST(MultiScaleQuantizer, HasExactlyOneCodebookSharedByAllScales) {
    MultiScaleQuantizer q(options({4, 2, 1}, 16, 3));
    EXPECT_TRUE(q->parameters().empty()) << "the codebook is a buffer, not a parameter";
    int codebooks = 0;
    for (const auto& item : q->named_buffers())
        if (item.key().find("codebook") != std::string::npos) ++codebooks;
    EXPECT_EQ(codebooks, 1);
    EXPECT_EQ(q->codebook().sizes(), (std::vector<int64_t>{16, 3}));

    // The same id means the same vector at every scale: a constant token decodes to that row.
    setCodebook(q, torch::arange(48, torch::kFloat).view({16, 3}));
    for (int scale = 0; scale < 3; ++scale) {
        std::vector<torch::Tensor> tokens;
        for (int i = 0; i <= scale; ++i) {
            const int s = q->scales()[i];
            tokens.push_back(torch::full({2, 8 / s}, i == scale ? 5 : -1, torch::kLong));
        }
        const auto sum = q->dequantize(tokens);
        ASSERT_EQ(sum.sizes(), (std::vector<int64_t>{2, 3, 8}));
        EXPECT_TRUE(torch::allclose(sum, q->codebook()[5].view({1, 3, 1}).expand({2, 3, 8})));
    }
}

TEST(MultiScaleQuantizer, UpsamplesLinearlyWithoutAlignedCorners) {
    MultiScaleQuantizer q(options({2, 1}, 2, 1));
    setCodebook(q, torch::tensor({{1.0f}, {3.0f}}));
    const auto up = q->dequantize({torch::tensor({{0, 1}}, torch::kLong)});   // 2 slots -> 4 steps
    const auto expected = torch::tensor({1.0f, 1.5f, 2.5f, 3.0f});
    EXPECT_TRUE(torch::allclose(up.view({4}), expected)) << up;
}

TEST(MultiScaleQuantizer, DownsamplesByAreaAndPicksTheNearestCode) {
    MultiScaleQuantizer q(options({2, 1}, 4, 1));
    q->eval();
    setCodebook(q, torch::tensor({{0.0f}, {1.0f}, {2.0f}, {3.0f}}));
    // Pairs average to 1.0 and 3.0 (the first element would give 0, the maximum 2).
    const auto tokens = q->encode(torch::tensor({0.0f, 2.0f, 3.0f, 3.0f}).view({1, 1, 4}), torch::tensor({4}, torch::kLong));
    EXPECT_TRUE(torch::equal(tokens[0], torch::tensor({{1, 3}}, torch::kLong))) << tokens[0];
    // Residual after the coarse scale: x - linear_up([1, 3]) = [0-1, 2-1.5, 3-2.5, 3-3] -> nearest [0, 0/1, 0/1, 0].
    EXPECT_EQ(tokens[1][0][0].item<int64_t>(), 0);
    EXPECT_EQ(tokens[1][0][3].item<int64_t>(), 0);
}

TEST(MultiScaleQuantizer, SlotsAndValidTokensAgreeWithTokenLayout) {
    const TokenLayout layout{{4, 2, 1}, 20};
    MultiScaleQuantizer q(options(layout.scales, 8, 4));
    q->eval();
    const auto lengths = torch::tensor({20, 13, 3}, torch::kLong);
    const auto tokens = q->encode(smoothLatents(3, 4, 20, 1), lengths);
    ASSERT_EQ(static_cast<int>(tokens.size()), layout.scaleCount());
    for (int i = 0; i < layout.scaleCount(); ++i) {
        EXPECT_EQ(tokens[i].size(1), layout.slots(i));
        for (int b = 0; b < 3; ++b) {
            const int n = static_cast<int>(lengths[b].item<int64_t>());
            EXPECT_EQ((tokens[i][b] >= 0).sum().item<int64_t>(), layout.validTokens(i, n)) << "scale " << i << " row " << b;
            EXPECT_EQ((tokens[i][b].slice(0, 0, layout.validTokens(i, n)) >= 0).all().item<bool>(), true);
        }
    }
}

TEST(MultiScaleQuantizer, FirstTrainingCallInitialisesTheCodebookFromTheBatch) {
    auto o = options({2, 1}, 8, 4);
    o.emaDecay = 1.0 - 1e-7;      // keep the drawn codes (almost) unchanged by the same call's update
    o.deadCodeThreshold = 1e-9;   // and unrevived
    MultiScaleQuantizer q(o);
    EXPECT_FALSE(q->initialised());
    const auto x = smoothLatents(4, 4, 16, 2);
    q->forward(x, torch::full({4}, 16, torch::kLong));
    EXPECT_TRUE(q->initialised());
    // Every code is a distinct coarse-scale residual vector (pair mean) of the first batch.
    const auto pooled = torch::avg_pool1d(x, 2, 2).permute({0, 2, 1}).reshape({-1, 4});
    // (in double: float cdist goes through a matrix product and is only good to ~5e-4 here)
    const auto nearest = std::get<0>(torch::cdist(q->codebook().to(torch::kDouble), pooled.to(torch::kDouble)).min(1));
    EXPECT_LT(nearest.max().item<double>(), 1e-5);
    const auto pairwise = torch::cdist(q->codebook(), q->codebook()) + torch::eye(8) * 1e3;
    EXPECT_GT(pairwise.min().item<float>(), 1e-4f) << "drawn without replacement";
}

TEST(MultiScaleQuantizer, EmaUpdateMovesAssignedCodesTowardTheirVectors) {
    auto o = options({1}, 4, 2);
    o.deadCodeThreshold = 1e-6;   // no revival: only the EMA moves codes
    MultiScaleQuantizer q(o);
    q->forward(smoothLatents(2, 2, 8, 3), torch::full({2}, 8, torch::kLong));   // initialise
    const auto before = q->codebook().clone();
    const auto sum = buffer(q, "code_sum").clone();
    const auto count = buffer(q, "code_count").clone();

    const auto v = torch::tensor({5.0f, -4.0f});
    const auto out = q->forward(v.view({1, 2, 1}).expand({3, 2, 6}).contiguous(), torch::full({3}, 6, torch::kLong));
    const auto assigned = torch::bincount(out.tokens[0].reshape({-1}), {}, 4).to(torch::kFloat);
    const double mu = o.emaDecay;
    const auto expected = (mu * sum + (1 - mu) * assigned.unsqueeze(1) * v.unsqueeze(0)) /
                          (mu * count + (1 - mu) * assigned).unsqueeze(1);
    EXPECT_TRUE(torch::allclose(q->codebook(), expected, 1e-5, 1e-5));
    for (int k = 0; k < 4; ++k) {
        if (assigned[k].item<float>() == 0) continue;
        EXPECT_LT((q->codebook()[k] - v).norm().item<float>(), (before[k] - v).norm().item<float>()) << "code " << k;
    }
    EXPECT_GT(assigned.sum().item<float>(), 0);
}

TEST(MultiScaleQuantizer, DeadCodesAreRevivedFromTheBatchEvenWithFewVectors) {
    MultiScaleQuantizer q(options({1}, 64, 2));
    q->forward(torch::randn({4, 2, 32}) * 0.5, torch::full({4}, 32, torch::kLong));   // codes near 0
    // A far-away cluster of only 8 vectors (fewer than K): few codes win, the rest die and are revived.
    const auto far = torch::randn({1, 2, 8}) * 0.1 + 10.0;
    int64_t revived = 0;
    for (int step = 0; step < 2; ++step) revived += q->forward(far, torch::full({1}, 8, torch::kLong)).revivedCodes;
    EXPECT_GT(revived, 32);
    const auto nearCluster = ((q->codebook() - 10.0).norm(2, 1) < 1.0).sum().item<int64_t>();
    EXPECT_GT(nearCluster, 32) << "revived codes must come from the batch's vectors";
    q->eval();
    const auto used = q->forward(far, torch::full({1}, 8, torch::kLong)).usedCodes;
    EXPECT_GT(used, 4) << "after revival the cluster is covered by many codes";
}

TEST(MultiScaleQuantizer, ResidualNormShrinksScaleByScale) {
    momask::model::test::SingleThreaded singleThreaded;
    MultiScaleQuantizer q(options({8, 4, 2, 1}, 128, 8));
    const auto x = smoothLatents(8, 8, 32, 4);
    const auto lengths = torch::tensor({32, 32, 24, 32, 16, 32, 28, 32}, torch::kLong);
    for (int step = 0; step < 30; ++step) q->forward(x, lengths);
    q->eval();
    const auto out = q->forward(x, lengths);
    const auto valid = (torch::arange(32).view({1, 32}) < lengths.view({8, 1})).unsqueeze(1).to(torch::kFloat);
    double previous = ((x * valid).norm(2, {1}).sum() / valid.sum()).item<double>();
    ASSERT_EQ(out.residualNorms.size(), 4u);
    for (size_t i = 0; i < out.residualNorms.size(); ++i) {
        EXPECT_LT(out.residualNorms[i], previous) << "scale " << i;
        previous = out.residualNorms[i];
    }
    EXPECT_LT(out.residualNorms.back(), 0.5 * ((x * valid).norm(2, {1}).sum() / valid.sum()).item<double>());
}

TEST(MultiScaleQuantizer, OutputIsStraightThroughAndZeroPastTheLength) {
    MultiScaleQuantizer q(options({2, 1}, 16, 4));
    q->forward(smoothLatents(2, 4, 8, 5), torch::full({2}, 8, torch::kLong));
    q->eval();
    const auto x = smoothLatents(2, 4, 8, 6).requires_grad_(true);
    const auto out = q->forward(x, torch::tensor({8, 5}, torch::kLong));
    EXPECT_TRUE(torch::equal(out.quantized[1].slice(1, 5), torch::zeros({4, 3})));
    // Forward value = dequantized tokens; gradient passes straight through on valid steps.
    EXPECT_TRUE(torch::allclose(out.quantized.detach()[0], q->dequantize(out.tokens)[0], 1e-5, 1e-6));
    out.quantized.sum().backward();
    const auto g = x.grad();
    EXPECT_TRUE(torch::equal(g[0], torch::ones({4, 8})));
    EXPECT_TRUE(torch::equal(g[1].slice(1, 0, 5), torch::ones({4, 5})));
    EXPECT_TRUE(torch::equal(g[1].slice(1, 5), torch::zeros({4, 3})));
}

TEST(MultiScaleQuantizer, CommitLossIsTheMeanSquaredQuantisationError) {
    MultiScaleQuantizer q(options({1}, 16, 4));
    q->forward(smoothLatents(2, 4, 8, 7), torch::full({2}, 8, torch::kLong));
    q->eval();
    const auto x = smoothLatents(2, 4, 8, 8).requires_grad_(true);
    const auto out = q->forward(x, torch::tensor({8, 6}, torch::kLong));
    const auto codes = q->dequantize(out.tokens);
    const auto err = (x.detach() - codes).pow(2);
    const auto expected = (err[0].sum() + err[1].slice(1, 0, 6).sum()) / (14 * 4);
    EXPECT_NEAR(out.commitLoss.item<float>(), expected.item<float>(), 1e-5);
    out.commitLoss.backward();
    EXPECT_TRUE(x.grad().defined());
    EXPECT_GT(out.perplexity.item<float>(), 1.0f);
    EXPECT_GE(out.usedCodes, 2);
}

TEST(MultiScaleQuantizer, RejectsBadShapesAndTokens) {
    MultiScaleQuantizer q(options({4, 1}, 8, 2));
    EXPECT_THROW(q->encode(torch::zeros({1, 3, 8}), torch::tensor({8}, torch::kLong)), momask::Error);   // code dim
    EXPECT_THROW(q->encode(torch::zeros({1, 2, 6}), torch::tensor({6}, torch::kLong)), momask::Error);   // 6 % 4
    EXPECT_THROW(q->encode(torch::zeros({1, 2, 8}), torch::tensor({9}, torch::kLong)), momask::Error);   // length
    EXPECT_THROW(q->dequantize({torch::full({1, 2}, 8, torch::kLong)}), momask::Error);                  // id >= K
    EXPECT_THROW(q->dequantize({torch::zeros({1, 2}, torch::kLong), torch::zeros({1, 7}, torch::kLong)}), momask::Error);
}
