#include <gtest/gtest.h>

#include "TinyTransformer.h"
#include "engine/model/MaskedTransformer.h"
#include "engine/model/SlotMask.h"
#include "engine/util/Error.h"

using namespace momask::model;
using momask::test::randomText;
using momask::test::tinyTransformerConfig;

namespace {

// Tokens [B, S] for the given latent lengths: random codes or MASK on valid slots, PAD elsewhere.
torch::Tensor randomTokens(const TransformerConfig& config, const torch::Tensor& lengths, uint64_t seed) {
    torch::Generator generator = at::detail::createCPUGenerator(seed);
    const int64_t slots = config.layout.totalSlots();
    torch::Tensor tokens =
        torch::randint(0, config.codebookSize + 1, {lengths.size(0), slots}, generator, torch::kInt64);
    return tokens.masked_fill(validSlotMask(config.layout, lengths).logical_not(), config.padId());
}

// A freshly initialised tiny model of width 128 (wide enough to measure the init's stds).
MaskedTransformer initialModel(double tokenInitStd) {
    torch::manual_seed(19);
    TransformerConfig config = tinyTransformerConfig();
    config.modelDim = 128;
    config.feedForwardDim = 256;
    config.tokenInitStd = tokenInitStd;
    return MaskedTransformer(config);
}

struct Variant {
    FuseMode fuse;
    SlotPositions positions;
};

class MaskedTransformerModes : public ::testing::TestWithParam<Variant> {
protected:
    static TransformerConfig variantConfig() {
        TransformerConfig config = tinyTransformerConfig(GetParam().fuse);
        config.slotPositions = GetParam().positions;
        return config;
    }
};

}  // namespace

TEST_P(MaskedTransformerModes, ProducesLogitsThatDependOnTheText) {
    torch::manual_seed(1);
    MaskedTransformer model(variantConfig());
    model->eval();
    const TransformerConfig& config = model->config();
    const torch::Tensor lengths = torch::tensor({8, 5}, torch::kInt64);
    const torch::Tensor tokens = randomTokens(config, lengths, 2);
    const auto text = randomText({4, 6}, 6, config.textDim, 3);
    const auto other = randomText({4, 6}, 6, config.textDim, 4);
    torch::NoGradGuard noGrad;
    const torch::Tensor logits = model->forward(tokens, text.features, text.padding);
    ASSERT_EQ(logits.sizes(), (std::vector<int64_t>{2, config.layout.totalSlots(), config.codebookSize}));
    EXPECT_TRUE(torch::isfinite(logits).all().item<bool>());
    const torch::Tensor otherLogits = model->forward(tokens, other.features, other.padding);
    EXPECT_GT((logits - otherLogits).abs().max().item<double>(), 1e-4);
}

TEST_P(MaskedTransformerModes, IgnoresPaddedTextTokens) {
    torch::manual_seed(5);
    MaskedTransformer model(variantConfig());
    model->eval();
    const TransformerConfig& config = model->config();
    const torch::Tensor tokens = randomTokens(config, torch::tensor({7, 8}, torch::kInt64), 6);
    auto text = randomText({3, 5}, 9, config.textDim, 7);
    torch::NoGradGuard noGrad;
    const torch::Tensor logits = model->forward(tokens, text.features, text.padding);
    // Different features under the padding, and fewer padded columns: the same logits.
    torch::Tensor changed = text.features.clone();
    changed.masked_fill_(text.padding.unsqueeze(-1), 3.0f);
    EXPECT_TRUE(torch::allclose(model->forward(tokens, changed, text.padding), logits, 1e-5, 1e-5));
    EXPECT_TRUE(torch::allclose(model->forward(tokens, text.features.narrow(1, 0, 5), text.padding.narrow(1, 0, 5)),
                                logits, 1e-5, 1e-5));
}

TEST_P(MaskedTransformerModes, SlotsDoNotAttendToPadSlots) {
    torch::manual_seed(8);
    MaskedTransformer model(variantConfig());
    model->eval();
    const TransformerConfig& config = model->config();
    const auto text = randomText({6}, 6, config.textDim, 9);
    // Length 4 vs 6: the extra slots of the longer one are real tokens in one input and PAD in the other.
    const torch::Tensor shortTokens = randomTokens(config, torch::tensor({4}, torch::kInt64), 10);
    torch::Tensor longTokens = randomTokens(config, torch::tensor({8}, torch::kInt64), 11);
    const torch::Tensor valid = validSlotMask(config.layout, torch::tensor({4}, torch::kInt64));
    longTokens = torch::where(valid, shortTokens, longTokens);
    torch::NoGradGuard noGrad;
    const torch::Tensor a = model->forward(shortTokens, text.features, text.padding).index({valid});
    const torch::Tensor b = model->forward(longTokens, text.features, text.padding).index({valid});
    EXPECT_GT((a - b).abs().max().item<double>(), 1e-4);  // real extra tokens do change the context
    // ...while PAD slots are invisible: changing the PAD embedding leaves every real slot unchanged.
    model->named_parameters()["token_emb.weight"][config.padId()].normal_(0.0, 5.0);
    EXPECT_TRUE(
        torch::allclose(model->forward(shortTokens, text.features, text.padding).index({valid}), a, 1e-5, 1e-5));
}

TEST_P(MaskedTransformerModes, ShortBatchesSkipUnoccupiedSlotsWithoutChangingLogits) {
    torch::manual_seed(23);
    MaskedTransformer model(variantConfig());
    model->eval();
    const TransformerConfig& config = model->config();
    const auto text = randomText({4, 6}, 6, config.textDim, 24);
    const torch::Tensor lengths = torch::tensor({3, 8}, torch::kInt64);
    const torch::Tensor tokens = randomTokens(config, lengths, 25);
    const torch::Tensor shortValid = validSlotMask(config.layout, lengths.narrow(0, 0, 1));
    torch::NoGradGuard noGrad;
    // Alone, the short sample occupies 1 + 3 of 12 slots; batched with a full-length one, all 12.
    const torch::Tensor alone =
        model->forward(tokens.narrow(0, 0, 1), text.features.narrow(0, 0, 1), text.padding.narrow(0, 0, 1));
    const torch::Tensor batched = model->forward(tokens, text.features, text.padding).narrow(0, 0, 1);
    EXPECT_TRUE(torch::allclose(alone.index({shortValid}), batched.index({shortValid}), 1e-5, 1e-5));
}

INSTANTIATE_TEST_SUITE_P(FuseModesAndSlotPositions, MaskedTransformerModes,
                         ::testing::Values(Variant{FuseMode::CrossAttention, SlotPositions::SlotIndex},
                                           Variant{FuseMode::InContext, SlotPositions::SlotIndex},
                                           Variant{FuseMode::CrossAttention, SlotPositions::TimeAligned}),
                         [](const auto& v) {
                             return std::string(fuseModeName(v.param.fuse)) + "_" + slotPositionsName(v.param.positions);
                         });

TEST(MaskedTransformer, TimeAlignedSlotsAreEncodedAtTheTimeTheyStandFor) {
    TransformerConfig config = tinyTransformerConfig();  // scales {2, 1} over 8 latent slots: 4 + 8 slots
    config.slotPositions = SlotPositions::TimeAligned;
    MaskedTransformer model(config);
    const auto buffers = model->named_buffers();
    // Coarse slot k covers fine frames 2k, 2k + 1: its time is 2k + 0.5; fine slot k is at k.
    const torch::Tensor times = torch::tensor({0.5f, 2.5f, 4.5f, 6.5f, 0.f, 1.f, 2.f, 3.f, 4.f, 5.f, 6.f, 7.f});
    EXPECT_TRUE(torch::allclose(buffers["slot_time_encoding"], sinusoidalRows(times, config.modelDim)));
    // Integer times give the rows of the index table: fine slot k is encoded like text token k.
    EXPECT_TRUE(torch::allclose(buffers["slot_time_encoding"].narrow(0, 4, 8), buffers["position_encoding"].narrow(0, 0, 8)));
    EXPECT_TRUE(torch::equal(buffers["slot_scale"], torch::tensor({0, 0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1}, torch::kInt64)));
    EXPECT_EQ(model->named_parameters()["scale_emb.weight"].sizes(), (std::vector<int64_t>{2, config.modelDim}));
    // The reference layout has none of them, so model files written before them load unchanged.
    MaskedTransformer reference(tinyTransformerConfig());
    EXPECT_FALSE(reference->named_parameters().contains("scale_emb.weight"));
    EXPECT_FALSE(reference->named_buffers().contains("slot_time_encoding"));
}

TEST(MaskedTransformer, CachedTextKeysValuesGiveTheSameLogitsAsRecomputing) {
    torch::manual_seed(12);
    MaskedTransformer model(tinyTransformerConfig());
    model->eval();
    const TransformerConfig& config = model->config();
    const torch::Tensor lengths = torch::tensor({8, 3, 6}, torch::kInt64);
    const auto text = randomText({6, 2, 4}, 6, config.textDim, 13);
    torch::InferenceMode inference;
    const TextContext cached = model->encodeText(text.features, text.padding);
    ASSERT_EQ(cached.layerKeysValues.size(), static_cast<size_t>(config.layers));
    for (uint64_t step = 0; step < 3; ++step) {  // several decoding steps reuse one context
        const torch::Tensor tokens = randomTokens(config, lengths, 20 + step);
        const torch::Tensor reused = model->logits(tokens, cached);
        const torch::Tensor recomputed = model->forward(tokens, text.features, text.padding);
        EXPECT_TRUE(torch::allclose(reused, recomputed, 1e-6, 1e-6)) << "step " << step;
    }
}

TEST(MaskedTransformer, GuidanceIsUPlusScaleTimesCMinusU) {
    torch::manual_seed(14);
    MaskedTransformer model(tinyTransformerConfig());
    model->eval();
    const TransformerConfig& config = model->config();
    const torch::Tensor tokens = randomTokens(config, torch::tensor({8, 4}, torch::kInt64), 15);
    const auto text = randomText({5, 3}, 6, config.textDim, 16);
    torch::InferenceMode inference;
    const TextContext guided = model->encodeGuidedText(text.features, text.padding);
    const torch::Tensor c = model->forward(tokens, text.features, text.padding);
    const torch::Tensor u = model->forward(tokens, torch::zeros_like(text.features), text.padding);
    EXPECT_GT((c - u).abs().max().item<double>(), 1e-4);
    EXPECT_TRUE(torch::allclose(model->guidedLogits(tokens, guided, 1.0), c, 1e-6, 1e-6));
    EXPECT_TRUE(torch::allclose(model->guidedLogits(tokens, guided, 4.0), u + 4.0 * (c - u), 1e-5, 1e-5));
    EXPECT_TRUE(torch::allclose(model->guidedLogits(tokens, guided, 0.0), u, 1e-6, 1e-6));
}

TEST(MaskedTransformer, RejectsInputsThatDoNotMatchTheConfig) {
    MaskedTransformer model(tinyTransformerConfig());
    const TransformerConfig& config = model->config();
    const auto text = randomText({3}, 4, config.textDim, 17);
    const torch::Tensor tokens = randomTokens(config, torch::tensor({8}, torch::kInt64), 18);
    torch::NoGradGuard noGrad;
    EXPECT_THROW(model->forward(tokens.narrow(1, 0, 5), text.features, text.padding), momask::Error);
    EXPECT_THROW(model->forward(tokens + 100, text.features, text.padding), momask::Error);
    EXPECT_THROW(model->forward(tokens, text.features.narrow(2, 0, 3), text.padding), momask::Error);
    EXPECT_THROW(model->forward(tokens, text.features, torch::ones_like(text.padding)), momask::Error);
}

TEST(MaskedTransformer, InitialisesLikeTheReference) {
    const MaskedTransformer model = initialModel(0.02);
    const auto params = model->named_parameters();
    EXPECT_NEAR(params["head_out.weight"].std().item<double>(), 0.02, 0.002);
    EXPECT_NEAR(params["token_emb.weight"].std().item<double>(), 0.02, 0.002);
    EXPECT_NEAR(params["layers.0.self_attn.out_proj.weight"].std().item<double>(), 0.02, 0.002);
    EXPECT_EQ(params["layers.0.linear1.bias"].abs().max().item<double>(), 0.0);
    EXPECT_EQ(params["head_norm.weight"].min().item<double>(), 1.0);
    // in_proj keeps PyTorch's Xavier-uniform: std = sqrt(2 / (d + 3d)).
    EXPECT_NEAR(params["layers.0.multihead_attn.in_proj_weight"].std().item<double>(), std::sqrt(2.0 / (4.0 * 128)),
                0.003);
    EXPECT_EQ(model->named_buffers()["position_encoding"].sizes(), (std::vector<int64_t>{32, 128}));
}

TEST(MaskedTransformer, TokenInitStdSetsOnlyTheTokenEmbedding) {
    const auto params = initialModel(1.0)->named_parameters();
    EXPECT_NEAR(params["token_emb.weight"].std().item<double>(), 1.0, 0.05);
    EXPECT_NEAR(params["token_proj.weight"].std().item<double>(), 0.02, 0.002);
    EXPECT_NEAR(params["head_out.weight"].std().item<double>(), 0.02, 0.002);
}

TEST(MaskedTransformer, TheRowsOfTwoRanksAverageToTheWholeBatchsLossAndGradients) {
    torch::manual_seed(31);
    MaskedTransformer model(tinyTransformerConfig());  // dropout 0: nothing draws from the global generator
    const TransformerConfig& config = model->config();
    const torch::Tensor lengths = torch::tensor({8, 3, 6, 8}, torch::kInt64);
    torch::Tensor tokens = torch::randint(0, config.codebookSize, {4, config.layout.totalSlots()}, torch::kInt64);
    const auto text = randomText({4, 6, 2, 5}, 6, config.textDim, 32);
    const auto lossAndGradients = [&](BatchRows rows) {
        model->zero_grad();
        torch::Generator generator = at::detail::createCPUGenerator(33);
        const int64_t first = rows.count < 0 ? 0 : rows.first, count = rows.count < 0 ? 4 : rows.count;
        const TrainingLoss loss = model->trainingLoss(tokens, lengths, text.features.narrow(0, first, count),
                                                      text.padding.narrow(0, first, count), generator, rows);
        loss.loss.backward();
        std::vector<torch::Tensor> grads;
        for (const auto& p : model->parameters()) grads.push_back(p.grad().defined() ? p.grad().clone() : torch::zeros_like(p));
        return std::make_pair(loss, grads);
    };
    const auto [whole, wholeGrads] = lossAndGradients({});
    const auto [rank0, grads0] = lossAndGradients({0, 2});
    const auto [rank1, grads1] = lossAndGradients({2, 2});
    ASSERT_GT(rank0.maskedSlots, 0);
    ASSERT_GT(rank1.maskedSlots, 0);
    EXPECT_EQ(rank0.maskedSlots + rank1.maskedSlots, whole.maskedSlots);
    EXPECT_NEAR((rank0.loss.item<double>() + rank1.loss.item<double>()) / 2.0, whole.loss.item<double>(), 1e-5);
    for (size_t i = 0; i < wholeGrads.size(); ++i) {
        EXPECT_TRUE(torch::allclose((grads0[i] + grads1[i]) / 2.0, wholeGrads[i], 1e-5, 1e-6)) << "parameter " << i;
    }
    torch::Generator generator = at::detail::createCPUGenerator(33);
    EXPECT_THROW(model->trainingLoss(tokens, lengths, text.features, text.padding, generator, {3, 2}), momask::Error);
}
