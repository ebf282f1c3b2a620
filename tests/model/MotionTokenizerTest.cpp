#include <gtest/gtest.h>

#include <torch/torch.h>

#include "MotionTokenizerFixtures.h"
#include "TestData.h"
#include "engine/model/MotionTokenizer.h"
#include "engine/model/TokenizerLoss.h"
#include "engine/util/Error.h"

using namespace momask::model;
using momask::model::test::SingleThreaded;
using momask::model::test::smoothFeatures;
using momask::model::test::tinyTokenizerConfig;

namespace {

struct Batch {
    torch::Tensor features, lengths;
};

Batch tinyBatch(const TokenizerConfig& c, uint64_t seed = 7) {
    const auto lengths = torch::tensor({64, 40, 17}, torch::kLong);
    return {smoothFeatures(3, 64, c.featureDim, lengths, seed), lengths};
}

// A few optimiser steps, so that the codebook is initialised and the weights are not random.
void trainSteps(MotionTokenizer& tokenizer, const Batch& batch, int steps, double lr = 2e-3) {
    TokenizerLoss loss(tokenizer->config());
    torch::optim::Adam adam(tokenizer->parameters(), torch::optim::AdamOptions(lr));
    tokenizer->train();
    for (int i = 0; i < steps; ++i) {
        const auto out = tokenizer->forward(batch.features, batch.lengths);
        const auto terms = loss(out.reconstruction, batch.features, batch.lengths, out.commitLoss);
        adam.zero_grad();
        terms.total.backward();
        adam.step();
    }
}

}  // namespace

TEST(MotionTokenizer, EncodeGivesOneTokenSequencePerScaleAndDecodeRestoresTheShape) {
    SingleThreaded singleThreaded;
    torch::manual_seed(1);
    const auto c = tinyTokenizerConfig();
    MotionTokenizer tokenizer(c);
    const auto batch = tinyBatch(c);
    trainSteps(tokenizer, batch, 2);
    tokenizer->eval();
    const auto tokens = tokenizer->encode(batch.features, batch.lengths);
    ASSERT_EQ(tokens.size(), c.scales.size());
    const auto layout = c.layout();
    for (size_t i = 0; i < tokens.size(); ++i) {
        EXPECT_EQ(tokens[i].sizes(), (std::vector<int64_t>{3, 16 / c.scales[i]}));
        EXPECT_EQ(tokens[i].scalar_type(), torch::kLong);
        for (int b = 0; b < 3; ++b) {
            const int n = static_cast<int>(batch.lengths[b].item<int64_t>()) / 4;
            EXPECT_EQ((tokens[i][b] >= 0).sum().item<int64_t>(), layout.validTokens(static_cast<int>(i), n));
        }
    }
    const auto decoded = tokenizer->decode(tokens, batch.lengths);
    EXPECT_EQ(decoded.sizes(), batch.features.sizes());
    EXPECT_TRUE(torch::equal(decoded[2].slice(0, 17), torch::zeros({64 - 17, c.featureDim}))) << "zero past m";
    // Decoding the tokens is what the (eval-mode) forward pass reconstructs.
    const auto forward = tokenizer->forward(batch.features, batch.lengths).reconstruction;
    EXPECT_TRUE(torch::allclose(decoded, forward, 1e-4, 1e-4));
}

TEST(MotionTokenizer, FlatTokensFollowTheTokenLayout) {
    SingleThreaded singleThreaded;
    torch::manual_seed(2);
    const auto c = tinyTokenizerConfig();
    MotionTokenizer tokenizer(c);
    tokenizer->eval();
    const auto batch = tinyBatch(c);
    const auto tokens = tokenizer->encode(batch.features, batch.lengths);
    const auto layout = c.layout();
    const auto flat = flattenTokens(tokens, layout);
    ASSERT_EQ(flat.sizes(), (std::vector<int64_t>{3, layout.totalSlots()}));
    for (int b = 0; b < 3; ++b) {
        const int n = static_cast<int>(batch.lengths[b].item<int64_t>()) / 4;
        EXPECT_EQ((flat[b] >= 0).sum().item<int64_t>(), layout.validTotal(n));
    }
    for (int i = 0; i < layout.scaleCount(); ++i)
        EXPECT_TRUE(torch::equal(flat.slice(1, layout.firstSlot(i), layout.firstSlot(i) + tokens[i].size(1)), tokens[i]));
    const auto back = splitTokens(flat, layout);
    for (size_t i = 0; i < tokens.size(); ++i) EXPECT_TRUE(torch::equal(back[i], tokens[i]));

    // A shorter padded batch: its tokens pad out to the full layout, and split back to its length.
    const auto shortLengths = torch::tensor({32, 20}, torch::kLong);
    const auto shortTokens = tokenizer->encode(smoothFeatures(2, 32, c.featureDim, shortLengths), shortLengths);
    const auto shortFlat = flattenTokens(shortTokens, layout);
    EXPECT_EQ(shortFlat.size(1), layout.totalSlots());
    const auto shortBack = splitTokens(shortFlat, layout, 8);
    for (size_t i = 0; i < shortTokens.size(); ++i) EXPECT_TRUE(torch::equal(shortBack[i], shortTokens[i]));
}

TEST(MotionTokenizer, DecodesFromOnlyTheCoarseScales) {
    SingleThreaded singleThreaded;
    torch::manual_seed(3);
    const auto c = tinyTokenizerConfig();
    MotionTokenizer tokenizer(c);
    const auto batch = tinyBatch(c);
    trainSteps(tokenizer, batch, 20);
    tokenizer->eval();
    const auto tokens = tokenizer->encode(batch.features, batch.lengths);
    TokenizerLoss loss(c);
    std::vector<double> errors;
    for (size_t count = 1; count <= tokens.size(); ++count) {
        const std::vector<torch::Tensor> prefix(tokens.begin(), tokens.begin() + static_cast<long>(count));
        const auto decoded = tokenizer->decode(prefix, batch.lengths);
        ASSERT_EQ(decoded.sizes(), batch.features.sizes());
        ASSERT_TRUE(torch::isfinite(decoded).all().item<bool>());
        errors.push_back(loss(decoded, batch.features, batch.lengths, torch::zeros({})).all.item<double>());
    }
    EXPECT_GT(errors.front(), errors.back()) << "the fine scales add detail";
    // A scale can also be left out in the middle by passing no tokens (-1) for it.
    auto skipMiddle = tokens;
    skipMiddle[1] = torch::full_like(tokens[1], -1);
    EXPECT_EQ(tokenizer->decode(skipMiddle, batch.lengths).sizes(), batch.features.sizes());
}

TEST(MotionTokenizer, OverfitsOneBatch) {
    SingleThreaded singleThreaded;
    torch::manual_seed(4);
    const auto c = tinyTokenizerConfig();
    MotionTokenizer tokenizer(c);
    const auto batch = tinyBatch(c, 11);
    TokenizerLoss loss(c);
    torch::optim::Adam adam(tokenizer->parameters(), torch::optim::AdamOptions(3e-3));
    tokenizer->train();
    double first = 0, last = 0;
    for (int step = 0; step < 250; ++step) {
        const auto out = tokenizer->forward(batch.features, batch.lengths);
        const auto terms = loss(out.reconstruction, batch.features, batch.lengths, out.commitLoss);
        adam.zero_grad();
        terms.total.backward();
        adam.step();
        if (step == 0) first = terms.all.item<double>();
        last = terms.all.item<double>();
    }
    EXPECT_LT(last, first / 8) << "reconstruction loss " << first << " -> " << last;
}

TEST(MotionTokenizer, FullScaleAblationRepeatsFullResolutionLayers) {
    SingleThreaded singleThreaded;
    torch::manual_seed(5);
    const auto c = TokenizerConfig::fullScale(tinyTokenizerConfig(), 3);
    EXPECT_EQ(c.scales, (std::vector<int>{1, 1, 1}));
    EXPECT_EQ(c.layout().totalSlots(), 3 * 16);
    MotionTokenizer tokenizer(c);
    const auto batch = tinyBatch(c);
    trainSteps(tokenizer, batch, 15);
    tokenizer->eval();
    const auto out = tokenizer->forward(batch.features, batch.lengths);
    ASSERT_EQ(out.residualNorms.size(), 3u);
    EXPECT_LT(out.residualNorms[1], out.residualNorms[0]);
    EXPECT_LT(out.residualNorms[2], out.residualNorms[1]);
    const auto tokens = tokenizer->encode(batch.features, batch.lengths);
    for (const auto& t : tokens) EXPECT_EQ(t.sizes(), (std::vector<int64_t>{3, 16}));
    EXPECT_EQ(tokenizer->decode(tokens, batch.lengths).sizes(), batch.features.sizes());
}

TEST(MotionTokenizer, SavesAndLoadsWeightsAndCodebook) {
    SingleThreaded singleThreaded;
    torch::manual_seed(6);
    const auto c = tinyTokenizerConfig();
    MotionTokenizer trained(c);
    const auto batch = tinyBatch(c);
    trainSteps(trained, batch, 3);
    trained->eval();
    const auto path = momask::test::scratchDir() / "tokenizer.safetensors";
    trained->save(path);

    MotionTokenizer loaded(c);
    EXPECT_FALSE(loaded->quantizer()->initialised());
    loaded->load(path);
    loaded->eval();
    EXPECT_TRUE(loaded->quantizer()->initialised());
    EXPECT_TRUE(torch::equal(loaded->quantizer()->codebook(), trained->quantizer()->codebook()));
    const auto a = trained->encode(batch.features, batch.lengths);
    const auto b = loaded->encode(batch.features, batch.lengths);
    for (size_t i = 0; i < a.size(); ++i) EXPECT_TRUE(torch::equal(a[i], b[i]));
    EXPECT_TRUE(torch::equal(trained->decode(a, batch.lengths), loaded->decode(b, batch.lengths)));

    auto wider = c;
    wider.width = 48;
    MotionTokenizer mismatched(wider);
    try {
        mismatched->load(path);
        FAIL() << "loading weights of another width must fail";
    } catch (const momask::Error& e) {
        EXPECT_NE(std::string(e.what()).find("tokenizer.safetensors"), std::string::npos) << e.what();
    }
}

TEST(MotionTokenizer, RejectsMalformedInput) {
    SingleThreaded singleThreaded;
    const auto c = tinyTokenizerConfig();
    MotionTokenizer tokenizer(c);
    const auto ok = torch::full({1}, 32, torch::kLong);
    EXPECT_THROW(tokenizer->encode(torch::zeros({1, 32, c.featureDim + 1}), ok), momask::Error);   // dims
    EXPECT_THROW(tokenizer->encode(torch::zeros({1, 36, c.featureDim}), ok), momask::Error);       // 36 % 16
    EXPECT_THROW(tokenizer->encode(torch::zeros({1, 32, c.featureDim}), torch::full({1}, 40, torch::kLong)), momask::Error);
    EXPECT_THROW(tokenizer->encode(torch::zeros({1, 32, c.featureDim}), torch::full({1}, 2, torch::kLong)), momask::Error);
    EXPECT_THROW(tokenizer->encode(torch::zeros({2, 32, c.featureDim}), ok), momask::Error);       // lengths [B]
}
