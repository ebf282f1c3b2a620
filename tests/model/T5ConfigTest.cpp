#include "engine/model/T5Config.h"

#include <gtest/gtest.h>

#include "TestData.h"

#include "engine/util/Error.h"

namespace momask::model {
namespace {

using test::errorOf;

TEST(T5Config, JsonRoundTripUsesHfNames) {
    T5Config config = T5Config::small(777);
    config.dropoutRate = 0.05;
    const nlohmann::json json = config.toJson();
    EXPECT_EQ(json.at("d_model"), 128);
    EXPECT_EQ(json.at("vocab_size"), 777);
    EXPECT_EQ(json.at("feed_forward_proj"), "gated-gelu");
    EXPECT_EQ(T5Config::fromJson(json, "x").toJson(), json);
}

TEST(T5Config, DefaultsAreT5V11Base) {
    const T5Config base;
    EXPECT_EQ(base.dModel, 768);
    EXPECT_EQ(base.innerDim(), 768);
    EXPECT_EQ(base.numLayers, 12);
    EXPECT_EQ(base.vocabSize, 32128);
}

TEST(T5Config, StrictReadingNamesTheField) {
    nlohmann::json json = T5Config::small(100).toJson();
    json["d_modle"] = 3;
    EXPECT_EQ(errorOf([&] { T5Config::fromJson(json, "config.json: text_encoder.t5"); }),
              "config.json: text_encoder.t5: field 'd_modle': unknown field");
    json.erase("d_modle");
    json["num_heads"] = 0;
    EXPECT_EQ(errorOf([&] { T5Config::fromJson(json, "c"); }), "c: field 'num_heads': must be positive, got 0");
    json["num_heads"] = "four";
    EXPECT_EQ(errorOf([&] { T5Config::fromJson(json, "c"); }), "c: field 'num_heads': wrong type (string)");
    json.erase("num_heads");
    EXPECT_EQ(errorOf([&] { T5Config::fromJson(json, "c"); }), "c: field 'num_heads': missing");
}

TEST(T5Config, HfConfigIgnoresOtherFieldsAndFillsHfDefaults) {
    const nlohmann::json hf = {{"d_model", 64}, {"d_kv", 16},   {"d_ff", 128},       {"num_layers", 2},
                               {"num_heads", 4}, {"vocab_size", 300}, {"feed_forward_proj", "gated-gelu"},
                               {"num_decoder_layers", 5}, {"architectures", {"T5EncoderModel"}}};
    const T5Config config = T5Config::fromHfConfig(hf, "config.json");
    EXPECT_EQ(config.dModel, 64);
    EXPECT_EQ(config.relativeAttentionNumBuckets, 32);
    EXPECT_EQ(config.relativeAttentionMaxDistance, 128);
    EXPECT_DOUBLE_EQ(config.layerNormEpsilon, 1e-6);
    EXPECT_THROW(T5Config::fromHfConfig(nlohmann::json::array(), "config.json"), Error);
}

}  // namespace
}  // namespace momask::model
