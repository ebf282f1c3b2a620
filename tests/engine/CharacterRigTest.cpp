// Driving characters from our motions: joint roles from names and from rest-pose structure, the
// exact pose on our own skeleton, and bone directions kept on a character of another layout,
// size and facing.
#include "engine/character/CharacterRig.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "Mannequin.h"
#include "engine/SyntheticMotion.h"
#include "engine/character/BodyRoles.h"
#include "engine/character/CharacterBuilder.h"
#include "engine/character/StandingPose.h"
#include "engine/util/Error.h"

namespace momask::character {
namespace {

std::vector<glm::vec3> restPositions(const SkinnedMesh& mesh) {
    std::vector<glm::vec3> p;
    for (const glm::mat4& w : restWorld(mesh)) p.push_back(glm::vec3(w[3]));
    return p;
}

BodyRoleGuess rolesOf(const SkinnedMesh& mesh) { return guessBodyRoles(mesh.jointNames, mesh.jointParents, restPositions(mesh)); }


TEST(BodyRoles, OurSkeletonIsReadFromItsNames) {
    const test::SyntheticCharacter c = test::bandaiLikeCharacter();
    const BodyRoleMap roles = skeletonRoles(c.skeleton);
    for (int r = 0; r < kBodyRoleCount; ++r) EXPECT_GE(roles[r], 0) << bodyRoleName(static_cast<BodyRole>(r));
    EXPECT_EQ(roles[static_cast<int>(BodyRole::UpperLegL)], c.skeleton.find("UpperLeg_L"));
    EXPECT_EQ(roles[static_cast<int>(BodyRole::Chest)], c.skeleton.find("Chest"));
}

TEST(BodyRoles, MixamoStyleNamesAreUnderstood) {
    const std::vector<std::string> names = {"mixamorig:Hips", "mixamorig:Spine", "mixamorig:Spine1", "mixamorig:Spine2",
                                            "mixamorig:Neck", "mixamorig:Head", "mixamorig:LeftShoulder", "mixamorig:LeftArm",
                                            "mixamorig:LeftForeArm", "mixamorig:LeftHand", "mixamorig:RightShoulder",
                                            "mixamorig:RightArm", "mixamorig:RightForeArm", "mixamorig:RightHand",
                                            "mixamorig:LeftUpLeg", "mixamorig:LeftLeg", "mixamorig:LeftFoot",
                                            "mixamorig:LeftToeBase", "mixamorig:RightUpLeg", "mixamorig:RightLeg",
                                            "mixamorig:RightFoot", "mixamorig:RightToeBase"};
    const std::vector<int> parents = {-1, 0, 1, 2, 3, 4, 3, 6, 7, 8, 3, 10, 11, 12, 0, 14, 15, 16, 0, 18, 19, 20};
    const BodyRoleGuess g = guessBodyRoles(names, parents, std::vector<glm::vec3>(names.size()));
    EXPECT_TRUE(g.fromNames);
    EXPECT_EQ(g.roles[static_cast<int>(BodyRole::Spine)], 1);
    EXPECT_EQ(g.roles[static_cast<int>(BodyRole::Chest)], 3) << "the last spine joint is the chest";
    EXPECT_EQ(g.roles[static_cast<int>(BodyRole::UpperArmR)], 11);
    EXPECT_EQ(g.roles[static_cast<int>(BodyRole::LowerLegL)], 15);
    EXPECT_EQ(g.roles[static_cast<int>(BodyRole::ToesR)], 21);
}

TEST(BodyRoles, StructureFindsTheLimbsWhenNamesSayNothing) {
    SkinnedMesh mesh = test::bandaiMannequin();
    const BodyRoleMap byName = rolesOf(mesh).roles;
    for (size_t j = 0; j < mesh.jointNames.size(); ++j) mesh.jointNames[j] = "joint" + std::to_string(j * 7 % 23);
    const BodyRoleGuess g = rolesOf(mesh);
    EXPECT_FALSE(g.fromNames);
    for (int r = 0; r < kBodyRoleCount; ++r) EXPECT_EQ(g.roles[r], byName[r]) << bodyRoleName(static_cast<BodyRole>(r));
}

TEST(BodyRoles, CmuLayoutMapsByStructureSkippingTheShortHipJoint) {
    const test::SyntheticCharacter c = test::cmuLikeCharacter();
    const SkinnedMesh mesh = buildCharacter(c.skeleton);
    const BodyRoleGuess g = rolesOf(mesh);
    EXPECT_EQ(g.roles[static_cast<int>(BodyRole::UpperLegL)], c.limbs.upperLeg[0]);
    EXPECT_EQ(g.roles[static_cast<int>(BodyRole::LowerLegR)], c.limbs.lowerLeg[1]);
    EXPECT_EQ(g.roles[static_cast<int>(BodyRole::UpperArmL)], c.limbs.upperArm[0]);
    EXPECT_EQ(g.roles[static_cast<int>(BodyRole::LowerArmR)], c.limbs.lowerArm[1]);
    EXPECT_EQ(g.roles[static_cast<int>(BodyRole::Hips)], 0);
}

TEST(CharacterRig, OurOwnCharacterReproducesTheMotionExactly) {
    const test::SyntheticCharacter c = test::bandaiLikeCharacter();
    const SkinnedMesh mesh = test::bandaiMannequin();
    const CharacterRig rig(mesh, c.skeleton, c.standingPose,
                           mapJointsByRole(rolesOf(mesh).roles, mesh.jointCount(), skeletonRoles(c.skeleton)));
    EXPECT_NEAR(rig.scale(), 1.0f, 1e-5f);
    const motion::Motion walk = test::walkingMotion(c, 40, 30.0f);
    const std::vector<glm::mat4> rest = restWorld(mesh);
    for (int t : {0, 17, 39}) {
        const motion::GlobalPose pose = motion::forwardKinematics(walk, t);
        const std::vector<glm::mat4> s = rig.skinning(pose);
        for (int j = 0; j < mesh.jointCount(); ++j) {
            const glm::mat4 world = s[j] * rest[j];   // S = world * inverseBind, inverseBind = rest^-1
            const glm::mat4 expected = glm::translate(glm::mat4(1.0f), pose.positions[j]) * glm::mat4_cast(pose.orientations[j]);
            for (int col = 0; col < 4; ++col)
                for (int row = 0; row < 4; ++row) ASSERT_NEAR(world[col][row], expected[col][row], 2e-3f) << "joint " << j << " frame " << t;
        }
    }
}

// Bone directions (joint -> its only mapped child) of the driven character equal the source's. (A
// branching joint such as the chest turns rigidly: with other proportions, one of its bones is
// off by the difference of the two rest layouts.)
void expectSameBoneDirections(const SkinnedMesh& mesh, const CharacterRig& rig, const motion::GlobalPose& pose, float tolerance) {
    const std::vector<glm::vec3> p = rig.jointPositions(pose);
    int checked = 0;
    for (int c = 0; c < mesh.jointCount(); ++c) {
        const int j = mesh.jointParents[c];
        if (j < 0 || rig.sourceOf()[j] < 0 || rig.sourceOf()[c] < 0) continue;
        int mappedSiblings = 0;
        for (int k = 0; k < mesh.jointCount(); ++k) mappedSiblings += mesh.jointParents[k] == j && rig.sourceOf()[k] >= 0;
        if (mappedSiblings > 1) continue;
        const glm::vec3 mine = glm::normalize(p[c] - p[j]);
        const glm::vec3 theirs = glm::normalize(pose.positions[rig.sourceOf()[c]] - pose.positions[rig.sourceOf()[j]]);
        EXPECT_GT(glm::dot(mine, theirs), 1.0f - tolerance) << mesh.jointNames[j] << " -> " << mesh.jointNames[c];
        ++checked;
    }
    EXPECT_GE(checked, 8);
}

TEST(CharacterRig, ACharacterOfAnotherLayoutUnitAndFacingFollowsTheBones) {
    const test::SyntheticCharacter source = test::bandaiLikeCharacter();
    const test::SyntheticCharacter cmu = test::cmuLikeCharacter();
    SkinnedMesh mesh = buildCharacter(cmu.skeleton);
    // In metres and turned to face -X, as a user's file might be.
    const glm::mat4 toFile = glm::rotate(glm::mat4(1.0f), -glm::half_pi<float>(), glm::vec3(0, 1, 0)) *
                             glm::scale(glm::mat4(1.0f), glm::vec3(0.01f));
    mesh.restLocal[0] = toFile * mesh.restLocal[0];
    for (glm::mat4& ib : mesh.inverseBind) ib = ib * glm::inverse(toFile);
    for (glm::vec3& v : mesh.positions) v = glm::vec3(toFile * glm::vec4(v, 1.0f));
    const std::vector<glm::vec3> rest = restPositions(mesh);
    // Roles from the unturned layout (the structure guess assumes ±Z facing); mapping by role.
    const BodyRoleMap roles = guessBodyRoles(mesh.jointNames, mesh.jointParents, restPositions(buildCharacter(cmu.skeleton))).roles;
    const CharacterRig rig(mesh, source.skeleton, source.standingPose,
                           mapJointsByRole(roles, mesh.jointCount(), skeletonRoles(source.skeleton)));
    EXPECT_GT(rig.scale(), 50.0f) << "metres are scaled to our centimetres";
    const motion::Motion walk = test::walkingMotion(source, 40, 30.0f);
    for (int t : {0, 13, 31}) {
        const motion::GlobalPose pose = motion::forwardKinematics(walk, t);
        expectSameBoneDirections(mesh, rig, pose, 2e-3f);
        EXPECT_NEAR(glm::distance(rig.jointPositions(pose)[0], pose.positions[0]), 0.0f, 1e-3f) << "hips follow the root";
    }
}

TEST(CharacterRig, NothingMappedToTheRootIsAnError) {
    const test::SyntheticCharacter c = test::bandaiLikeCharacter();
    const SkinnedMesh mesh = test::bandaiMannequin();
    std::vector<int> none(mesh.jointCount(), -1);
    EXPECT_THROW(CharacterRig(mesh, c.skeleton, c.standingPose, none), Error);
    EXPECT_THROW(CharacterRig(mesh, c.skeleton, {}, std::vector<int>(mesh.jointCount(), 0)), Error);
}

}  // namespace
}  // namespace momask::character
