// The synthetic fixtures must look like people: other tests rely on their geometry.
#include <gtest/gtest.h>

#include "SyntheticMotion.h"
#include "engine/motion/ForwardKinematics.h"

using namespace momask;

namespace {

void expectStandsUpright(const test::SyntheticCharacter& c) {
    motion::Motion standing(c.skeleton, 1, 30.0f);
    for (int j = 0; j < c.skeleton.jointCount(); ++j) standing.localRotation(0, j) = c.standingPose[j];
    standing.rootPosition(0) = {0.0f, c.hipsHeight, 0.0f};
    const auto p = motion::forwardKinematics(standing, 0).positions;
    const auto& l = c.limbs;
    EXPECT_GT(p[l.head].y, c.hipsHeight + 40.0f);
    for (int side = 0; side < 2; ++side) {
        const float outward = side == 0 ? 1.0f : -1.0f;   // left is +X
        EXPECT_GT(outward * p[l.hand[side]].x, 10.0f) << side;
        EXPECT_LT(p[l.hand[side]].y, p[l.upperArm[side]].y - 30.0f) << side;   // arms hang down
        EXPECT_NEAR(p[l.foot[side]].y, 8.0f, 5.0f) << side;
        EXPECT_GT(outward * p[l.upperLeg[side]].x, 3.0f) << side;
        // Left and right are mirror images.
        EXPECT_NEAR(p[l.hand[0]].x, -p[l.hand[1]].x, 1e-3f);
        EXPECT_NEAR(p[l.foot[0]].y, p[l.foot[1]].y, 1e-3f);
    }
}

}  // namespace

TEST(SyntheticMotion, BandaiLikeCharacterStandsUpright) {
    const auto c = test::bandaiLikeCharacter();
    EXPECT_EQ(c.skeleton.jointCount(), 21);
    EXPECT_EQ(c.skeleton.joint(0).name, "Hips");
    expectStandsUpright(c);
}

TEST(SyntheticMotion, CmuLikeCharacterStandsUprightWithZeroRotations) {
    const auto c = test::cmuLikeCharacter();
    EXPECT_EQ(c.skeleton.jointCount(), 25);
    expectStandsUpright(c);
}

TEST(SyntheticMotion, WalkingMovesForwardAndSwingsLegsInAntiphase) {
    const auto c = test::bandaiLikeCharacter();
    const motion::Motion m = test::walkingMotion(c, 30, 30.0f);
    EXPECT_NEAR(m.rootPosition(29).z - m.rootPosition(0).z, 120.0f * 29 / 30, 1e-3f);
    const auto p = motion::forwardKinematics(m, 7).positions;   // a quarter cycle: left leg forward
    EXPECT_GT(p[c.limbs.foot[0]].z - p[c.limbs.upperLeg[0]].z, 10.0f);
    EXPECT_LT(p[c.limbs.foot[1]].z - p[c.limbs.upperLeg[1]].z, -10.0f);
}

TEST(SyntheticMotion, WavingRaisesTheRightHand) {
    const auto c = test::cmuLikeCharacter();
    const motion::Motion m = test::wavingMotion(c, 10, 30.0f);
    const auto p = motion::forwardKinematics(m, 0).positions;
    EXPECT_GT(p[c.limbs.hand[1]].y, p[c.limbs.upperArm[1]].y);
    EXPECT_LT(p[c.limbs.hand[0]].y, p[c.limbs.upperArm[0]].y);
}

TEST(SyntheticMotion, SinusoidMotionIsDeterministic) {
    const auto c = test::cmuLikeCharacter();
    const motion::Motion a = test::sinusoidMotion(c.skeleton, 5, 30.0f, 7), b = test::sinusoidMotion(c.skeleton, 5, 30.0f, 7);
    for (int j = 0; j < a.jointCount(); ++j) EXPECT_EQ(a.localRotation(4, j), b.localRotation(4, j));
}
