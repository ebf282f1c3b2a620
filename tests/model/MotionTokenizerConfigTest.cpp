#include <gtest/gtest.h>

#include <string>

#include <torch/torch.h>

#include "engine/model/MotionTokenizer.h"
#include "engine/model/TokenizerConfig.h"
#include "engine/util/Error.h"

using namespace momask::model;

namespace {

std::string errorOf(const nlohmann::json& json) {
    try {
        TokenizerConfig::fromJson(json, "model/config.json:tokenizer");
    } catch (const momask::Error& e) {
        return e.what();
    }
    return "";
}

int64_t parameterCount(torch::nn::Module& m) {
    int64_t n = 0;
    for (const auto& p : m.parameters()) n += p.numel();
    return n;
}

}  // namespace

TEST(MotionTokenizerConfig, JsonRoundTripKeepsEveryField) {
    for (const auto& c : {TokenizerConfig::cpuDefault(21), TokenizerConfig::paper(),
                          TokenizerConfig::fullScale(TokenizerConfig::cpuDefault(21), 4)}) {
        const auto json = c.toJson();
        const auto back = TokenizerConfig::fromJson(json, "test");
        EXPECT_EQ(back.toJson(), json);
    }
    auto c = TokenizerConfig::cpuDefault(21);
    c.width = 96;
    c.scales = {8, 2, 1};
    c.commitWeight = 0.5;
    const auto back = TokenizerConfig::fromJson(c.toJson(), "test");
    EXPECT_EQ(back.width, 96);
    EXPECT_EQ(back.scales, (std::vector<int>{8, 2, 1}));
    EXPECT_DOUBLE_EQ(back.commitWeight, 0.5);
}

TEST(MotionTokenizerConfig, ErrorsNameTheSourceAndTheField) {
    auto json = TokenizerConfig::cpuDefault().toJson();
    json.erase("codebookSize");
    auto message = errorOf(json);
    EXPECT_NE(message.find("model/config.json:tokenizer"), std::string::npos) << message;
    EXPECT_NE(message.find("'codebookSize'"), std::string::npos) << message;
    EXPECT_NE(message.find("missing"), std::string::npos) << message;

    json = TokenizerConfig::cpuDefault().toJson();
    json["codebok"] = 3;
    message = errorOf(json);
    EXPECT_NE(message.find("'codebok'"), std::string::npos) << message;
    EXPECT_NE(message.find("unknown"), std::string::npos) << message;

    json = TokenizerConfig::cpuDefault().toJson();
    json["width"] = "wide";
    EXPECT_NE(errorOf(json).find("'width'"), std::string::npos);

    json = TokenizerConfig::cpuDefault().toJson();
    json["scales"] = {1, 2};
    EXPECT_NE(errorOf(json).find("'scales'"), std::string::npos);

    json = TokenizerConfig::cpuDefault().toJson();
    json["maxFrames"] = 100;   // not a multiple of 4 * 4
    EXPECT_NE(errorOf(json).find("'maxFrames'"), std::string::npos);

    json = TokenizerConfig::cpuDefault().toJson();
    json["essentialDim"] = 1000;
    EXPECT_NE(errorOf(json).find("'essentialDim'"), std::string::npos);
}

TEST(MotionTokenizerConfig, DefaultsFollowTheSkeletonAndTheLayout) {
    const auto c = TokenizerConfig::cpuDefault(21);
    EXPECT_EQ(c.featureDim, 260);
    EXPECT_EQ(c.essentialDim, 130);
    EXPECT_EQ(c.rootDim, 4);
    EXPECT_EQ(c.layout().maxLatent, 80);
    EXPECT_EQ(c.layout().scales, c.scales);
    EXPECT_EQ(c.frameMultiple(), 4 * c.scales.front());
}

TEST(MotionTokenizerConfig, PaperPresetHasThePaperParameterCount) {
    const auto c = TokenizerConfig::paper();
    EXPECT_EQ(c.layout().totalSlots(), 120);   // 40 + 80 slots for 320 frames
    MotionTokenizer paper(c);
    // Spec §6: the released VQ-VAE has 23.74 M parameters (encoder 11.74 M, decoder 12.00 M).
    EXPECT_NEAR(static_cast<double>(parameterCount(*paper)) / 1e6, 23.74, 0.01);
    EXPECT_EQ(paper->quantizer()->codebook().sizes(), (std::vector<int64_t>{2048, 512}));
}
