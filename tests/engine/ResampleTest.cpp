// Resampling: exact on analytic motion (constant angular velocity, constant root velocity).
#include <cmath>

#include <gtest/gtest.h>

#include "SyntheticMotion.h"
#include "TestData.h"
#include "engine/motion/Bvh.h"
#include "engine/motion/Resample.h"
#include "engine/util/Error.h"

using namespace momask;
using motion::Motion;

namespace {

const glm::vec3 kAxis = glm::normalize(glm::vec3(0.3f, 1.0f, -0.2f));
constexpr float kDegreesPerSecond = 200.0f;
const glm::vec3 kVelocity(12.0f, -3.0f, 150.0f);   // cm/s

glm::quat spinAt(float seconds, int joint) { return glm::angleAxis(glm::radians(kDegreesPerSecond * seconds * (joint + 1)), kAxis); }

// Each joint spins at a constant (per-joint) angular velocity; the root moves at constant velocity.
Motion analyticMotion(int frames, float fps) {
    Motion m(test::cmuLikeCharacter().skeleton, frames, fps);
    for (int t = 0; t < frames; ++t) {
        m.rootPosition(t) = glm::vec3(0, 95, 0) + kVelocity * (t / fps);
        for (int j = 0; j < m.jointCount(); ++j) m.localRotation(t, j) = spinAt(t / fps, j % 3);
    }
    return m;
}

void expectAnalytic(const Motion& m) {
    for (int i = 0; i < m.frameCount(); ++i) {
        const float seconds = i / m.fps();
        EXPECT_LT(glm::length(m.rootPosition(i) - (glm::vec3(0, 95, 0) + kVelocity * seconds)), 1e-3f) << i;
        for (int j = 0; j < m.jointCount(); ++j)
            ASSERT_LT(1.0f - std::abs(glm::dot(m.localRotation(i, j), spinAt(seconds, j % 3))), 1e-6f) << "frame " << i << " joint " << j;
    }
}

}  // namespace

TEST(Resample, DownsamplesByAnIntegerRatio) {
    const Motion source = analyticMotion(120, 120.0f);   // 1 s at 120 fps (joints turn up to 10 degrees a frame)
    const Motion out = motion::resample(source, 30.0f);
    EXPECT_EQ(out.fps(), 30.0f);
    EXPECT_EQ(out.frameCount(), 30);
    EXPECT_FLOAT_EQ(out.durationSeconds(), source.durationSeconds());
    expectAnalytic(out);
}

TEST(Resample, InterpolatesBetweenFramesForOtherRatios) {
    const Motion source = analyticMotion(90, 30.0f);
    for (const float fps : {50.0f, 24.0f, 60.0f, 7.5f}) {
        const Motion out = motion::resample(source, fps);
        EXPECT_EQ(out.frameCount(), static_cast<int>(std::lround(90 * fps / 30.0f))) << fps;
        EXPECT_NEAR(out.durationSeconds(), source.durationSeconds(), 0.5f / fps) << fps;
        // Samples past the last source frame hold it; check only those inside the source.
        expectAnalytic(out.slice(0, static_cast<int>(std::floor(89 * fps / 30.0f)) + 1));
    }
}

TEST(Resample, TakesTheShortestPathWhenQuaternionSignsFlip) {
    Motion m(test::cmuLikeCharacter().skeleton, 2, 30.0f);
    m.localRotation(0, 1) = glm::angleAxis(glm::radians(10.0f), glm::vec3(0, 1, 0));
    m.localRotation(1, 1) = -glm::angleAxis(glm::radians(20.0f), glm::vec3(0, 1, 0));   // same rotation as +q
    const Motion out = motion::resample(m, 60.0f);
    ASSERT_EQ(out.frameCount(), 4);
    EXPECT_LT(1.0f - std::abs(glm::dot(out.localRotation(1, 1), glm::angleAxis(glm::radians(15.0f), glm::vec3(0, 1, 0)))), 1e-6f);
}

TEST(Resample, KeepsTheSkeletonAndHandlesEdgeCases) {
    const Motion source = analyticMotion(3, 30.0f);
    EXPECT_TRUE(motion::resample(source, 10.0f).skeleton().sameAs(source.skeleton(), 0.0f));
    EXPECT_EQ(motion::resample(source, 1.0f).frameCount(), 1);
    EXPECT_EQ(motion::resample(analyticMotion(0, 30.0f), 60.0f).frameCount(), 0);
    EXPECT_THROW(motion::resample(source, 0.0f), Error);
    EXPECT_THROW(motion::resample(source, -30.0f), Error);
    EXPECT_THROW(motion::resample(source, std::nanf("")), Error);
}

TEST(Resample, RealCmuClipFrom120To30Fps) {
    MOMASK_REQUIRE_MOCAP(mocap);
    const Motion source = motion::readBvh(mocap / "cmu" / "131_01.bvh");
    ASSERT_EQ(source.fps(), 120.0f);
    const Motion out = motion::resample(source, 30.0f);
    EXPECT_EQ(out.frameCount(), 249);   // 994 / 4 = 248.5, rounded
    EXPECT_NEAR(out.durationSeconds(), source.durationSeconds(), 1.0f / 30.0f);
    for (int i = 0; i < out.frameCount(); ++i) {
        const int s = std::min(4 * i, source.frameCount() - 1);
        EXPECT_EQ(out.rootPosition(i), source.rootPosition(s));
        for (int j = 0; j < out.jointCount(); ++j)
            EXPECT_LT(1.0f - std::abs(glm::dot(out.localRotation(i, j), source.localRotation(s, j))), 1e-6f);
    }
}
