// The analytic FLOP count of generation, checked against the weights of the real modules.
#include "engine/generate/GenerationFlops.h"

#include <gtest/gtest.h>

#include "GeneratorTestModel.h"
#include "engine/model/MaskedTransformer.h"
#include "engine/model/MotionTokenizer.h"
#include "engine/model/RootRefiner.h"
#include "engine/model/T5Encoder.h"

namespace momask::generate {
namespace {

// Weight elements of every Linear / Conv1d under `module` whose name passes `keep`, plus the
// attention in_proj weights (a multiply-add each per position).
template <typename Keep>
double matmulWeights(const torch::nn::Module& module, Keep keep) {
    double n = 0.0;
    for (const auto& item : module.named_parameters()) {
        const std::string& name = item.key();
        const bool weight = name.size() >= 6 && name.compare(name.size() - 6, 6, "weight") == 0;
        if (!weight || item.value().dim() < 2 || !keep(name)) continue;
        n += static_cast<double>(item.value().numel());
    }
    return n;
}

struct Configs {
    RandomModelParts parts = test::tinyModelParts();
    Configs() {
        parts.tokenizer.featureDim = 260;
        parts.transformer.layout = parts.tokenizer.layout();
        parts.transformer.codebookSize = parts.tokenizer.codebookSize;
        parts.transformer.textDim = parts.textEncoder.dModel;
        parts.refiner->featureDim = 260;
    }
    GenerationFlops flops(const GenerationShape& shape) const {
        return generationFlops(parts.textEncoder, parts.transformer, parts.tokenizer, &*parts.refiner, shape);
    }
};

TEST(GeneratorFlops, TransformerStepsAreTwiceItsSlotWeightsPerSlotPlusAttention) {
    const Configs c;
    const model::MaskedTransformer transformer(c.parts.transformer);
    const auto& t = c.parts.transformer;
    // A motion of 10 latent frames occupies its slots only, not the layout's whole maxLatent.
    const int latent = 10;
    const double S = t.layout.validTotal(latent), d = t.modelDim, L = 10;
    ASSERT_LT(S, t.layout.totalSlots());
    // Per step and row, every slot passes every weight except the embedding table, cond_emb and the
    // text keys/values of the cross-attention (computed once per generation).
    const double perSlotWeights = matmulWeights(*transformer, [](const std::string& name) {
        return name.find("token_emb") == std::string::npos && name.find("cond_emb") == std::string::npos;
    }) - t.layers * 2.0 * d * d;
    const double attention = t.layers * (4.0 * S * S * d + 4.0 * S * L * d);

    GenerationShape shape;
    shape.frames = latent * c.parts.tokenizer.downFactor();
    shape.textTokens = 10;
    shape.steps = 1;
    const double one = c.flops(shape).transformer;
    shape.steps = 3;
    const double three = c.flops(shape).transformer;
    EXPECT_NEAR((three - one) / 2.0, 2.0 * (2.0 * S * perSlotWeights + attention), 1.0);   // guided: 2 rows
    shape.guided = false;
    const double unguided = c.flops(shape).transformer;
    EXPECT_NEAR(three - unguided, 3.0 * (2.0 * S * perSlotWeights + attention), 1.0);
    shape.motions = 4;
    EXPECT_NEAR(c.flops(shape).transformer, 4.0 * unguided, 1.0);
}

TEST(GeneratorFlops, RefinerIsTwiceItsConvWeightsPerFrame) {
    const Configs c;
    const model::RootRefiner refiner(*c.parts.refiner);
    GenerationShape shape;
    shape.frames = 48;
    shape.motions = 2;
    const double weights = matmulWeights(*refiner, [](const std::string&) { return true; });
    EXPECT_NEAR(c.flops(shape).refinement, 2.0 * 2.0 * 48.0 * weights, 1.0);
}

TEST(GeneratorFlops, DecoderWeightsRunBetweenTheLatentAndTheFrameRate) {
    const Configs c;
    const model::MotionTokenizer tokenizer(c.parts.tokenizer);
    const double frames = 64;
    double weights = 0.0;
    for (const auto& item : tokenizer->named_parameters())
        if (item.key().rfind("decoder.", 0) == 0 && item.value().dim() >= 2) weights += static_cast<double>(item.value().numel());
    GenerationShape shape;
    shape.frames = 64;
    const double decoding = c.flops(shape).decoding;
    EXPECT_GT(decoding, 2.0 * weights * frames / 4.0);
    EXPECT_LT(decoding, 2.0 * weights * frames + 4.0 * 2 * frames * frames * c.parts.tokenizer.width);
}

TEST(GeneratorFlops, TextEncoderIsTwiceItsWeightsPerTokenPlusAttention) {
    const Configs c;
    model::T5Config t5 = c.parts.textEncoder;
    t5.vocabSize = 80;
    const model::T5Encoder encoder(t5);
    const double weights = matmulWeights(*encoder, [](const std::string& name) {
        return name.find("embed_tokens") == std::string::npos && name.find("relative_attention_bias") == std::string::npos;
    });
    GenerationShape shape;
    shape.prompts = 3;
    shape.textTokens = 12;
    const double expected = 3.0 * (2.0 * 12.0 * weights + t5.numLayers * 4.0 * 12.0 * 12.0 * t5.innerDim());
    EXPECT_NEAR(c.flops(shape).textEncoding, expected, 1.0);
    EXPECT_NEAR(c.flops(shape).total(), c.flops(shape).textEncoding + c.flops(shape).transformer +
                                            c.flops(shape).decoding + c.flops(shape).refinement, 1.0);
}

}  // namespace
}  // namespace momask::generate
