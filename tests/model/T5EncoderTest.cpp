#include "engine/model/T5Encoder.h"

#include <set>

#include <gtest/gtest.h>

#include "engine/model/T5Attention.h"

namespace momask::model {
namespace {

T5Config tinyT5Config() {
    T5Config config = T5Config::small(50);
    config.dModel = 32;
    config.dKv = 8;
    config.numHeads = 2;
    config.dFf = 48;
    config.numLayers = 2;
    return config;
}

TEST(T5Encoder, ParameterNamesAreHfNamesWithoutTheEncoderPrefix) {
    const T5Encoder encoder(tinyT5Config());
    std::set<std::string> names;
    for (const auto& item : encoder->named_parameters()) names.insert(item.key());
    std::set<std::string> expected = {"embed_tokens.weight", "final_layer_norm.weight",
                                      "block.0.layer.0.SelfAttention.relative_attention_bias.weight"};
    for (const std::string b : {"block.0.layer.", "block.1.layer."}) {
        for (const char* p : {"q", "k", "v", "o"}) expected.insert(b + "0.SelfAttention." + p + ".weight");
        for (const char* p : {"wi_0", "wi_1", "wo"}) expected.insert(b + "1.DenseReluDense." + p + ".weight");
        expected.insert(b + "0.layer_norm.weight");
        expected.insert(b + "1.layer_norm.weight");
    }
    EXPECT_EQ(names, expected);
    EXPECT_EQ(encoder->named_parameters()["block.0.layer.0.SelfAttention.q.weight"].sizes(), (std::vector<int64_t>{16, 32}));
    EXPECT_EQ(encoder->named_parameters()["block.0.layer.0.SelfAttention.o.weight"].sizes(), (std::vector<int64_t>{32, 16}));
    EXPECT_EQ(encoder->named_parameters()["block.0.layer.0.SelfAttention.relative_attention_bias.weight"].sizes(),
              (std::vector<int64_t>{32, 2}));
    EXPECT_TRUE(encoder->named_buffers().is_empty());
}

TEST(T5Encoder, RelativePositionBucketsMatchHuggingFace) {
    // Values of transformers' T5Attention._relative_position_bucket(bidirectional=True, 32, 128).
    const torch::Tensor relative = torch::tensor({0, 1, -1, 7, -7, 8, -8, 12, -20, 30, 100, -100, 200, -500}, torch::kInt64);
    const torch::Tensor expected = torch::tensor({0, 17, 1, 23, 7, 24, 8, 25, 10, 27, 31, 15, 31, 15}, torch::kInt64);
    EXPECT_TRUE(torch::equal(t5RelativePositionBucket(relative, 32, 128), expected))
        << t5RelativePositionBucket(relative, 32, 128);
}

TEST(T5Encoder, PaddingDoesNotChangeTheRealTokens) {
    T5Encoder encoder(tinyT5Config());
    encoder->eval();
    torch::NoGradGuard noGrad;
    const torch::Tensor ids = torch::tensor({{5, 9, 13, 1}}, torch::kInt64);
    const torch::Tensor alone = encoder->forward(ids, torch::ones({1, 4}, torch::kBool));
    ASSERT_EQ(alone.sizes(), (std::vector<int64_t>{1, 4, 32}));

    const torch::Tensor padded = torch::tensor({{5, 9, 13, 1, 0, 0, 0}, {7, 1, 0, 0, 0, 0, 0}}, torch::kInt64);
    const torch::Tensor mask = padded != 0;
    const torch::Tensor batch = encoder->forward(padded, mask);
    EXPECT_TRUE(torch::allclose(batch[0].slice(0, 0, 4), alone[0], 1e-5, 1e-5));
    const torch::Tensor second = encoder->forward(torch::tensor({{7, 1}}, torch::kInt64), torch::ones({1, 2}, torch::kBool));
    EXPECT_TRUE(torch::allclose(batch[1].slice(0, 0, 2), second[0], 1e-5, 1e-5));
    // The mask matters: attending to the pads changes the result.
    const torch::Tensor unmasked = encoder->forward(padded, torch::ones_like(mask));
    EXPECT_FALSE(torch::allclose(unmasked[0].slice(0, 0, 4), alone[0], 1e-3, 1e-3));
}

TEST(T5Encoder, PositionBiasIsRelativeAndShared) {
    T5Encoder encoder(tinyT5Config());
    T5Attention attention = encoder->block->ptr<T5BlockImpl>(0)->attention->SelfAttention;
    const torch::Tensor bias = attention->positionBias(6);
    ASSERT_EQ(bias.sizes(), (std::vector<int64_t>{1, 2, 6, 6}));
    // Same offset, same bias (a Toeplitz matrix per head).
    EXPECT_TRUE(torch::equal(bias[0][1][2][4], bias[0][1][0][2]));
    EXPECT_FALSE(encoder->block->ptr<T5BlockImpl>(1)->attention->SelfAttention->relative_attention_bias);
    // A token's output depends on order: reversing a sequence is not a permutation of outputs.
    encoder->eval();
    torch::NoGradGuard noGrad;
    const torch::Tensor forward = encoder->forward(torch::tensor({{3, 4, 5}}, torch::kInt64), torch::ones({1, 3}, torch::kBool));
    const torch::Tensor reversed = encoder->forward(torch::tensor({{5, 4, 3}}, torch::kInt64), torch::ones({1, 3}, torch::kBool));
    EXPECT_FALSE(torch::allclose(forward[0][0], reversed[0][2], 1e-4, 1e-4));
}

TEST(T5Encoder, DropoutOnlyWhileTraining) {
    T5Encoder encoder(tinyT5Config());
    const torch::Tensor ids = torch::tensor({{5, 9, 13, 1}}, torch::kInt64);
    const torch::Tensor mask = torch::ones({1, 4}, torch::kBool);
    torch::NoGradGuard noGrad;
    encoder->train();
    EXPECT_FALSE(torch::allclose(encoder->forward(ids, mask), encoder->forward(ids, mask)));
    encoder->eval();
    EXPECT_TRUE(torch::equal(encoder->forward(ids, mask), encoder->forward(ids, mask)));
}

TEST(T5Encoder, LearnsToSeparateTwoSentences) {
    torch::manual_seed(3);
    T5Config config = tinyT5Config();
    config.dropoutRate = 0.0;
    T5Encoder encoder(config);
    torch::nn::Linear head(32, 1);
    std::vector<torch::Tensor> parameters = encoder->parameters();
    for (const auto& p : head->parameters()) parameters.push_back(p);
    torch::optim::Adam optimizer(parameters, torch::optim::AdamOptions(3e-3));
    // Same bag of tokens, different order: only the relative position bias tells them apart.
    const torch::Tensor ids = torch::tensor({{4, 8, 12, 1}, {12, 8, 4, 1}}, torch::kInt64);
    const torch::Tensor mask = torch::ones({2, 4}, torch::kBool);
    const torch::Tensor target = torch::tensor({{1.0f}, {-1.0f}});
    double first = 0, last = 0;
    for (int step = 0; step < 60; ++step) {
        const torch::Tensor pooled = encoder->forward(ids, mask).mean(1);
        const torch::Tensor loss = torch::mse_loss(head->forward(pooled), target);
        optimizer.zero_grad();
        loss.backward();
        optimizer.step();
        (step == 0 ? first : last) = loss.item<double>();
    }
    EXPECT_LT(last, first / 20) << first << " -> " << last;
}

}  // namespace
}  // namespace momask::model
