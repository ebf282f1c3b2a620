#include <gtest/gtest.h>

#include <torch/torch.h>

#include "engine/model/ConvBlocks.h"

using namespace momask::model;
namespace F = torch::nn::functional;

namespace {

torch::Tensor namedParameter(torch::nn::Module& m, const std::string& name) {
    for (const auto& p : m.named_parameters())
        if (p.key() == name) return p.value();
    ADD_FAILURE() << "no parameter " << name;
    return {};
}

}  // namespace

TEST(ConvBlocks, ResBlockIsTheResidualOfTwoConvolutions) {
    torch::manual_seed(1);
    ResBlock block(8, 3, 0.2);
    block->eval();   // no dropout
    const auto x = torch::randn({2, 8, 20});
    const auto w1 = namedParameter(*block, "conv1.weight"), b1 = namedParameter(*block, "conv1.bias");
    const auto w2 = namedParameter(*block, "conv2.weight"), b2 = namedParameter(*block, "conv2.bias");
    EXPECT_EQ(w2.sizes(), (std::vector<int64_t>{8, 8, 1}));
    const auto h = torch::relu(F::conv1d(torch::relu(x), w1, F::Conv1dFuncOptions().bias(b1).padding(3).dilation(3)));
    const auto expected = x + F::conv1d(h, w2, F::Conv1dFuncOptions().bias(b2));
    EXPECT_TRUE(torch::allclose(block->forward(x), expected, 1e-5, 1e-5));
}

TEST(ConvBlocks, Resnet1DChainsOneBlockPerDilation) {
    Resnet1D net(4, std::vector<int>{9, 3, 1}, 0.0);
    int blocks = 0;
    for (const auto& p : net->named_parameters())
        if (p.key().find("conv1.weight") != std::string::npos) ++blocks;
    EXPECT_EQ(blocks, 3);
    EXPECT_EQ(net->forward(torch::randn({1, 4, 12})).sizes(), (std::vector<int64_t>{1, 4, 12}));
}

TEST(ConvBlocks, AttnBlockIgnoresPaddedSteps) {
    torch::manual_seed(2);
    AttnBlock block(8, 2, 0.1);
    block->eval();
    auto x = torch::randn({2, 8, 10});
    const auto lengths = torch::tensor({10, 6}, torch::kLong);
    const auto y = block->forward(x, lengths);
    auto changed = x.clone();
    changed[1].slice(1, 6).normal_();   // new content past the length of row 1
    const auto z = block->forward(changed, lengths);
    EXPECT_TRUE(torch::allclose(y[1].slice(1, 0, 6), z[1].slice(1, 0, 6), 1e-5, 1e-6));
    EXPECT_TRUE(torch::allclose(y[0], z[0]));
    changed[1].slice(1, 0, 6).normal_();   // valid content does matter
    EXPECT_FALSE(torch::allclose(y[1].slice(1, 0, 6), block->forward(changed, lengths)[1].slice(1, 0, 6)));
}

TEST(ConvBlocks, PaddingMaskMarksStepsPastTheLength) {
    const auto mask = paddingMask(torch::tensor({3, 0, 5}, torch::kLong), 5);
    const auto expected = torch::tensor({{0, 0, 0, 1, 1}, {1, 1, 1, 1, 1}, {0, 0, 0, 0, 0}}).to(torch::kBool);
    EXPECT_TRUE(torch::equal(mask, expected));
}

TEST(ConvBlocks, XavierInitZeroesBiasesAndScalesWeights) {
    torch::manual_seed(3);
    torch::nn::Sequential net(torch::nn::Conv1d(torch::nn::Conv1dOptions(64, 64, 3)), torch::nn::Linear(64, 64));
    initXavierNormal(*net);
    for (const auto& p : net->named_parameters()) {
        if (p.key().find("bias") != std::string::npos) {
            EXPECT_EQ(p.value().abs().max().item<float>(), 0.0f) << p.key();
        } else {
            const double fanIn = p.value().numel() / p.value().size(0), fanOut = p.value().numel() / p.value().size(1);
            EXPECT_NEAR(p.value().std().item<double>(), std::sqrt(2.0 / (fanIn + fanOut)), 0.01) << p.key();
        }
    }
}
