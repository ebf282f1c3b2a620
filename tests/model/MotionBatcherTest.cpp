#include "engine/train/MotionBatcher.h"

#include <map>
#include <set>

#include <gtest/gtest.h>

#include "TrainerTestData.h"
#include "engine/util/Error.h"

namespace momask::train {
namespace {

// Clip c has `lengths[c]` rows; every entry of row t is c * 1000 + t + 1 (so a crop tells where it came from).
FeatureClips indexedClips(const std::vector<int>& lengths, int dim = 8) {
    FeatureClips clips;
    clips.layout.joints = 0;
    for (size_t c = 0; c < lengths.size(); ++c) {
        FeatureClip clip;
        clip.id = "clip" + std::to_string(c);
        clip.captions = {"caption A of " + clip.id, "caption B of " + clip.id, "caption C of " + clip.id};
        clip.rows = (torch::arange(lengths[c], torch::kFloat32) + 1 + 1000.0 * c).unsqueeze(1).expand({lengths[c], dim}).clone();
        clips.clips.push_back(std::move(clip));
    }
    return clips;
}

BatcherOptions options(int maxFrames = 48, int unit = 8, int minFrames = 16) {
    BatcherOptions o;
    o.maxFrames = maxFrames;
    o.frameUnit = unit;
    o.minFrames = minFrames;
    o.seed = 5;
    return o;
}

TEST(MotionBatcher, CropsAreContiguousRoundedToTheUnitAndZeroPadded) {
    const FeatureClips clips = indexedClips({100, 30, 47, 10});
    const MotionBatcher batcher(clips, options());
    EXPECT_EQ(batcher.clipCount(), 3);
    EXPECT_EQ(batcher.droppedClips(), 1);   // the 10-frame clip
    for (int64_t index = 0; index < 20; ++index) {
        const MotionBatch batch = batcher.batch(index, 4);
        ASSERT_EQ(batch.features.size(0), 4);
        ASSERT_EQ(batch.features.size(2), 8);
        EXPECT_EQ(batch.features.size(1), batch.lengths.max().item<int64_t>());   // padded to the longest crop
        for (int b = 0; b < 4; ++b) {
            const int clip = batch.clips[b];
            const int64_t frames = clips.clips[clip].rows.size(0);
            const int64_t m = batch.lengths[b].item<int64_t>();
            EXPECT_EQ(m, std::min<int64_t>(frames, 48) / 8 * 8) << clip;
            const torch::Tensor rows = batch.features[b];
            const double first = rows[0][0].item<double>() - 1000.0 * clip - 1;   // start frame
            EXPECT_GE(first, 0);
            EXPECT_LE(first + m, frames);
            const torch::Tensor expected = clips.clips[clip].rows.narrow(0, static_cast<int64_t>(first), m);
            EXPECT_TRUE(torch::equal(rows.narrow(0, 0, m), expected));
            EXPECT_EQ(rows.narrow(0, m, rows.size(0) - m).abs().sum().item<double>(), 0.0);
            EXPECT_EQ(batch.captions[b].substr(batch.captions[b].size() - 5), clips.clips[clip].id);
        }
    }
}

TEST(MotionBatcher, SameSeedSameBatchesAndEveryClipOncePerEpoch) {
    const FeatureClips clips = indexedClips({64, 64, 64, 64, 64, 64});
    const MotionBatcher a(clips, options()), b(clips, options());
    BatcherOptions other = options();
    other.seed = 6;
    const MotionBatcher c(clips, other);
    bool differs = false;
    for (int64_t index = 0; index < 6; ++index) {
        const MotionBatch x = a.batch(index, 4), y = b.batch(index, 4), z = c.batch(index, 4);
        EXPECT_TRUE(torch::equal(x.features, y.features));
        EXPECT_EQ(x.captions, y.captions);
        differs = differs || !torch::equal(x.features, z.features) || x.captions != z.captions;
    }
    EXPECT_TRUE(differs);

    // Batches 0..2 of 4 = samples 0..11 = two epochs of 6 clips: each clip exactly twice.
    std::map<int, int> seen;
    std::set<std::string> captions;
    for (int64_t index = 0; index < 3; ++index) {
        const MotionBatch batch = a.batch(index, 4);
        for (int clip : batch.clips) ++seen[clip];
        captions.insert(batch.captions.begin(), batch.captions.end());
    }
    ASSERT_EQ(seen.size(), 6u);
    for (const auto& [clip, count] : seen) EXPECT_EQ(count, 2) << clip;
    EXPECT_GT(captions.size(), 6u);   // captions drawn at random per fetch, not always the first
}

TEST(MotionBatcher, FixedPaddingAndOptionErrors) {
    const FeatureClips clips = indexedClips({40, 20});
    BatcherOptions fixed = options();
    fixed.padToLongest = false;
    EXPECT_EQ(MotionBatcher(clips, fixed).batch(0, 3).features.size(1), 48);
    EXPECT_THROW(MotionBatcher(clips, options(48, 8, 4)), Error);    // minFrames < unit
    EXPECT_THROW(MotionBatcher(clips, options(48, 8, 64)), Error);   // minFrames > maxFrames
    try {
        MotionBatcher(clips, options(48, 8, 41), "val");
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("val: no clip has >= 41 frames"), std::string::npos) << e.what();
    }
}

TEST(FeatureClips, TrainStatsNormaliseBothSplits) {
    const test::TrainerData t = test::trainerData();
    EXPECT_EQ(t.data.train.clips.size(), 5u);
    EXPECT_EQ(t.data.val.clips.size(), 2u);
    EXPECT_EQ(t.data.train.layout.dim(), 260);
    EXPECT_EQ(t.data.stats.frames(), 4 * 64 + 20);
    // Normalised train rows: mean ~0 per dim.
    std::vector<torch::Tensor> rows;
    for (const FeatureClip& c : t.data.train.clips) rows.push_back(c.rows);
    const torch::Tensor all = torch::cat(rows);
    EXPECT_LT(all.mean(0).abs().max().item<double>(), 1e-3);
    // The val clips are normalised with the train stats: the same codec + stats give the same rows.
    features::FeatureRows raw = t.codec->encode(t.dataset.clips[5].motion);
    t.data.stats.normalise(raw);
    const torch::Tensor expected = torch::from_blob(raw.values.data(), {raw.frames, raw.layout.dim()}, torch::kFloat32);
    EXPECT_TRUE(torch::allclose(t.data.val.clips[0].rows, expected));
    EXPECT_EQ(t.data.val.clips[0].captions.size(), 2u);
}

TEST(MotionBatcher, JoinedBatchesKeepBothPartsPaddedToTheLongerCrop) {
    const FeatureClips shortClips = indexedClips({16, 16}), longClips = indexedClips({48, 48});
    const MotionBatch a = MotionBatcher(shortClips, options()).batch(0, 3);
    const MotionBatch b = MotionBatcher(longClips, options()).batch(0, 2);
    const MotionBatch joined = joinBatches(a, b);
    ASSERT_EQ(joined.features.sizes(), (std::vector<int64_t>{5, 48, 8}));
    EXPECT_TRUE(torch::equal(joined.features.slice(0, 0, 3).slice(1, 0, 16), a.features));
    EXPECT_EQ(joined.features.slice(0, 0, 3).slice(1, 16).abs().sum().item<float>(), 0.0f) << "zero rows past the short crops";
    EXPECT_TRUE(torch::equal(joined.features.slice(0, 3), b.features));
    EXPECT_TRUE(torch::equal(joined.lengths, torch::tensor({16, 16, 16, 48, 48}, torch::kInt64)));
    ASSERT_EQ(joined.captions.size(), 5u);
    EXPECT_EQ(joined.captions[3], b.captions[0]);
    EXPECT_EQ(joined.clips, (std::vector<int>{a.clips[0], a.clips[1], a.clips[2], b.clips[0], b.clips[1]}));
}

}  // namespace
}  // namespace momask::train
