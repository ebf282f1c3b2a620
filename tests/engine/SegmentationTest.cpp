#include <algorithm>
#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "DatasetTestFixtures.h"
#include "engine/data/Segmentation.h"
#include "engine/util/Error.h"

namespace momask::data {
namespace {

constexpr float kFps = 30.0f;
constexpr int kMin = 120, kMax = 360;   // 4 s and 12 s at 30 fps

// A speed profile (cm/s) with troughs at `troughFrames`, trough i at depth `depth[i]`: a smooth
// valley of half-width 20 frames around each trough on a plateau of 100.
std::vector<float> profile(int frames, const std::vector<int>& troughFrames, const std::vector<float>& depth) {
    std::vector<float> speed(frames, 100.0f);
    for (size_t i = 0; i < troughFrames.size(); ++i)
        for (int t = std::max(0, troughFrames[i] - 20); t < std::min(frames, troughFrames[i] + 21); ++t) {
            const float x = static_cast<float>(t - troughFrames[i]) / 20.0f;
            speed[t] = std::min(speed[t], depth[i] + (100.0f - depth[i]) * x * x);
        }
    return speed;
}

void expectSegmentsWithinBounds(const std::vector<int>& cuts, int frames) {
    int start = 0;
    for (int cut : cuts) {
        EXPECT_GE(cut - start, kMin) << "segment [" << start << ", " << cut << ")";
        EXPECT_LE(cut - start, kMax) << "segment [" << start << ", " << cut << ")";
        start = cut;
    }
    EXPECT_GE(frames - start, kMin) << "last segment";
    EXPECT_LE(frames - start, kMax) << "last segment";
}

TEST(Segmentation, FindsTroughsAndNormalisesSlowestToOne) {
    const std::vector<float> speed = profile(600, {100, 250, 400}, {10.0f, 50.0f, 30.0f});
    const std::vector<Trough> troughs = findTroughs(speed);
    ASSERT_EQ(troughs.size(), 3u);
    EXPECT_EQ(troughs[0].frame, 100);
    EXPECT_EQ(troughs[1].frame, 250);
    EXPECT_EQ(troughs[2].frame, 400);
    EXPECT_FLOAT_EQ(troughs[0].rho, 1.0f);   // slowest: most likely cut
    EXPECT_FLOAT_EQ(troughs[1].rho, 0.0f);   // fastest
    EXPECT_FLOAT_EQ(troughs[2].rho, 0.5f);
}

TEST(Segmentation, FlatBottomedTroughCountsOnceAtItsMiddle) {
    const std::vector<float> speed{5, 4, 2, 2, 2, 2, 3, 3, 1, 1, 1, 4};
    const std::vector<Trough> troughs = findTroughs(speed);
    ASSERT_EQ(troughs.size(), 2u);
    EXPECT_EQ(troughs[0].frame, 3);
    EXPECT_EQ(troughs[1].frame, 9);
    EXPECT_TRUE(findTroughs({1, 2, 3, 4}).empty());   // monotonic: no trough, ends excluded
}

TEST(Segmentation, GaussianSmoothingKeepsConstantsAndDampsNoise) {
    for (float value : gaussianSmooth({3, 3, 3, 3, 3}, 2.0f)) EXPECT_NEAR(value, 3.0f, 1e-5f);
    std::vector<float> noisy(200);
    for (size_t i = 0; i < noisy.size(); ++i) noisy[i] = i % 2 ? 10.0f : 0.0f;
    const std::vector<float> smooth = gaussianSmooth(noisy, 6.0f);
    ASSERT_EQ(smooth.size(), noisy.size());
    for (size_t i = 20; i < 180; ++i) EXPECT_NEAR(smooth[i], 5.0f, 0.05f);
    EXPECT_EQ(gaussianSmooth(noisy, 0.0f), noisy);
}

TEST(Segmentation, CutsLandInTroughsAndKeepSegmentsWithinFourToTwelveSeconds) {
    std::vector<int> troughFrames;
    std::vector<float> depth;
    for (int t = 70, i = 0; t < 60 * 30 - 50; t += 75 + 23 * (i % 3), ++i) {   // every 2.5 - 4 s, 60 s take
        troughFrames.push_back(t);
        depth.push_back(static_cast<float>((i * 37) % 90));
    }
    const std::vector<float> speed = profile(1800, troughFrames, depth);
    const std::set<int> troughSet(troughFrames.begin(), troughFrames.end());
    for (uint64_t seed = 0; seed < 50; ++seed) {
        SCOPED_TRACE(seed);
        const std::vector<int> cuts = chooseCuts(speed, kFps, {}, seed);
        ASSERT_FALSE(cuts.empty());
        EXPECT_TRUE(std::is_sorted(cuts.begin(), cuts.end()));
        for (int cut : cuts) EXPECT_TRUE(troughSet.count(cut)) << "cut at frame " << cut << " is not a trough";
        expectSegmentsWithinBounds(cuts, 1800);
    }
}

TEST(Segmentation, SameSeedSameCutsDifferentSeedsDiffer) {
    std::vector<int> troughFrames;
    for (int t = 60; t < 1740; t += 60) troughFrames.push_back(t);
    const std::vector<float> speed = profile(1800, troughFrames, std::vector<float>(troughFrames.size(), 10.0f));
    const std::vector<int> first = chooseCuts(speed, kFps, {}, 7);
    EXPECT_EQ(chooseCuts(speed, kFps, {}, 7), first);
    std::set<std::vector<int>> distinct;
    for (uint64_t seed = 0; seed < 10; ++seed) distinct.insert(chooseCuts(speed, kFps, {}, seed));
    EXPECT_GE(distinct.size(), 5u);
}

TEST(Segmentation, PrefersMotionlessTroughs) {
    // Alternating still (speed 0, rho 1) and busy (speed 80, rho 0) troughs every 1.5 s.
    std::vector<int> troughFrames;
    std::vector<float> depth;
    for (int t = 45, i = 0; t < 3000; t += 45, ++i) {
        troughFrames.push_back(t);
        depth.push_back(i % 2 ? 80.0f : 0.0f);
    }
    const std::vector<float> speed = profile(3045, troughFrames, depth);
    int still = 0, busy = 0;
    for (uint64_t seed = 0; seed < 40; ++seed)
        for (int cut : chooseCuts(speed, kFps, {}, seed)) (((cut - 45) / 45) % 2 ? busy : still) += 1;
    EXPECT_GT(still, 100);
    EXPECT_EQ(busy, 0);   // rho = 0 is never drawn, and a still trough always fits the 12 s window
}

TEST(Segmentation, ForcesACutWhenNoTroughFitsAndLeavesShortTakesWhole) {
    std::vector<float> rising(1000);
    for (size_t i = 0; i < rising.size(); ++i) rising[i] = static_cast<float>(i);
    const std::vector<int> cuts = chooseCuts(rising, kFps, {}, 1);
    ASSERT_FALSE(cuts.empty());
    expectSegmentsWithinBounds(cuts, 1000);
    EXPECT_EQ(cuts.front(), kMin);   // the slowest frame of the allowed window

    EXPECT_TRUE(chooseCuts(profile(kMax, {100, 200}, {0, 0}), kFps, {}, 1).empty());   // exactly 12 s: whole
    EXPECT_FALSE(chooseCuts(profile(kMax + 1, {180}, {0}), kFps, {}, 1).empty());       // longer: cut
    EXPECT_THROW(chooseCuts(rising, kFps, {7.0f, 12.0f}, 1), Error);                   // 2 * min > max
}

TEST(Segmentation, KeyJointSpeedIsZeroWhenStillAndCutsLandInPauses) {
    // 30 s: walking, with still pauses (the pose frozen) at 8-10 s and 18-20 s.
    const motion::Motion walk = test::fixtureMotion(900);
    motion::Motion take = walk;
    const auto freeze = [&](int from, int to) {
        for (int t = from; t < to; ++t) {
            take.rootPosition(t) = take.rootPosition(from);
            for (int j = 0; j < take.jointCount(); ++j) take.localRotation(t, j) = take.localRotation(from, j);
        }
        for (int t = to; t < take.frameCount(); ++t) take.rootPosition(t) -= walk.rootPosition(to) - walk.rootPosition(from);
    };
    freeze(540, 600);
    freeze(240, 300);

    const std::vector<float> speed = keyJointSpeed(take);
    ASSERT_EQ(speed.size(), 900u);
    EXPECT_NEAR(speed[270], 0.0f, 1e-3f);
    EXPECT_GT(speed[100], 50.0f);   // walking at 120 cm/s

    for (uint64_t seed = 0; seed < 10; ++seed) {
        const std::vector<FrameRange> segments = segmentTake(take, {}, seed);
        ASSERT_GE(segments.size(), 2u);
        EXPECT_EQ(segments.front().first, 0);
        EXPECT_EQ(segments.back().end, 900);
        for (size_t i = 0; i + 1 < segments.size(); ++i) {
            EXPECT_EQ(segments[i].end, segments[i + 1].first);
            const int cut = segments[i].end;
            EXPECT_TRUE((cut >= 240 && cut < 300) || (cut >= 540 && cut < 600)) << "cut at " << cut << " is not in a pause";
        }
    }
}

}  // namespace
}  // namespace momask::data
