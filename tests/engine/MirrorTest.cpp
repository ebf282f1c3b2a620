// Mirroring: partners by name, mirrored FK positions and orientations, involution, real Bandai data.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "SyntheticMotion.h"
#include "TestData.h"
#include "engine/motion/Bvh.h"
#include "engine/motion/ForwardKinematics.h"
#include "engine/motion/Mirror.h"
#include "engine/util/Error.h"

using namespace momask;
using motion::Motion;

namespace {

motion::Skeleton namedSkeleton(const std::vector<std::string>& names) {
    std::vector<motion::Joint> joints;
    for (size_t i = 0; i < names.size(); ++i) {
        motion::Joint j;
        j.name = names[i];
        j.parent = i == 0 ? -1 : 0;
        joints.push_back(j);
    }
    return motion::Skeleton(joints);
}

std::string partnerOf(const motion::Skeleton& s, const std::string& name) {
    return s.joint(motion::mirrorPartners(s)[s.require(name)]).name;
}

// Largest distance between FK positions of mirror(m) and the mirrored FK positions of m's partners.
float mirroredPositionError(const Motion& m, const Motion& mirrored) {
    const std::vector<int> partner = motion::mirrorPartners(m.skeleton());
    const auto original = motion::jointPositions(m), result = motion::jointPositions(mirrored);
    float worst = 0.0f;
    for (int t = 0; t < m.frameCount(); ++t)
        for (int j = 0; j < m.jointCount(); ++j) {
            glm::vec3 expected = original[t][partner[j]];
            expected.x = -expected.x;
            worst = std::max(worst, glm::length(result[t][j] - expected));
        }
    return worst;
}

float rotationError(const glm::quat& a, const glm::quat& b) { return 1.0f - std::abs(glm::dot(a, b)); }

void expectSameMotion(const Motion& a, const Motion& b, float positionTolerance, float rotationTolerance) {
    ASSERT_EQ(a.frameCount(), b.frameCount());
    for (int t = 0; t < a.frameCount(); ++t) {
        EXPECT_LT(glm::length(a.rootPosition(t) - b.rootPosition(t)), positionTolerance) << t;
        for (int j = 0; j < a.jointCount(); ++j)
            EXPECT_LT(rotationError(a.localRotation(t, j), b.localRotation(t, j)), rotationTolerance)
                << "frame " << t << " joint " << a.skeleton().joint(j).name;
    }
}

}  // namespace

TEST(Mirror, FindsPartnersByNamePattern) {
    const motion::Skeleton s = namedSkeleton({"Root", "Hand_L", "Hand_R", "LeftArm", "RightArm", "L_Foot", "R_Foot",
                                              "lhand", "rhand", "LHipJoint", "RHipJoint", "arm.l", "arm.r", "LEFT_EYE",
                                              "RIGHT_EYE", "mixamorig:LeftLeg", "mixamorig:RightLeg", "lowerback",
                                              "Head", "ShoulderL", "ShoulderR", "Hips"});
    EXPECT_EQ(partnerOf(s, "Hand_L"), "Hand_R");
    EXPECT_EQ(partnerOf(s, "Hand_R"), "Hand_L");
    EXPECT_EQ(partnerOf(s, "LeftArm"), "RightArm");
    EXPECT_EQ(partnerOf(s, "R_Foot"), "L_Foot");
    EXPECT_EQ(partnerOf(s, "lhand"), "rhand");
    EXPECT_EQ(partnerOf(s, "LHipJoint"), "RHipJoint");
    EXPECT_EQ(partnerOf(s, "arm.r"), "arm.l");
    EXPECT_EQ(partnerOf(s, "LEFT_EYE"), "RIGHT_EYE");
    EXPECT_EQ(partnerOf(s, "mixamorig:RightLeg"), "mixamorig:LeftLeg");
    EXPECT_EQ(partnerOf(s, "ShoulderL"), "ShoulderR");
    for (const std::string centre : {"Root", "lowerback", "Head", "Hips"}) EXPECT_EQ(partnerOf(s, centre), centre);
}

TEST(Mirror, PartnersOfTheSyntheticCharacters) {
    const motion::Skeleton b = test::bandaiLikeCharacter().skeleton, c = test::cmuLikeCharacter().skeleton;
    EXPECT_EQ(partnerOf(b, "UpperLeg_L"), "UpperLeg_R");
    EXPECT_EQ(partnerOf(b, "Chest"), "Chest");
    EXPECT_EQ(partnerOf(c, "LeftCollar"), "RightCollar");
    EXPECT_EQ(partnerOf(c, "rhand"), "lhand");
    EXPECT_EQ(partnerOf(c, "lowerback"), "lowerback");
}

TEST(Mirror, PositionsAreMirroredWithPartnersSwapped) {
    const test::SyntheticCharacter bandai = test::bandaiLikeCharacter(), cmu = test::cmuLikeCharacter();
    for (const Motion& m : {test::walkingMotion(bandai, 45, 30.0f), test::wavingMotion(bandai, 30, 30.0f),
                            test::walkingMotion(cmu, 45, 30.0f), test::sinusoidMotion(bandai.skeleton, 30, 30.0f, 9)}) {
        const Motion mirrored = motion::mirror(m);
        EXPECT_LT(mirroredPositionError(m, mirrored), 1e-3f);
        EXPECT_TRUE(mirrored.skeleton().sameAs(m.skeleton(), 0.0f));
        EXPECT_EQ(mirrored.fps(), m.fps());
    }
}

TEST(Mirror, OrientationsFollowThePartnersFrameConventions) {
    // The synthetic walk is left/right symmetric half a stride cycle (0.5 s) apart, so its mirror image
    // is the same walk shifted by 15 frames (and 60 cm along +Z) — local rotations included, which
    // only holds when every joint's frame convention (Bandai: 180 degrees about the bone on the limbs,
    // about Z on the hips, about Y on the spine; CMU-like: none) was recovered.
    for (const test::SyntheticCharacter& c : {test::bandaiLikeCharacter(), test::cmuLikeCharacter()}) {
        const Motion walk = test::walkingMotion(c, 60, 30.0f);
        const Motion mirrored = motion::mirror(walk);
        for (int t = 0; t + 15 < walk.frameCount(); ++t) {
            EXPECT_LT(glm::length(mirrored.rootPosition(t) + glm::vec3(0, 0, 60) - walk.rootPosition(t + 15)), 1e-3f);
            for (int j = 0; j < walk.jointCount(); ++j)
                ASSERT_LT(rotationError(mirrored.localRotation(t, j), walk.localRotation(t + 15, j)), 1e-6f)
                    << c.skeleton.joint(j).name << " frame " << t;
        }
    }
}

TEST(Mirror, MirroringTwiceGivesTheOriginal) {
    const test::SyntheticCharacter bandai = test::bandaiLikeCharacter(), cmu = test::cmuLikeCharacter();
    for (const Motion& m : {test::walkingMotion(bandai, 40, 30.0f), test::wavingMotion(cmu, 40, 30.0f),
                            test::sinusoidMotion(cmu.skeleton, 40, 30.0f, 4)})
        expectSameMotion(motion::mirror(motion::mirror(m)), m, 1e-3f, 1e-6f);
}

TEST(Mirror, AsymmetricSkeletonIsAClearError) {
    test::SyntheticCharacter c = test::cmuLikeCharacter();
    const int knee = c.skeleton.require("RightKnee");
    c.skeleton.setOffset(knee, c.skeleton.joint(knee).offset + glm::vec3(0, 0, 3));
    try {
        motion::mirror(test::walkingMotion(c, 5, 30.0f));
        FAIL() << "an asymmetric skeleton must not mirror";
    } catch (const Error& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("not left/right symmetric"), std::string::npos) << message;
        EXPECT_NE(message.find("'LeftKnee' and 'RightKnee'"), std::string::npos) << message;
    }
}

TEST(Mirror, PartnerHangingFromANonPartnerIsAClearError) {
    std::vector<motion::Joint> joints(4);
    joints[0].name = "Hips";
    joints[1] = {"Spine", 0, {0, 10, 0}, std::nullopt, "ZXY"};
    joints[2] = {"Arm_L", 1, {5, 0, 0}, std::nullopt, "ZXY"};
    joints[3] = {"Arm_R", 0, {-5, 0, 0}, std::nullopt, "ZXY"};
    try {
        motion::mirror(Motion(motion::Skeleton(joints), 2, 30.0f));
        FAIL() << "partners under different parents must not mirror";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("'Arm_L' and its partner 'Arm_R' hang from 'Spine' and 'Hips'"), std::string::npos)
            << e.what();
    }
}

TEST(Mirror, RealBandaiClipsMirrorExactly) {
    MOMASK_REQUIRE_MOCAP(mocap);
    const auto d1 = mocap / "bandai-namco" / "dataset-1" / "data", d2 = mocap / "bandai-namco" / "dataset-2" / "data";
    for (const auto& path : {d1 / "dataset-1_walk_normal_002.bvh", d1 / "dataset-1_bow_normal_001.bvh",
                             d2 / "dataset-2_wave-left-hand_normal_001.bvh"}) {
        if (!std::filesystem::exists(path)) continue;
        const Motion m = motion::readBvh(path);
        const Motion mirrored = motion::mirror(m);
        EXPECT_LT(mirroredPositionError(m, mirrored), 1e-3f) << path;
        expectSameMotion(motion::mirror(mirrored), m, 1e-3f, 1e-5f);
    }
}

TEST(Mirror, RealBandaiBowStaysCloseToItselfJointByJoint) {
    // A bow is nearly symmetric: each mirrored joint keeps roughly its own local rotations (measured:
    // 0.3 to 38 degrees on average; the root differs by the clip's heading). A wrong frame convention
    // (a bone turned 180 degrees about itself) would be 150 to 180 degrees off.
    MOMASK_REQUIRE_MOCAP(mocap);
    const Motion m = motion::readBvh(mocap / "bandai-namco" / "dataset-1" / "data" / "dataset-1_bow_normal_001.bvh");
    const Motion mirrored = motion::mirror(m);
    for (int j = 1; j < m.jointCount(); ++j) {
        float sum = 0.0f;
        for (int t = 0; t < m.frameCount(); ++t)
            sum += glm::degrees(2.0f * std::acos(std::min(1.0f, std::abs(glm::dot(m.localRotation(t, j), mirrored.localRotation(t, j))))));
        EXPECT_LT(sum / m.frameCount(), 60.0f) << m.skeleton().joint(j).name;
    }
}

TEST(Mirror, RealCmuSkeletonIsNotSymmetricAndSaysSo) {
    MOMASK_REQUIRE_MOCAP(mocap);
    const Motion m = motion::readBvh(mocap / "cmu" / "131_01.bvh");
    EXPECT_THROW(
        {
            try {
                motion::mirror(m);
            } catch (const Error& e) {
                EXPECT_NE(std::string(e.what()).find("not left/right symmetric"), std::string::npos) << e.what();
                throw;
            }
        },
        Error);
}
