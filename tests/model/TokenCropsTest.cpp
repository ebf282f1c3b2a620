#include "engine/train/TokenCrops.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "TrainerTestData.h"
#include "engine/data/CaptionText.h"
#include "engine/data/IrrelevantDetail.h"
#include "engine/util/Error.h"

namespace momask::train {
namespace {

// The trainer dataset's train clips (96 frames) as if their captions had been drafted from labels:
// three walks and a wave, plus the 20-frame clip, which is too short for any crop.
struct CropsFixture {
    test::TrainerData t = test::trainerData(96);
    model::MotionTokenizer tokenizer{test::tinyTrainerTokenizer()};
    FeatureClips labelled;

    CropsFixture() {
        tokenizer->eval();
        labelled = t.data.train;
        for (FeatureClip& c : labelled.clips) {
            c.labels = data::ClipLabels{c.id == "wave" ? "wave-right-hand" : "walk", ""};
            c.humanCaptions = false;
        }
    }
    TokenCropOptions options(int crops) const {
        TokenCropOptions o;
        o.cropsPerClip = crops;
        o.minFrames = 40;   // rounded up to the 16-frame unit: 48
        o.expressiveCaptions = 1;
        o.coreCaptions = 1;
        o.detailShare = 0.0;
        return o;
    }
};

TEST(TokenCrops, DraftsLongAndShortCaptionsPerCropAndEncodesItsTokensOnce) {
    CropsFixture f;
    const TokenCrops crops(f.labelled, f.t.data.stats, *f.t.codec, f.tokenizer, f.options(3));
    EXPECT_EQ(crops.size(), 4 * 3);
    EXPECT_EQ(crops.droppedClips(), 1);

    const std::vector<std::string> captions = crops.captions();
    ASSERT_EQ(captions.size(), 4u * 3u * 2u);
    for (size_t i = 0; i < captions.size(); i += 2) {   // per crop: the long caption, then the short one
        EXPECT_GE(data::wordCount(captions[i]), 30) << captions[i];
        // A crop with many events says them all in both; the short one never adds words.
        EXPECT_LE(data::wordCount(captions[i + 1]), data::wordCount(captions[i])) << captions[i] << "\n" << captions[i + 1];
    }

    const model::TokenLayout layout = f.tokenizer->config().layout();
    const TokenBatch batch = crops.batch(0, 24);
    ASSERT_EQ(batch.tokens.sizes(), (std::vector<int64_t>{24, layout.totalSlots()}));
    std::set<int64_t> lengths;
    for (int b = 0; b < 24; ++b) {
        const int64_t n = batch.latentLengths[b].item<int64_t>();
        lengths.insert(n);
        const torch::Tensor row = batch.tokens[b];
        EXPECT_EQ(row.ge(0).sum().item<int64_t>(), layout.validTotal(static_cast<int>(n)));
        EXPECT_TRUE(row.lt(f.tokenizer->config().codebookSize).all().item<bool>());
    }
    EXPECT_EQ(lengths, (std::set<int64_t>{12, 16}));   // 48- and 64-frame crops

    // A batch depends on its index only.
    const TokenBatch again = crops.batch(0, 24);
    EXPECT_TRUE(torch::equal(batch.tokens, again.tokens));
    EXPECT_EQ(batch.captions, again.captions);
    EXPECT_NE(crops.batch(1, 24).captions, batch.captions);
}

TEST(TokenCrops, ClipsWithHumanCaptionsKeepTheirOwnCaptionsAndLength) {
    CropsFixture f;
    const TokenCrops crops(f.t.data.train, f.t.data.stats, *f.t.codec, f.tokenizer, f.options(3));
    EXPECT_EQ(crops.size(), 4);
    std::vector<std::string> own;
    for (const FeatureClip& c : f.t.data.train.clips)
        if (c.rows.size(0) >= 48) own.insert(own.end(), c.captions.begin(), c.captions.end());
    EXPECT_EQ(crops.captions(), own);
    const TokenBatch batch = crops.batch(0, 8);
    EXPECT_TRUE(torch::equal(batch.latentLengths, torch::full({8}, 16, torch::kInt64)));
}

TEST(TokenCrops, DrawsAreBalancedByContent) {
    CropsFixture f;
    TokenCropOptions o = f.options(2);
    const TokenCrops balanced(f.labelled, f.t.data.stats, *f.t.codec, f.tokenizer, o);
    // Six walk crops and two wave crops, weights 6^-0.5 and 2^-0.5.
    const double walk = 6 / std::sqrt(6.0), wave = 2 / std::sqrt(2.0);
    EXPECT_NEAR(balanced.contentShares().at("walk"), walk / (walk + wave), 1e-9);
    o.balancePower = 0.0;
    const TokenCrops uniform(f.labelled, f.t.data.stats, *f.t.codec, f.tokenizer, o);
    EXPECT_NEAR(uniform.contentShares().at("wave-right-hand"), 0.25, 1e-9);
}

// Share of the rows of batches [0, count) that are 64-frame crops (latent length 16).
double longShare(const TokenCrops& crops, int64_t count) {
    int64_t longRows = 0;
    for (int64_t i = 0; i < count; ++i) longRows += crops.batch(i, 8).latentLengths.eq(16).sum().item<int64_t>();
    return static_cast<double>(longRows) / static_cast<double>(8 * count);
}

TEST(TokenCrops, LengthBucketsGroupCropsOfSimilarLengthWithoutChangingTheDraws) {
    CropsFixture f;
    TokenCropOptions o = f.options(3);
    const TokenCrops plain(f.labelled, f.t.data.stats, *f.t.codec, f.tokenizer, o);
    o.lengthBuckets = 2;
    const TokenCrops bucketed(f.labelled, f.t.data.stats, *f.t.codec, f.tokenizer, o);
    for (int64_t g = 0; g < 20; ++g) {
        const torch::Tensor a = bucketed.batch(2 * g, 8).latentLengths, b = bucketed.batch(2 * g + 1, 8).latentLengths;
        EXPECT_TRUE(a.max().item<int64_t>() <= b.min().item<int64_t>() || b.max().item<int64_t>() <= a.min().item<int64_t>())
            << "group " << g;   // unsorted, two thirds of the crops are 64 frames and nearly every batch mixes both
    }
    EXPECT_NEAR(longShare(bucketed, 200), longShare(plain, 200), 0.05);
    EXPECT_TRUE(torch::equal(bucketed.batch(7, 8).tokens, bucketed.batch(7, 8).tokens));
}

TEST(TokenCrops, IrrelevantDetailGoesIntoDraftedCaptionsOnly) {
    CropsFixture f;
    TokenCropOptions o = f.options(1);
    o.detailShare = 1.0;
    const TokenCrops crops(f.labelled, f.t.data.stats, *f.t.codec, f.tokenizer, o);
    const std::vector<std::string> plain = crops.captions();
    for (const std::string& c : crops.batch(0, 8).captions)
        EXPECT_EQ(std::find(plain.begin(), plain.end(), c), plain.end()) << c;
    const TokenCrops human(f.t.data.train, f.t.data.stats, *f.t.codec, f.tokenizer, o);
    const std::vector<std::string> own = human.captions();
    for (const std::string& c : human.batch(0, 8).captions) EXPECT_NE(std::find(own.begin(), own.end(), c), own.end()) << c;
}

TEST(TokenCrops, NothingLongEnoughIsAnError) {
    CropsFixture f;
    FeatureClips shortOnly = f.labelled;
    shortOnly.clips.erase(std::remove_if(shortOnly.clips.begin(), shortOnly.clips.end(),
                                         [](const FeatureClip& c) { return c.rows.size(0) >= 48; }),
                          shortOnly.clips.end());
    ASSERT_EQ(shortOnly.clips.size(), 1u);
    try {
        TokenCrops(shortOnly, f.t.data.stats, *f.t.codec, f.tokenizer, f.options(1), "val");
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("val: no clip has >= 48 frames (1 clips)"), std::string::npos) << e.what();
    }
}

TEST(IrrelevantDetail, IsOneSentenceInsertedAtASentenceBoundary) {
    std::set<std::string> seen;
    for (uint64_t seed = 0; seed < 200; ++seed) {
        const std::string d = data::irrelevantDetail(seed);
        ASSERT_FALSE(d.empty());
        EXPECT_EQ(d.back(), '.') << d;
        EXPECT_EQ(d.find(". "), std::string::npos) << d;
        seen.insert(d);
        const std::string with = data::withDetail("A person walks. Then it stops.", d, seed);
        EXPECT_TRUE(with == d + " A person walks. Then it stops." || with == "A person walks. " + d + " Then it stops." ||
                    with == "A person walks. Then it stops. " + d)
            << with;
    }
    EXPECT_GT(seen.size(), 120u);
    EXPECT_EQ(data::withDetail("someone waves", "It rains.", 1), "someone waves. It rains.");
}

}  // namespace
}  // namespace momask::train
