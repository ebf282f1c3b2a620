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

namespace {

// The text says nothing here: every sample alternates two codes of its own (a b a b ... in each
// scale), so a masked slot is told only by the codes of the visible ones. Trained for `steps` on
// random pairs, the accuracy on held-out pairs with one slot masked and all others given.
double contextAccuracy(double tokenInitStd, int steps) {
    torch::manual_seed(41);
    model::TransformerConfig config = test::tinyTransformerConfig();
    config.modelDim = 64;
    config.feedForwardDim = 128;
    config.tokenInitStd = tokenInitStd;
    model::MaskedTransformer transformer(config);
    const model::TokenLayout& layout = config.layout;
    const int64_t slots = layout.totalSlots();
    std::vector<int64_t> parity;
    for (int slot = 0; slot < slots; ++slot) parity.push_back((slot - layout.firstSlot(layout.scaleOf(slot))) % 2);
    const torch::Tensor odd = torch::tensor(parity).eq(1).unsqueeze(0);
    const auto alternating = [&](int64_t batch, torch::Generator& generator) {
        const torch::Tensor a = torch::randint(0, config.codebookSize, {batch, 1}, generator, torch::kInt64);
        const torch::Tensor b = (a + torch::randint(1, config.codebookSize, {batch, 1}, generator, torch::kInt64)) %
                                config.codebookSize;
        return torch::where(odd, b, a);  // [batch, slots]
    };
    const int64_t batch = 64;
    const torch::Tensor lengths = torch::full({batch}, layout.maxLatent, torch::kInt64);
    const auto text = test::randomText(std::vector<int64_t>(batch, 4), 4, config.textDim, 42);
    const torch::Tensor sameText = text.features.narrow(0, 0, 1).expand_as(text.features).contiguous();

    torch::optim::AdamW optimizer(transformer->parameters(), torch::optim::AdamWOptions(3e-3).weight_decay(0.0));
    torch::Generator data = at::detail::createCPUGenerator(43);
    torch::Generator corruption = at::detail::createCPUGenerator(44);
    transformer->train();
    for (int step = 0; step < steps; ++step) {
        optimizer.zero_grad();
        transformer->trainingLoss(alternating(batch, data), lengths, sameText, text.padding, corruption).loss.backward();
        optimizer.step();
    }

    transformer->eval();
    torch::NoGradGuard noGrad;
    torch::Generator heldOut = at::detail::createCPUGenerator(45);
    const torch::Tensor tokens = alternating(batch, heldOut);
    const torch::Tensor masked = torch::randint(0, slots, {batch}, heldOut, torch::kInt64);
    const torch::Tensor rows = torch::arange(batch);
    const torch::Tensor inputs = tokens.index_put({rows, masked}, torch::tensor(int64_t{config.maskId()}));
    const torch::Tensor predicted = transformer->forward(inputs, sameText, text.padding).argmax(-1);
    return predicted.index({rows, masked}).eq(tokens.index({rows, masked})).to(torch::kFloat64).mean().item<double>();
}

}  // namespace

// With the reference init (every weight N(0, 0.02)) a code enters the backbone at ~1 % of the
// position encoding's size, and 300 steps leave the model close to blind to the visible codes; with
// the token embedding at N(0, 1) (token_init_std) it reads them.
TEST(MaskedTransformerOverfit, ReadsTheVisibleCodesWhenTheTokenEmbeddingStartsAtUnitScale) {
    const double unit = contextAccuracy(1.0, 300);
    const double reference = contextAccuracy(0.02, 300);
    EXPECT_GT(unit, 0.4) << "a random guess: 1/16";
    EXPECT_LT(reference, 0.2) << "token_init_std 1: " << unit;
}
