#include <gtest/gtest.h>

#include "TinyTransformer.h"
#include "engine/generate/MaskedDecoder.h"
#include "engine/model/MaskedTransformer.h"
#include "engine/model/SlotMask.h"

using namespace momask;

// A tiny transformer learns four fixed token sequences, each from its own text, and the decoder
// then writes those sequences back given only the texts and lengths.
TEST(MaskedTransformerOverfit, LearnsTokensForATextAndTheDecoderReproducesThem) {
    torch::manual_seed(31);
    model::TransformerConfig config = test::tinyTransformerConfig();
    config.modelDim = 64;
    config.feedForwardDim = 128;
    model::MaskedTransformer transformer(config);
    const model::TokenLayout& layout = config.layout;

    const torch::Tensor lengths = torch::tensor({8, 6, 8, 4}, torch::kInt64);
    const torch::Tensor valid = model::validSlotMask(layout, lengths);
    torch::Generator dataGenerator = at::detail::createCPUGenerator(32);
    const torch::Tensor tokens =
        torch::randint(0, config.codebookSize, {4, layout.totalSlots()}, dataGenerator, torch::kInt64)
            .masked_fill(valid.logical_not(), config.padId());
    const auto text = test::randomText({5, 3, 6, 4}, 6, config.textDim, 33);

    const int repeat = 8;  // the same 4 samples, differently corrupted, per batch
    const torch::Tensor batchTokens = tokens.repeat({repeat, 1});
    const torch::Tensor batchLengths = lengths.repeat({repeat});
    const torch::Tensor batchFeatures = text.features.repeat({repeat, 1, 1});
    const torch::Tensor batchPadding = text.padding.repeat({repeat, 1});

    torch::optim::AdamW optimizer(transformer->parameters(), torch::optim::AdamWOptions(3e-3).weight_decay(0.0));
    torch::Generator corruption = at::detail::createCPUGenerator(34);
    transformer->train();
    double firstLoss = 0.0;
    double lastLoss = 0.0;
    double lastAccuracy = 0.0;
    const int steps = 150;
    for (int step = 0; step < steps; ++step) {
        optimizer.zero_grad();
        const model::TrainingLoss loss =
            transformer->trainingLoss(batchTokens, batchLengths, batchFeatures, batchPadding, corruption);
        loss.loss.backward();
        optimizer.step();
        if (step < 10) firstLoss += loss.loss.item<double>() / 10;
        if (step >= steps - 10) {
            lastLoss += loss.loss.item<double>() / 10;
            lastAccuracy += loss.accuracy / 10;
        }
    }
    EXPECT_LT(lastLoss, 0.1 * firstLoss) << "first " << firstLoss << " last " << lastLoss;
    EXPECT_GT(lastAccuracy, 0.95);

    generate::DecodeOptions options;
    options.steps = 6;
    options.guidanceScale = 2.0;
    generate::MaskedDecoder decoder(transformer, options);
    generate::DecodeRequest request{text.features, text.padding, lengths, {}, {}};
    const generate::DecodeResult result = decoder.decode(request);
    ASSERT_EQ(result.status, generate::DecodeStatus::Completed);
    EXPECT_TRUE(result.tokens.equal(tokens)) << "decoded\n" << result.tokens << "\nexpected\n" << tokens;
}
