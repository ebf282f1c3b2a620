// Takes on another skeleton onto ours: bones point the same way, proportions become ours, the
// frame rate becomes the model's.
#include "engine/timeline/Retarget.h"

#include <gtest/gtest.h>

#include <cmath>

#include "Mannequin.h"
#include "TestData.h"
#include "engine/SyntheticMotion.h"
#include "engine/motion/Bvh.h"
#include "engine/motion/ForwardKinematics.h"

namespace momask::timeline {
namespace {

TEST(Retarget, ACmuWalkBecomesOursWithTheSameLegDirectionsAndOurProportions) {
    const test::SyntheticCharacter cmu = test::cmuLikeCharacter();
    const test::SyntheticCharacter ours = test::bandaiLikeCharacter();
    const motion::Motion take = test::walkingMotion(cmu, 60, 60.0f);
    const motion::Motion out = retargetToOurSkeleton(take, test::bandaiMannequin(), 30.0f);
    ASSERT_EQ(out.jointCount(), ours.skeleton.jointCount());
    EXPECT_EQ(out.skeleton().joint(13).name, "UpperLeg_L");
    EXPECT_EQ(out.frameCount(), 30) << "60 frames at 60 fps are 30 at 30 fps";
    const auto src = motion::jointPositions(take), dst = motion::jointPositions(out);
    const int hipL = cmu.limbs.upperLeg[0], kneeL = cmu.limbs.lowerLeg[0], ankleL = cmu.limbs.foot[0];
    for (int t : {0, 10, 20, 29}) {
        const int s = 2 * t;   // the same instant in the 60 fps take
        const glm::vec3 thighTheirs = glm::normalize(src[s][kneeL] - src[s][hipL]);
        const glm::vec3 thighOurs = glm::normalize(dst[t][14] - dst[t][13]);
        const glm::vec3 shinTheirs = glm::normalize(src[s][ankleL] - src[s][kneeL]);
        const glm::vec3 shinOurs = glm::normalize(dst[t][15] - dst[t][14]);
        EXPECT_GT(glm::dot(thighTheirs, thighOurs), 0.99f) << "frame " << t;
        EXPECT_GT(glm::dot(shinTheirs, shinOurs), 0.99f) << "frame " << t;
    }
    EXPECT_NEAR(dst[0][0].y / src[0][0].y, ours.hipsHeight / cmu.hipsHeight, 0.06f) << "the root track has our proportions";
}

TEST(Retarget, RealCmuTakesComeOutStandingOnTheFloor) {
    MOMASK_REQUIRE_MOCAP(mocap);
    const motion::Motion take = motion::readBvh(mocap / "cmu" / "131_01.bvh");   // 31 joints, zero-length bones, 120 fps
    const motion::Motion out = retargetToOurSkeleton(take, test::bandaiMannequin(), 30.0f);
    float lowest = 1e9f, highest = -1e9f;
    for (const auto& frame : motion::jointPositions(out))
        for (const glm::vec3& p : frame) {
            ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
            lowest = std::min(lowest, p.y);
            highest = std::max(highest, p.y);
        }
    EXPECT_GT(lowest, -10.0f);
    EXPECT_LT(lowest, 15.0f) << "the feet reach the floor";
    EXPECT_GT(highest, 120.0f) << "a standing adult of our size";
}

}  // namespace
}  // namespace momask::timeline
