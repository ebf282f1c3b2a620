// Random models of any size from a JSON file (`momask bench generate --config`).
#include "engine/generate/RandomModel.h"

#include <gtest/gtest.h>

#include "TestData.h"
#include "engine/model/JsonFields.h"
#include "engine/model/MaskedTransformer.h"
#include "engine/model/ModelDirectory.h"

namespace momask::generate {
namespace {

TEST(RandomModelParts, TheReleasePresetHasTheReleasedSnapMoGenSizes) {
    const std::filesystem::path preset = test::assetsDir() / "configs" / "snapmogen-release.json";
    const RandomModelParts parts = RandomModelParts::fromJson(model::readJsonFile(preset), preset.string(), 21);
    EXPECT_EQ(parts.tokenizer.width, 512);
    EXPECT_EQ(parts.tokenizer.codeDim, 512);
    EXPECT_EQ(parts.tokenizer.codebookSize, 2048);
    EXPECT_EQ(parts.tokenizer.scales, (std::vector<int>{2, 1}));
    EXPECT_EQ(parts.transformer.layers, 8);
    EXPECT_EQ(parts.transformer.modelDim, 384);
    EXPECT_EQ(parts.transformer.heads, 8);
    EXPECT_EQ(parts.transformer.feedForwardDim, 1024);
    EXPECT_EQ(parts.textEncoder.dModel, 768);
    EXPECT_FALSE(parts.refiner.has_value());

    // The transformer's sizes once writeRandomModel has tied them to the tokenizer and text width:
    // the released model's 18.3 M parameters.
    model::TransformerConfig transformer = parts.transformer;
    transformer.layout = parts.tokenizer.layout();
    transformer.codebookSize = parts.tokenizer.codebookSize;
    transformer.textDim = parts.textEncoder.dModel;
    EXPECT_NEAR(static_cast<double>(model::parameterCount(*model::MaskedTransformer(transformer))) / 1e6, 18.3, 0.05);
}

TEST(RandomModelParts, SectionsNotGivenKeepTheDefaultsAndMistakesNameTheSection) {
    const RandomModelParts defaults = RandomModelParts::defaults(21);
    const RandomModelParts same = RandomModelParts::fromJson({{"refiner", nullptr}, {"// note", "ignored"}}, "f.json", 21);
    EXPECT_EQ(same.transformer.layers, defaults.transformer.layers);
    EXPECT_EQ(same.tokenizer.width, defaults.tokenizer.width);
    EXPECT_FALSE(same.refiner.has_value());

    EXPECT_EQ(test::errorOf([] { RandomModelParts::fromJson({{"transfomer", nlohmann::json::object()}}, "f.json", 21); }),
              "f.json: transfomer: unknown section (expected tokenizer, transformer, text_encoder, refiner, text_vocabulary)");
    EXPECT_NE(test::errorOf([] { RandomModelParts::fromJson({{"transformer", {{"layers", 8}}}}, "f.json", 21); }).find("f.json: transformer"),
              std::string::npos);
    EXPECT_NE(test::errorOf([] { RandomModelParts::fromJson({{"text_vocabulary", 5}}, "f.json", 21); }).find("20..32000"),
              std::string::npos);
    EXPECT_NE(test::errorOf([] { RandomModelParts::fromJson(nlohmann::json::array(), "f.json", 21); }).find("f.json: expected an object"),
              std::string::npos);
}

}  // namespace
}  // namespace momask::generate
