// Export for artists: BVH that re-imports to the same skeleton and motion (cm and m), frame-rate and
// in-place options, foot-skate cleanup, and .glb files (the mannequin on our joints and a user-style
// character driven through a CharacterRig) that pass Khronos' glTF validator.
#include <gtest/gtest.h>

#include <cstdio>

#include "Mannequin.h"
#include "TestData.h"
#include "engine/TimelineFixtures.h"
#include "engine/character/BodyRoles.h"
#include "engine/character/CharacterBuilder.h"
#include "engine/character/StandingPose.h"
#include "engine/features/RoundTrip.h"
#include "engine/motion/Bvh.h"
#include "engine/motion/ForwardKinematics.h"
#include "engine/timeline/CharacterBake.h"
#include "engine/timeline/CharacterMapping.h"
#include "engine/timeline/Export.h"
#include "engine/timeline/FootPlanter.h"
#include "engine/util/Error.h"

namespace momask::timeline {
namespace {

motion::Motion threeClipTrack() { return test::walkWaveWalk(TransitionKind::Blend).render().motion; }

TEST(ExportBvh, ReimportsToTheSameSkeletonAndMotionInCentimetresAndMetres) {
    const auto dir = test::scratchDir();
    const motion::Motion m = threeClipTrack();
    exportBvh(m, dir / "track-cm.bvh");
    ExportOptions metres;
    metres.units = LengthUnit::Metres;
    exportBvh(m, dir / "track-m.bvh", metres);

    const motion::Motion cm = motion::readBvh(dir / "track-cm.bvh");
    EXPECT_TRUE(cm.skeleton().sameAs(m.skeleton(), 1e-4f));
    for (int j = 0; j < m.jointCount(); ++j) EXPECT_EQ(cm.skeleton().joint(j).rotationOrder, m.skeleton().joint(j).rotationOrder);
    EXPECT_EQ(cm.fps(), m.fps());
    const features::PositionError e = features::comparePositions(m, cm);
    const motion::Motion inMetres = motion::readBvh(dir / "track-m.bvh");
    EXPECT_NEAR(inMetres.skeleton().joint(2).offset.x, m.skeleton().joint(2).offset.x * 0.01f, 1e-6f);
    const motion::Motion back = scaleLengths(inMetres, 100.0f);
    EXPECT_TRUE(back.skeleton().sameAs(m.skeleton(), 1e-3f));
    const features::PositionError em = features::comparePositions(m, back);
    std::printf("[bvh] %d frames x %d joints re-imported: max joint-position error %.5f cm (cm file), %.5f cm (m file, x100)\n",
                m.frameCount(), m.jointCount(), e.maxCm, em.maxCm);
    EXPECT_LE(e.maxCm, 0.1);
    EXPECT_LE(em.maxCm, 0.1);
}

TEST(ExportBvh, FpsAndInPlace) {
    const auto dir = test::scratchDir();
    const motion::Motion m = threeClipTrack();
    ExportOptions o;
    o.fps = 60.0f;
    o.rootMotion = false;
    exportBvh(m, dir / "in-place-60.bvh", o);
    const motion::Motion r = motion::readBvh(dir / "in-place-60.bvh");
    EXPECT_EQ(r.fps(), 60.0f);
    EXPECT_EQ(r.frameCount(), 2 * m.frameCount());
    float drift = 0.0f, heightRange = 0.0f;
    for (int t = 0; t < r.frameCount(); ++t) {
        drift = std::max(drift, glm::length(glm::vec2(r.rootPosition(t).x - r.rootPosition(0).x, r.rootPosition(t).z - r.rootPosition(0).z)));
        heightRange = std::max(heightRange, std::fabs(r.rootPosition(t).y - r.rootPosition(0).y));
    }
    EXPECT_LT(drift, 1e-4f) << "in place: root XZ held at the first frame";
    EXPECT_GT(heightRange, 0.5f) << "the height still moves";
    EXPECT_THROW(exportBvh(m, dir / "bad.bvh", ExportOptions{-5.0f, std::nullopt, true, false}), Error);
}

// Largest per-frame horizontal ankle step while the ankle is in contact (the source's flags).
float contactSlide(const motion::Motion& m, const FootFlags& contact, const FootPlanter& planter) {
    const auto p = motion::jointPositions(m);
    float worst = 0.0f;
    for (int side = 0; side < 2; ++side)
        for (int t = 1; t < m.frameCount(); ++t)
            if (contact[side][t] && contact[side][t - 1]) {
                const glm::vec3 d = p[t][planter.ankle(side)] - p[t - 1][planter.ankle(side)];
                worst = std::max(worst, glm::length(glm::vec2(d.x, d.z)));
            }
    return worst;
}

TEST(ExportBvh, FootSkateCleanupPlantsContacts) {
    const auto dir = test::scratchDir();
    const test::SyntheticCharacter c = test::bandaiLikeCharacter();
    const motion::Motion walk = test::walkingMotion(c, 90, 30.0f);
    const FootPlanter planter(c.skeleton);
    const FootFlags contact = planter.contacts(walk);
    ExportOptions o;
    o.footSkateCleanup = true;
    exportBvh(walk, dir / "clean.bvh", o);
    const motion::Motion clean = motion::readBvh(dir / "clean.bvh");
    int frames = 0;
    for (const auto& f : contact) frames += static_cast<int>(std::count(f.begin(), f.end(), true));
    const float before = contactSlide(walk, contact, planter), after = contactSlide(clean, contact, planter);
    std::printf("[foot cleanup] %d contact foot-frames of 180: ankle slide per frame %.3f cm before, %.4f cm after\n", frames, before,
                after);
    ASSERT_GT(frames, 0);
    EXPECT_LT(after, 0.05f);
    EXPECT_GT(before, after);
}

TEST(ExportGlb, MannequinOnOurJointsIsValid) {
    const auto dir = test::scratchDir();
    const character::SkinnedMesh mesh = test::bandaiMannequin();
    const motion::Motion m = threeClipTrack();
    exportGlb(mesh, nullptr, m, dir / "track.glb");
    ExportOptions o;
    o.units = LengthUnit::Centimetres;
    o.rootMotion = false;
    o.fps = 24.0f;
    o.footSkateCleanup = true;
    exportGlb(mesh, nullptr, m, dir / "track-cm-in-place.glb", o);
    EXPECT_GT(std::filesystem::file_size(dir / "track.glb"), 10000u);
    MOMASK_EXPECT_VALID_GLTF(dir / "track.glb");
    MOMASK_EXPECT_VALID_GLTF(dir / "track-cm-in-place.glb");
}

TEST(ExportGlb, UserCharacterThroughARigIsBakedAndValid) {
    const auto dir = test::scratchDir();
    const test::SyntheticCharacter source = test::bandaiLikeCharacter();
    const test::SyntheticCharacter cmu = test::cmuLikeCharacter();
    const character::SkinnedMesh mesh = character::buildCharacter(cmu.skeleton);
    std::vector<glm::vec3> rest;
    for (const glm::mat4& w : character::restWorld(mesh)) rest.push_back(glm::vec3(w[3]));
    const character::BodyRoleMap roles = character::guessBodyRoles(mesh.jointNames, mesh.jointParents, rest).roles;
    const character::CharacterRig rig(mesh, source.skeleton, source.standingPose,
                                      character::mapJointsByRole(roles, mesh.jointCount(), character::skeletonRoles(source.skeleton)));
    const motion::Motion m = threeClipTrack();

    // The baked motion on the character's own joints reproduces the rig's pose (scaled to the character's size).
    const motion::Motion baked = bakeCharacterMotion(mesh, rig, m);
    ASSERT_EQ(baked.jointCount(), mesh.jointCount());
    float worst = 0.0f;
    for (int t : {0, 50, 120, 239}) {
        const std::vector<glm::vec3> want = rig.jointPositions(motion::forwardKinematics(m, t));
        const motion::GlobalPose got = motion::forwardKinematics(baked, t);
        for (int j = 0; j < mesh.jointCount(); ++j) worst = std::max(worst, glm::distance(got.positions[j] * rig.scale(), want[j]));
    }
    std::printf("[bake] CMU-style character (scale %.3f): baked joint positions vs the rig's, max %.5f cm\n", rig.scale(), worst);
    EXPECT_LT(worst, 0.01f);

    exportGlb(mesh, &rig, m, dir / "cmu.glb");
    ExportOptions o;
    o.rootMotion = false;
    exportGlb(mesh, &rig, m, dir / "cmu-in-place.glb", o);
    MOMASK_EXPECT_VALID_GLTF(dir / "cmu.glb");
    MOMASK_EXPECT_VALID_GLTF(dir / "cmu-in-place.glb");
}

TEST(ExportGlb, CharacterMappingByNameRoundTripsTheGuess) {
    const test::SyntheticCharacter source = test::bandaiLikeCharacter();
    const character::SkinnedMesh cmu = character::buildCharacter(test::cmuLikeCharacter().skeleton);
    const std::vector<int> guessed = characterJointMapping(cmu, source.skeleton);
    const JointNameMap names = jointNameMap(cmu, source.skeleton, guessed);
    EXPECT_GE(names.size(), 15u);
    EXPECT_EQ(characterJointMapping(cmu, source.skeleton, names), guessed);
    EXPECT_THROW(characterJointMapping(cmu, source.skeleton, {{"NoSuchJoint", "Hips"}}), Error);
    // Our own mannequin: the reference is its bind pose, and the rig reproduces the motion exactly.
    const character::SkinnedMesh mannequin = character::buildCharacter(source.skeleton, source.standingPose);
    EXPECT_TRUE(sameJointLayout(mannequin, source.skeleton));
    const std::vector<glm::quat> reference = referencePose(source.skeleton, &mannequin);
    for (int j = 0; j < source.skeleton.jointCount(); ++j)
        EXPECT_GT(std::fabs(glm::dot(reference[j], source.standingPose[j])), 1.0f - 1e-5f) << j;
    const character::CharacterRig rig = makeCharacterRig(mannequin, source.skeleton, &mannequin);
    const motion::Motion walk = test::walkingMotion(source, 10, 30.0f);
    const motion::Motion baked = bakeCharacterMotion(mannequin, rig, walk);
    const features::PositionError e = features::comparePositions(walk, baked);
    EXPECT_LT(e.maxCm, 0.01) << "baking onto our own mannequin gives back the motion";
}

}  // namespace
}  // namespace momask::timeline
