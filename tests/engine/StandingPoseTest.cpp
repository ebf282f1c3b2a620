// The upright standing pose that the default character is built in, from any example pose.
#include "engine/character/StandingPose.h"

#include <gtest/gtest.h>

#include "engine/SyntheticMotion.h"
#include "engine/motion/ForwardKinematics.h"
#include "engine/util/Error.h"

namespace momask::character {
namespace {

motion::GlobalPose posed(const motion::Skeleton& s, const std::vector<glm::quat>& local) {
    motion::Motion m(s, 1, 30.0f);
    for (int j = 0; j < s.jointCount(); ++j) m.localRotation(0, j) = local[j];
    return motion::forwardKinematics(m, 0);
}

void expectUprightFacingZ(const motion::Skeleton& s, const std::vector<glm::quat>& pose) {
    const motion::GlobalPose g = posed(s, pose);
    const BodyRoleMap r = skeletonRoles(s);
    auto p = [&](BodyRole role) { return g.positions[r[static_cast<int>(role)]]; };
    EXPECT_GT(p(BodyRole::Head).y, p(BodyRole::Chest).y + 20.0f);
    EXPECT_GT(p(BodyRole::Chest).y, p(BodyRole::Hips).y + 10.0f);
    for (BodyRole foot : {BodyRole::FootL, BodyRole::FootR}) EXPECT_LT(p(foot).y, p(BodyRole::Hips).y - 60.0f);
    EXPECT_GT(p(BodyRole::HandL).x, p(BodyRole::UpperArmL).x) << "left arm out to +X";
    EXPECT_LT(p(BodyRole::HandR).x, p(BodyRole::UpperArmR).x);
    EXPECT_LT(p(BodyRole::HandL).y, p(BodyRole::UpperArmL).y - 30.0f) << "arms hang down";
    EXPECT_GT(p(BodyRole::ToesL).z, p(BodyRole::FootL).z + 5.0f) << "feet point forward (+Z)";
    EXPECT_GT(p(BodyRole::UpperLegL).x, p(BodyRole::UpperLegR).x) << "left is +X";
    const glm::vec3 shin = glm::normalize(p(BodyRole::FootR) - p(BodyRole::LowerLegR));
    EXPECT_GT(-shin.y, 0.999f) << "shins straight down";
}

TEST(StandingPose, StandsTheBoneLocalBandaiSkeletonFromIdentity) {
    const test::SyntheticCharacter c = test::bandaiLikeCharacter();
    expectUprightFacingZ(c.skeleton, standingPose(c.skeleton, skeletonRoles(c.skeleton)));
}

TEST(StandingPose, StraightensARealisticExampleAndTurnsItToFaceZ) {
    const test::SyntheticCharacter c = test::bandaiLikeCharacter();
    const motion::Motion walk = test::walkingMotion(c, 30, 30.0f);
    std::vector<glm::quat> example;
    for (int j = 0; j < c.skeleton.jointCount(); ++j) example.push_back(walk.localRotation(11, j));
    example[0] = glm::angleAxis(2.0f, glm::vec3(0, 1, 0)) * example[0];   // facing elsewhere
    expectUprightFacingZ(c.skeleton, standingPose(c.skeleton, skeletonRoles(c.skeleton), example));
}

TEST(StandingPose, WorldAlignedCmuSkeletonStandsToo) {
    const test::SyntheticCharacter c = test::cmuLikeCharacter();
    expectUprightFacingZ(c.skeleton, standingPose(c.skeleton, skeletonRoles(c.skeleton)));
}

TEST(StandingPose, WrongExampleSizeAndNoHipsAreErrors) {
    const test::SyntheticCharacter c = test::bandaiLikeCharacter();
    EXPECT_THROW(standingPose(c.skeleton, skeletonRoles(c.skeleton), {glm::quat(1, 0, 0, 0)}), Error);
    BodyRoleMap none;
    none.fill(-1);
    EXPECT_THROW(standingPose(c.skeleton, none), Error);
}

}  // namespace
}  // namespace momask::character
