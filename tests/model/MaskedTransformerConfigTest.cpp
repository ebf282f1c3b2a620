#include <gtest/gtest.h>

#include "engine/model/MaskedTransformer.h"
#include "engine/model/TransformerConfig.h"
#include "engine/util/Error.h"

using namespace momask::model;

namespace {

std::string errorOf(const nlohmann::json& json) {
    try {
        transformerConfigFromJson(json, "model/config.json");
    } catch (const momask::Error& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST(MaskedTransformerConfig, RoundTripsThroughJson) {
    TransformerConfig config;
    config.codebookSize = 2048;
    config.layout = {{4, 2, 1}, 64};
    config.textDim = 768;
    config.fuseMode = FuseMode::InContext;
    config.slotPositions = SlotPositions::TimeAligned;
    config.corruption.perturbProb = 0.05;
    config.corruption.scaleMaskProb = 0.5;
    config.corruption.spanMaskProb = 0.25;
    config.tokenInitStd = 1.0;
    const TransformerConfig back = transformerConfigFromJson(toJson(config));
    EXPECT_EQ(toJson(back), toJson(config));
    EXPECT_EQ(back.layout.scales, (std::vector<int>{4, 2, 1}));
    EXPECT_EQ(back.fuseMode, FuseMode::InContext);
    EXPECT_EQ(back.slotPositions, SlotPositions::TimeAligned);
    EXPECT_DOUBLE_EQ(back.corruption.perturbProb, 0.05);
    EXPECT_DOUBLE_EQ(back.corruption.scaleMaskProb, 0.5);
    EXPECT_DOUBLE_EQ(back.corruption.spanMaskProb, 0.25);
    EXPECT_DOUBLE_EQ(back.tokenInitStd, 1.0);
    EXPECT_EQ(back.maskId(), 2048);
    EXPECT_EQ(back.padId(), 2049);
}

TEST(MaskedTransformerConfig, AConfigWrittenBeforeSlotPositionsAndScaleMaskingReadsAsTheReference) {
    TransformerConfig config;
    config.slotPositions = SlotPositions::TimeAligned;
    nlohmann::json old = toJson(config);
    old.erase("slot_positions");
    old.erase("token_init_std");
    old["corruption"].erase("scale_mask_prob");
    old["corruption"].erase("span_mask_prob");
    EXPECT_EQ(transformerConfigFromJson(old).slotPositions, SlotPositions::SlotIndex);
    EXPECT_DOUBLE_EQ(transformerConfigFromJson(old).corruption.scaleMaskProb, 0.0);
    EXPECT_DOUBLE_EQ(transformerConfigFromJson(old).corruption.spanMaskProb, 0.0);
    EXPECT_DOUBLE_EQ(transformerConfigFromJson(old).tokenInitStd, 0.02);
}

TEST(MaskedTransformerConfig, NamesMissingUnknownAndInvalidFields) {
    nlohmann::json json = toJson(TransformerConfig{});
    nlohmann::json missing = json;
    missing.erase("heads");
    EXPECT_EQ(errorOf(missing), "model/config.json: field 'heads': missing");
    nlohmann::json unknown = json;
    unknown["hedas"] = 4;
    EXPECT_EQ(errorOf(unknown), "model/config.json: field 'hedas': unknown field");
    nlohmann::json nested = json;
    nested["corruption"].erase("mask_prob");
    EXPECT_EQ(errorOf(nested), "model/config.json.corruption: field 'mask_prob': missing");
    nlohmann::json badMode = json;
    badMode["fuse_mode"] = "sideways";
    EXPECT_NE(errorOf(badMode).find("field 'fuse_mode'"), std::string::npos);
    nlohmann::json badPositions = json;
    badPositions["slot_positions"] = "diagonal";
    EXPECT_EQ(errorOf(badPositions),
              "model/config.json: field 'slot_positions': expected \"slot_index\" or \"time_aligned\", got \"diagonal\"");
    nlohmann::json badHeads = json;
    badHeads["heads"] = 3;
    EXPECT_NE(errorOf(badHeads).find("field 'heads'"), std::string::npos);
    nlohmann::json badProb = json;
    badProb["corruption"]["condition_drop_prob"] = 1.5;
    EXPECT_NE(errorOf(badProb).find("field 'condition_drop_prob'"), std::string::npos);
    badProb["corruption"]["condition_drop_prob"] = 0.1;
    badProb["corruption"]["scale_mask_prob"] = -0.5;
    EXPECT_NE(errorOf(badProb).find("field 'scale_mask_prob'"), std::string::npos);
    nlohmann::json badInit = json;
    badInit["token_init_std"] = 0.0;
    EXPECT_NE(errorOf(badInit).find("field 'token_init_std': must be > 0"), std::string::npos);
    nlohmann::json badScales = json;
    badScales["scales"] = {3, 1};  // 3 does not divide 80
    EXPECT_NE(errorOf(badScales).find("field 'scales'"), std::string::npos);
    nlohmann::json wrongType = json;
    wrongType["layers"] = "four";
    EXPECT_NE(errorOf(wrongType).find("field 'layers': wrong type"), std::string::npos);
}

TEST(MaskedTransformerConfig, PaperSizedModelHasTheReferenceParameterCount) {
    // Spec §3.2 / §6: 18.26 M (cross-attention) and 13.53 M (in-context) without T5, with the
    // (unused) 2 x 384 level embedding of the released state dict; our model has no such table.
    TransformerConfig paper;
    paper.codebookSize = 2048;
    paper.textDim = 768;
    paper.tokenEmbeddingDim = 512;
    paper.modelDim = 384;
    paper.layers = 8;
    paper.heads = 8;
    paper.feedForwardDim = 1024;
    const int64_t levelEmbedding = 2 * 384;
    EXPECT_NEAR(static_cast<double>(parameterCount(*MaskedTransformer(paper)) + levelEmbedding), 18.26e6, 0.01e6);
    paper.fuseMode = FuseMode::InContext;
    EXPECT_NEAR(static_cast<double>(parameterCount(*MaskedTransformer(paper)) + levelEmbedding), 13.53e6, 0.01e6);
}

TEST(MaskedTransformerConfig, EachSlotStandsForTheCentreOfTheFineFramesItCovers) {
    const TokenLayout layout{{4, 2, 1}, 8};  // 2 + 4 + 8 slots
    const std::vector<double> expected = {1.5, 5.5, 0.5, 2.5, 4.5, 6.5, 0, 1, 2, 3, 4, 5, 6, 7};
    const std::vector<int> scales = {0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 2, 2, 2, 2};
    ASSERT_EQ(layout.totalSlots(), 14);
    for (int slot = 0; slot < layout.totalSlots(); ++slot) {
        EXPECT_DOUBLE_EQ(layout.slotTime(slot), expected[slot]) << "slot " << slot;
        EXPECT_EQ(layout.scaleOf(slot), scales[slot]) << "slot " << slot;
    }
}
