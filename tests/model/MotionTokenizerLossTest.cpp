#include <gtest/gtest.h>

#include <torch/torch.h>

#include "engine/model/TokenizerLoss.h"

using namespace momask::model;

namespace {

TokenizerConfig lossConfig() {
    TokenizerConfig c;
    c.featureDim = 10;
    c.essentialDim = 6;
    c.rootDim = 2;
    c.rootWeight = 1.5;
    c.essentialWeight = 2.0;
    c.commitWeight = 0.02;
    return c;
}

}  // namespace

TEST(MotionTokenizerLoss, WeighsRootAndEssentialDimsAndTheCommitment) {
    TokenizerLoss loss(lossConfig());
    const auto target = torch::zeros({1, 4, 10});
    auto recon = torch::zeros({1, 4, 10});
    recon.select(2, 0).fill_(0.5);   // a root dim (also essential): SmoothL1(0.5) = 0.125
    const auto terms = loss(recon, target, torch::tensor({4}, torch::kLong), torch::tensor(3.0f));
    EXPECT_NEAR(terms.all.item<float>(), 0.125 / 10, 1e-6);
    EXPECT_NEAR(terms.root.item<float>(), 0.125 / 2, 1e-6);
    EXPECT_NEAR(terms.essential.item<float>(), 0.125 / 6, 1e-6);
    EXPECT_NEAR(terms.total.item<float>(), 0.125 / 10 + 1.5 * 0.125 / 2 + 2.0 * 0.125 / 6 + 0.02 * 3.0, 1e-6);

    auto contact = torch::zeros({1, 4, 10});
    contact.select(2, 9).fill_(3.0);   // a non-essential dim, in the linear part of SmoothL1: 2.5
    const auto other = loss(contact, target, torch::tensor({4}, torch::kLong), torch::tensor(0.0f));
    EXPECT_NEAR(other.all.item<float>(), 2.5 / 10, 1e-6);
    EXPECT_NEAR(other.root.item<float>(), 0.0, 1e-7);
    EXPECT_NEAR(other.essential.item<float>(), 0.0, 1e-7);
}

TEST(MotionTokenizerLoss, IgnoresFramesPastTheLength) {
    TokenizerLoss loss(lossConfig());
    const auto target = torch::zeros({2, 6, 10});
    auto recon = torch::zeros({2, 6, 10});
    recon[0].slice(0, 4).fill_(100.0);   // past length 4
    recon[1].slice(0, 0, 2).fill_(0.5);  // valid frames of the second row
    const auto terms = loss(recon, target, torch::tensor({4, 6}, torch::kLong), torch::tensor(0.0f));
    EXPECT_NEAR(terms.all.item<float>(), 0.125 * 2 * 10 / (10.0 * 10), 1e-6);   // 10 valid frames
}
