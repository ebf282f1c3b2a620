#include "engine/model/TextEncoder.h"

#include <fstream>

#include <gtest/gtest.h>

#include "TestData.h"
#include "TextTestCorpus.h"
#include "TinyHfT5.h"
#include "engine/util/Error.h"
#include "engine/util/SafeTensors.h"

namespace momask::model {
namespace {

using test::errorOf;

TextEncoderConfig tinyScratch(int vocabSize) {
    TextEncoderConfig config = TextEncoderConfig::scratch(vocabSize);
    config.t5.dModel = 32;
    config.t5.dKv = 8;
    config.t5.numHeads = 4;
    config.t5.dFf = 64;
    config.t5.numLayers = 2;
    return config;
}

const std::vector<std::string> kTexts = {"a person walks forward slowly.", "someone jumps.",
                                         "the dancer spins to the left, then waves happily."};

class TextEncoderTest : public testing::Test {
protected:
    void SetUp() override {
        dir = test::scratchDir();
        tokenizerFile = test::trainTestTokenizer(dir, 100, "captions.model");
    }
    std::filesystem::path dir, tokenizerFile;
};

TEST_F(TextEncoderTest, ScratchEncoderGivesFeaturesAndPadding) {
    TextEncoder encoder(tinyScratch(100), SentencePiece::load(tokenizerFile));
    EXPECT_EQ(encoder->featureDim(), 32);
    const TextFeatures out = encoder->encode(kTexts);
    const TextTokens tokens = encoder->tokenizer().encode(kTexts);
    ASSERT_EQ(out.features.sizes(), (std::vector<int64_t>{3, tokens.ids.size(1), 32}));
    EXPECT_EQ(out.features.scalar_type(), torch::kFloat32);
    EXPECT_TRUE(torch::equal(out.padding, tokens.attentionMask.logical_not()));
    EXPECT_TRUE(out.features.requires_grad());   // trainable with the transformer
    for (const auto& p : encoder->parameters()) EXPECT_TRUE(p.requires_grad());
}

TEST_F(TextEncoderTest, MaxLengthPaddingAndTruncationFollowTheConfig) {
    TextEncoderConfig config = tinyScratch(100);
    config.maxLength = 6;
    config.padding = TextPadding::MaxLength;
    TextEncoder encoder(config, SentencePiece::load(tokenizerFile));
    const TextFeatures out = encoder->encode({"a woman crouches carefully to the right, then runs.", "a man"});
    EXPECT_EQ(out.features.sizes(), (std::vector<int64_t>{2, 6, 32}));
    EXPECT_FALSE(out.padding[0].any().item<bool>());
    EXPECT_TRUE(out.padding[1].any().item<bool>());
}

TEST_F(TextEncoderTest, SavedDirectoryLoadsTheSameEncoder) {
    TextEncoder saved(tinyScratch(100), SentencePiece::load(tokenizerFile));
    const std::filesystem::path modelDir = dir / "model";
    saved->save(modelDir);
    for (const char* name : {"text_encoder.json", "text_encoder.safetensors", "tokenizer.model"})
        EXPECT_TRUE(std::filesystem::is_regular_file(modelDir / name)) << name;
    EXPECT_TRUE(readSafeTensors(modelDir / "text_encoder.safetensors")
                    .tensors.count("encoder.block.1.layer.1.DenseReluDense.wo.weight"));

    TextEncoder loaded = TextEncoderImpl::load(modelDir);
    EXPECT_EQ(loaded->config().toJson(), saved->config().toJson());
    saved->eval();
    loaded->eval();
    torch::NoGradGuard noGrad;
    EXPECT_TRUE(torch::allclose(loaded->encode(kTexts).features, saved->encode(kTexts).features));
    // Saving again over itself keeps the tokenizer.
    loaded->save(modelDir);
    EXPECT_NO_THROW(TextEncoderImpl::load(modelDir));
}

TEST_F(TextEncoderTest, LearnsJointlyFromCaptions) {
    torch::manual_seed(5);
    TextEncoderConfig config = tinyScratch(100);
    config.t5.dropoutRate = 0.0;
    TextEncoder encoder(config, SentencePiece::load(tokenizerFile));
    torch::nn::Linear head(32, 1);
    std::vector<torch::Tensor> parameters = encoder->parameters();
    for (const auto& p : head->parameters()) parameters.push_back(p);
    torch::optim::Adam optimizer(parameters, torch::optim::AdamOptions(3e-3));
    const std::vector<std::string> texts = {"a person walks forward.", "a person walks backward."};
    const torch::Tensor target = torch::tensor({{1.0f}, {-1.0f}});
    double first = 0, last = 0;
    for (int step = 0; step < 40; ++step) {
        const TextFeatures out = encoder->encode(texts);
        const torch::Tensor keep = out.padding.logical_not().unsqueeze(-1).to(torch::kFloat32);
        const torch::Tensor pooled = (out.features * keep).sum(1) / keep.sum(1);
        const torch::Tensor loss = torch::mse_loss(head->forward(pooled), target);
        optimizer.zero_grad();
        loss.backward();
        optimizer.step();
        (step == 0 ? first : last) = loss.item<double>();
    }
    EXPECT_LT(last, first / 20) << first << " -> " << last;
}

TEST_F(TextEncoderTest, HfT5IsFrozenMatchesTheReferenceAndSavesSelfContained) {
    const std::filesystem::path hfDir = dir / "hf";
    const test::TinyHfT5 tiny = test::TinyHfT5::write(hfDir);
    TextEncoder encoder = TextEncoderImpl::fromHfT5(hfDir);
    EXPECT_TRUE(encoder->config().frozen);
    EXPECT_EQ(encoder->config().source.rfind("hf:", 0), 0u);
    EXPECT_EQ(encoder->featureDim(), 16);
    encoder->train();   // stays in eval mode: no dropout
    EXPECT_FALSE(encoder->is_training());
    for (const auto& p : encoder->parameters()) EXPECT_FALSE(p.requires_grad());

    const TextFeatures out = encoder->encode({kTexts[0]});
    EXPECT_FALSE(out.features.requires_grad());
    const TextTokens tokens = encoder->tokenizer().encode({kTexts[0]});
    std::vector<int64_t> ids(tokens.ids.data_ptr<int64_t>(), tokens.ids.data_ptr<int64_t>() + tokens.ids.numel());
    const std::vector<float> expected = tiny.reference(ids, std::vector<bool>(ids.size(), true));
    const torch::Tensor actual = out.features.flatten().contiguous();
    ASSERT_EQ(static_cast<size_t>(actual.numel()), expected.size());
    EXPECT_TRUE(torch::allclose(actual, torch::tensor(expected), 0, 1e-4));

    encoder->save(dir / "model");
    TextEncoder loaded = TextEncoderImpl::load(dir / "model");
    EXPECT_TRUE(loaded->config().frozen);
    EXPECT_TRUE(torch::allclose(loaded->encode({kTexts[0]}).features, out.features));
}

TEST_F(TextEncoderTest, ErrorsNameTheFileOrField) {
    const std::filesystem::path modelDir = dir / "model";
    EXPECT_EQ(errorOf([&] { TextEncoderImpl::load(modelDir); }),
              (modelDir / "text_encoder.json").string() + ": missing (the text encoder's config)");

    TextEncoder encoder(tinyScratch(100), SentencePiece::load(tokenizerFile));
    encoder->save(modelDir);
    nlohmann::json json = encoder->config().toJson();
    json["t5"]["d_ff"] = 65;   // weights no longer fit
    std::ofstream(modelDir / "text_encoder.json") << json.dump();
    EXPECT_EQ(errorOf([&] { TextEncoderImpl::load(modelDir); }),
              (modelDir / "text_encoder.safetensors").string() +
                  ": tensor 'encoder.block.0.layer.1.DenseReluDense.wi_0.weight' has shape [64, 32], expected [65, 32]");
    json["t5"]["d_ff"] = 64;
    json["pading"] = "longest";
    std::ofstream(modelDir / "text_encoder.json") << json.dump();
    EXPECT_EQ(errorOf([&] { TextEncoderImpl::load(modelDir); }),
              (modelDir / "text_encoder.json").string() + ": field 'pading': unknown field");

    const std::string message = errorOf([&] { TextEncoder(tinyScratch(20), SentencePiece::load(tokenizerFile)); });
    EXPECT_NE(message.find("pieces do not fit the text encoder's vocab_size 20"), std::string::npos) << message;
}

TEST(TextEncoderConfig, JsonRoundTrip) {
    TextEncoderConfig config = TextEncoderConfig::scratch(500);
    config.padding = TextPadding::MaxLength;
    config.maxLength = 40;
    const nlohmann::json json = config.toJson();
    EXPECT_EQ(json.at("padding"), "max_length");
    EXPECT_EQ(TextEncoderConfig::fromJson(json, "x").toJson(), json);
    nlohmann::json bad = json;
    bad["t5"].erase("d_model");
    EXPECT_EQ(errorOf([&] { TextEncoderConfig::fromJson(bad, "config.json"); }),
              "config.json: t5: field 'd_model': missing");
}

}  // namespace
}  // namespace momask::model
