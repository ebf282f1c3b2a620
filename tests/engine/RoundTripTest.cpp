#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <fstream>

#include "SyntheticMotion.h"
#include "TestData.h"
#include "engine/features/RoundTrip.h"
#include "engine/motion/Bvh.h"
#include "engine/util/Error.h"

using namespace momask;
using namespace momask::features;

namespace {

std::vector<std::filesystem::path> sortedBvhFiles(const std::filesystem::path& dir) {
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(dir))
        if (entry.path().extension() == ".bvh") files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    return files;
}

// `count` files spread evenly over the sorted list (deterministic).
std::vector<std::filesystem::path> evenSample(const std::vector<std::filesystem::path>& files, size_t count) {
    std::vector<std::filesystem::path> out;
    for (size_t i = 0; i < count && !files.empty(); ++i) out.push_back(files[i * files.size() / count]);
    return out;
}

struct Totals {
    double worstMax = 0.0, sum = 0.0;
    long samples = 0, frames = 0;
    std::string worstClip;
    void add(const std::filesystem::path& clip, const PositionError& e) {
        if (e.maxCm > worstMax) {
            worstMax = e.maxCm;
            worstClip = clip.filename().string();
        }
        sum += e.meanCm * e.frames * e.joints;
        samples += static_cast<long>(e.frames) * e.joints;
        frames += e.frames;
    }
    double mean() const { return samples ? sum / samples : 0.0; }
};

}  // namespace

TEST(RoundTrip, ComparePositionsMeasuresJointDistances) {
    const test::SyntheticCharacter c = test::bandaiLikeCharacter();
    const motion::Motion a = test::walkingMotion(c, 10, 30.0f);
    EXPECT_EQ(comparePositions(a, a).maxCm, 0.0);
    motion::Motion b = a;
    b.rootPosition(7) += glm::vec3(3.0f, 4.0f, 0.0f);   // every joint of frame 7 moves by 5 cm
    const PositionError e = comparePositions(a, b);
    EXPECT_NEAR(e.maxCm, 5.0, 1e-4);
    EXPECT_NEAR(e.meanCm, 0.5, 1e-4);
    EXPECT_EQ(e.worstFrame, 7);
    EXPECT_EQ(e.frames, 10);
    EXPECT_EQ(e.joints, 21);
    EXPECT_THROW(comparePositions(a, a.slice(0, 9)), Error);
}

TEST(RoundTrip, SyntheticBvhFilesSurviveFeaturesAndText) {
    const auto dir = test::scratchDir();
    const test::SyntheticCharacter bandai = test::bandaiLikeCharacter(), cmu = test::cmuLikeCharacter();
    const std::pair<const char*, motion::Motion> clips[] = {
        {"walk.bvh", test::walkingMotion(bandai, 120, 30.0f)},
        {"wave.bvh", test::wavingMotion(bandai, 60, 30.0f)},
        {"tumble.bvh", test::sinusoidMotion(bandai.skeleton, 90, 30.0f, 3, 120.0f)},
        {"cmu-walk.bvh", test::walkingMotion(cmu, 240, 120.0f)},
    };
    for (const auto& [name, m] : clips) {
        motion::writeBvh(m, dir / name);
        const PositionError e = bvhRoundTrip(dir / name);
        EXPECT_EQ(e.frames, m.frameCount()) << name;
        // The codec alone is at float precision (~1e-4 cm); the BVH text's Euler angles add up to
        // ~7e-3 cm where a joint is near gimbal lock (the standing Hips are at X = -90 degrees).
        EXPECT_LT(e.maxCm, 0.02) << name << " frame " << e.worstFrame << " joint " << e.worstJoint;
        EXPECT_LT(e.meanCm, 1e-3) << name;
    }
}

TEST(RoundTrip, ErrorsNameTheFile) {
    const auto dir = test::scratchDir();
    std::vector<motion::Joint> joints = test::bandaiLikeCharacter().skeleton.joints();
    for (motion::Joint& j : joints)
        if (j.name == "Foot_L") j.name = "Ankle_Left";
    const motion::Motion m(motion::Skeleton(joints), 5, 30.0f);
    motion::writeBvh(m, dir / "odd.bvh");
    try {
        bvhRoundTrip(dir / "odd.bvh");
        FAIL() << "expected an error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find((dir / "odd.bvh").string()), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("left ankle"), std::string::npos) << e.what();
    }
    EXPECT_THROW(bvhRoundTrip(dir / "absent.bvh"), Error);
}

TEST(RoundTrip, BandaiSampleIsWithinHalfAMillimetre) {
    MOMASK_REQUIRE_MOCAP(mocap);
    const auto bandai = mocap / "bandai-namco";
    std::vector<std::filesystem::path> sample = evenSample(sortedBvhFiles(bandai / "dataset-1" / "data"), 6);
    for (const auto& f : evenSample(sortedBvhFiles(bandai / "dataset-2" / "data"), 14)) sample.push_back(f);
    ASSERT_EQ(sample.size(), 20u);
    Totals totals;
    for (const auto& clip : sample) {
        const PositionError e = bvhRoundTrip(clip);
        totals.add(clip, e);
        EXPECT_LE(e.maxCm, 0.5) << clip << " frame " << e.worstFrame << " joint " << e.worstJoint;
        EXPECT_LE(e.meanCm, 0.1) << clip;
    }
    std::printf("20 Bandai clips, %ld frames: worst max %.2e cm (%s), mean %.2e cm\n", totals.frames, totals.worstMax,
                totals.worstClip.c_str(), totals.mean());
}

TEST(RoundTrip, CmuClipAt120Fps) {
    MOMASK_REQUIRE_MOCAP(mocap);
    const PositionError e = bvhRoundTrip(mocap / "cmu" / "131_03.bvh");
    std::printf("cmu 131_03: %d frames, max %.2e, mean %.2e (CMU units)\n", e.frames, e.maxCm, e.meanCm);
    EXPECT_LE(e.maxCm, 0.5 / 5.64);   // CMU units are about 5.64 cm
    EXPECT_LE(e.meanCm, 0.1 / 5.64);
}

// Every Bandai clip (3,076 files, a few minutes on 2 cores). Opt-in:
//   engine_tests --gtest_also_run_disabled_tests --gtest_filter='RoundTrip.DISABLED_EveryBandaiClip'
TEST(RoundTrip, DISABLED_EveryBandaiClip) {
    MOMASK_REQUIRE_MOCAP(mocap);
    Totals totals;
    long clips = 0;
    const auto start = std::chrono::steady_clock::now();
    for (const char* dataset : {"dataset-1", "dataset-2"}) {
        for (const auto& clip : sortedBvhFiles(mocap / "bandai-namco" / dataset / "data")) {
            const PositionError e = bvhRoundTrip(clip);
            totals.add(clip, e);
            ++clips;
            EXPECT_LE(e.maxCm, 0.5) << clip;
            EXPECT_LE(e.meanCm, 0.1) << clip;
        }
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("%ld Bandai clips, %ld frames in %.1f s: worst max %.3e cm (%s), overall mean %.3e cm\n", clips, totals.frames,
                seconds, totals.worstMax, totals.worstClip.c_str(), totals.mean());
}
