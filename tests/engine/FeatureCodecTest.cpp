#include <gtest/gtest.h>

#include <cmath>

#include "SyntheticMotion.h"
#include "TestData.h"
#include "engine/features/FeatureCodec.h"
#include "engine/features/RoundTrip.h"
#include "engine/motion/Bvh.h"
#include "engine/motion/ForwardKinematics.h"
#include "engine/motion/Rotation.h"
#include "engine/util/Error.h"

using namespace momask;
using namespace momask::features;

namespace {

constexpr float kPi = 3.14159265358979f;

// The same motion, turned by `angle` about +Y around the world origin and moved by `shift`.
motion::Motion placed(const motion::Motion& m, float angle, const glm::vec3& shift) {
    motion::Motion out = m;
    const glm::quat turn = motion::quatAboutY(angle);
    for (int t = 0; t < m.frameCount(); ++t) {
        out.rootPosition(t) = turn * m.rootPosition(t) + shift;
        out.localRotation(t, 0) = turn * m.localRotation(t, 0);
    }
    return out;
}

// A walk that turns steadily through `turns` full circles while moving along its facing.
motion::Motion circlingWalk(const test::SyntheticCharacter& c, int frames, float fps, float turns) {
    motion::Motion walk = test::walkingMotion(c, frames, fps);
    motion::Motion out = walk;
    glm::vec3 position = walk.rootPosition(0);
    for (int t = 0; t < frames; ++t) {
        const float angle = 2.0f * kPi * turns * t / frames;
        const glm::quat turn = motion::quatAboutY(angle);
        out.localRotation(t, 0) = turn * walk.localRotation(t, 0);
        if (t > 0) position += turn * (walk.rootPosition(t) - walk.rootPosition(t - 1));
        out.rootPosition(t) = position;
    }
    return out;
}

motion::Motion standingStill(const test::SyntheticCharacter& c, int frames, float fps) {
    motion::Motion m(c.skeleton, frames, fps);
    for (int t = 0; t < frames; ++t) {
        for (int j = 0; j < m.jointCount(); ++j) m.localRotation(t, j) = c.standingPose[j];
        m.rootPosition(t) = {0.0f, c.hipsHeight, 0.0f};
    }
    return m;
}

double contactRatio(const FeatureRows& rows, int foot) {
    double n = 0;
    for (int t = 0; t < rows.frames; ++t) n += rows.row(t)[rows.layout.contactOffset() + foot];
    return n / rows.frames;
}

}  // namespace

TEST(FeatureCodec, LayoutOfTheModelSkeleton) {
    const FeatureCodec codec(test::bandaiLikeCharacter().skeleton);
    EXPECT_EQ(codec.layout().joints, 21);
    EXPECT_EQ(codec.layout().dim(), 260);
    EXPECT_EQ(codec.layout().essentialDim(), 130);
    EXPECT_EQ(codec.layout().positionOffset(), 130);
    EXPECT_EQ(codec.layout().velocityOffset(), 193);
    EXPECT_EQ(codec.layout().contactOffset(), 256);
    const motion::Skeleton& s = codec.skeleton();
    EXPECT_EQ(codec.feet().joints, (std::array<int, 4>{s.find("Foot_L"), s.find("Toes_L"), s.find("Foot_R"), s.find("Toes_R")}));
    EXPECT_EQ(codec.facingJoints(),
              (std::array<int, 4>{s.find("Shoulder_L"), s.find("Shoulder_R"), s.find("UpperLeg_L"), s.find("UpperLeg_R")}));
}

TEST(FeatureCodec, FindsCmuStyleJoints) {
    const FeatureCodec codec(test::cmuLikeCharacter().skeleton);
    const motion::Skeleton& s = codec.skeleton();
    EXPECT_EQ(codec.feet().joints,
              (std::array<int, 4>{s.find("LeftAnkle"), s.find("LeftToe"), s.find("RightAnkle"), s.find("RightToe")}));
    EXPECT_EQ(codec.facingJoints()[2], s.find("LeftHip"));
}

TEST(FeatureCodec, MissingJointIsNamed) {
    std::vector<motion::Joint> joints = test::bandaiLikeCharacter().skeleton.joints();
    for (motion::Joint& j : joints)
        if (j.name == "Toes_R") j.name = "Tip_R";
    try {
        FeatureCodec codec{motion::Skeleton(joints)};
        FAIL() << "expected an error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("right toe"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("Toes_R"), std::string::npos) << e.what();
    }
}

TEST(FeatureCodec, RoundTripWithAnchorIsExact) {
    const test::SyntheticCharacter c = test::bandaiLikeCharacter();
    const FeatureCodec codec(c.skeleton);
    const motion::Motion walks[] = {
        placed(test::walkingMotion(c, 150, 30.0f), 2.4f, {-310.0f, 3.0f, 452.0f}),
        circlingWalk(c, 400, 30.0f, 2.5f),   // heading passes +-pi several times
        placed(test::sinusoidMotion(c.skeleton, 120, 30.0f, 7, 80.0f), -1.0f, {50.0f, 0.0f, -20.0f}),
        test::wavingMotion(c, 2, 30.0f),    // the shortest motion the codec takes
    };
    for (const motion::Motion& m : walks) {
        FeatureAnchor anchor;
        const FeatureRows rows = codec.encode(m, &anchor);
        ASSERT_EQ(rows.frames, m.frameCount());
        ASSERT_EQ(rows.values.size(), static_cast<size_t>(m.frameCount()) * 260);
        const motion::Motion back = codec.decode(rows, m.fps(), &anchor);
        EXPECT_EQ(back.fps(), m.fps());
        const PositionError e = comparePositions(m, back);
        EXPECT_LT(e.maxCm, 2e-3) << "frame " << e.worstFrame << " joint " << e.worstJoint;
        EXPECT_LT(e.meanCm, 5e-4);
    }
}

TEST(FeatureCodec, WithoutAnchorTheMotionIsCanonical) {
    const test::SyntheticCharacter c = test::bandaiLikeCharacter();
    const FeatureCodec codec(c.skeleton);
    const motion::Motion walk = test::walkingMotion(c, 90, 30.0f);
    const motion::Motion m = placed(walk, 1.3f, {100.0f, 7.5f, -40.0f});
    FeatureAnchor unshifted, anchor;
    codec.encode(walk, &unshifted);
    const FeatureRows rows = codec.encode(m, &anchor);
    EXPECT_NEAR(anchor.rootX, m.rootPosition(0).x, 1e-4f);
    EXPECT_NEAR(anchor.rootZ, m.rootPosition(0).z, 1e-4f);
    EXPECT_NEAR(anchor.floorHeight, unshifted.floorHeight + 7.5f, 1e-4f);
    EXPECT_NEAR(anchor.heading, unshifted.heading + 1.3f, 1e-4f);

    const motion::Motion canonical = codec.decode(rows, 30.0f);
    EXPECT_NEAR(canonical.rootPosition(0).x, 0.0f, 1e-5f);
    EXPECT_NEAR(canonical.rootPosition(0).z, 0.0f, 1e-5f);
    FeatureAnchor again;
    const FeatureRows reencoded = codec.encode(canonical, &again);
    EXPECT_NEAR(again.rootX, 0.0f, 1e-5f);
    EXPECT_NEAR(again.rootZ, 0.0f, 1e-5f);
    EXPECT_NEAR(again.heading, 0.0f, 1e-5f);
    EXPECT_NEAR(again.floorHeight, 0.0f, 1e-4f);
    for (size_t i = 0; i < rows.values.size(); ++i) ASSERT_NEAR(reencoded.values[i], rows.values[i], 2e-4f) << "value " << i;

    // The canonical motion is the source moved by the inverse anchor placement.
    const motion::Motion expected =
        placed(placed(m, 0.0f, {-anchor.rootX, -anchor.floorHeight, -anchor.rootZ}), -anchor.heading, glm::vec3(0.0f));
    EXPECT_LT(comparePositions(expected, canonical).maxCm, 2e-3);
}

TEST(FeatureCodec, FeaturesDoNotDependOnPlacement) {
    const test::SyntheticCharacter c = test::bandaiLikeCharacter();
    const FeatureCodec codec(c.skeleton);
    const motion::Motion m = test::walkingMotion(c, 60, 30.0f);
    const FeatureRows a = codec.encode(m);
    const FeatureRows b = codec.encode(placed(m, -2.0f, {35.0f, 12.0f, 800.0f}));
    for (size_t i = 0; i < a.values.size(); ++i) ASSERT_NEAR(a.values[i], b.values[i], 2e-4f) << "value " << i;
}

TEST(FeatureCodec, DimsMeanWhatTheLayoutSays) {
    const test::SyntheticCharacter c = test::bandaiLikeCharacter();
    const FeatureCodec codec(c.skeleton);
    const FeatureLayout lay = codec.layout();
    const float fps = 30.0f;
    // Walks along +Z at 120 cm/s, turned to walk along +X (facing +X) — in its heading frame it still walks +Z.
    const motion::Motion m = placed(test::walkingMotion(c, 90, fps), kPi / 2, glm::vec3(0.0f));
    FeatureAnchor anchor;
    const FeatureRows rows = codec.encode(m, &anchor);
    EXPECT_NEAR(anchor.heading, kPi / 2, 0.05f);
    const auto positions = motion::jointPositions(m);
    const int T = rows.frames;
    double forward = 0, sideways = 0;
    for (int t = 0; t < T; ++t) {
        const float* r = rows.row(t);
        forward += r[2];
        sideways += r[1];
        EXPECT_NEAR(r[0], 0.0f, 0.02f);
        EXPECT_NEAR(r[3], positions[t][0].y - anchor.floorHeight, 1e-4f);
        // The root's own position entry is (0, height, 0).
        EXPECT_NEAR(r[lay.positionOffset() + 0], 0.0f, 1e-4f);
        EXPECT_NEAR(r[lay.positionOffset() + 1], r[3], 1e-4f);
        EXPECT_NEAR(r[lay.positionOffset() + 2], 0.0f, 1e-4f);
        // Head height above the floor is preserved by the heading rotation.
        EXPECT_NEAR(r[lay.positionOffset() + 3 * 4 + 1], positions[t][4].y - anchor.floorHeight, 1e-3f);
        const int v = std::min(t, T - 2);
        for (int d = 0; d < 3 * lay.joints; ++d)
            ASSERT_NEAR(r[lay.velocityOffset() + d], rows.row(v + 1)[lay.positionOffset() + d] - rows.row(v)[lay.positionOffset() + d],
                        1e-4f);
    }
    EXPECT_NEAR(forward / T, 120.0f / fps, 0.05f);
    EXPECT_NEAR(sideways / T, 0.0f, 0.1f);
    // The last row repeats the velocities of the one before.
    for (int d : {0, 1, 2, lay.velocityOffset(), lay.velocityOffset() + 40})
        EXPECT_EQ(rows.row(T - 1)[d], rows.row(T - 2)[d]) << "dim " << d;
}

TEST(FeatureCodec, AngularVelocityHasTheReferenceSign) {
    const test::SyntheticCharacter c = test::bandaiLikeCharacter();
    const FeatureCodec codec(c.skeleton);
    // Turning towards +X (the character's left) is positive about +Y; dim 0 is then negative.
    // (The walk's pelvis yaws +-5 degrees per stride, so single frames wobble; a second averages it.)
    const int frames = 120;
    const FeatureRows rows = codec.encode(circlingWalk(c, frames, 30.0f, 0.5f));
    double sum = 0;
    for (int t = 30; t < 90; ++t) sum += rows.row(t)[0];
    EXPECT_NEAR(sum, -60 * kPi / frames, 0.02);
}

TEST(FeatureCodec, FacingIsSmoothedWithSigmaFiveFramesTruncatedAtTwenty) {
    const test::SyntheticCharacter c = test::bandaiLikeCharacter();
    const FeatureCodec codec(c.skeleton);
    // Stands facing +Z, then from frame 60 on faces +X: the smoothed forward vector is
    // (p, 1 - p) with p the Gaussian weight of frames >= 60, so facing = atan2(p, 1 - p).
    motion::Motion m = standingStill(c, 120, 30.0f);
    for (int t = 60; t < 120; ++t) m.localRotation(t, 0) = motion::quatAboutY(kPi / 2) * m.localRotation(t, 0);
    FeatureAnchor anchor;
    const FeatureRows rows = codec.encode(m, &anchor);
    std::vector<double> facing(120, 0.0);   // relative to frame 0, from the angular velocities
    for (int t = 1; t < 120; ++t) facing[t] = facing[t - 1] - rows.row(t - 1)[0];
    auto degrees = [&](int t) { return facing[t] * 180.0 / kPi; };
    auto expected = [](int t) {   // continuous approximation of the discrete Gaussian, in degrees
        const double p = 0.5 * std::erfc(-(t - 59.5) / (5.0 * std::sqrt(2.0)));
        return std::atan2(p, 1.0 - p) * 180.0 / kPi;
    };
    for (int t : {52, 56, 58, 60, 62, 64, 68}) EXPECT_NEAR(degrees(t), expected(t), 1.0) << "frame " << t;
    EXPECT_NEAR(degrees(39), 0.0, 1e-4) << "frame 60 is 21 frames away: outside the window";
    EXPECT_GT(degrees(40), 0.0) << "frame 60 is 20 frames away: inside the window";
    EXPECT_NEAR(degrees(80), 90.0, 1e-3);
}

TEST(FeatureCodec, RotationsAreGlobalOrientationsInTheHeadingFrame) {
    const test::SyntheticCharacter c = test::bandaiLikeCharacter();
    const FeatureCodec codec(c.skeleton);
    const motion::Motion standing = standingStill(c, 20, 30.0f);
    const motion::GlobalPose pose = motion::forwardKinematics(standing, 0);
    const FeatureRows a = codec.encode(standing);
    const FeatureRows b = codec.encode(placed(standing, 0.9f, {3.0f, 0.0f, 4.0f}));
    for (int j = 0; j < standing.jointCount(); ++j) {
        const motion::Rotation6D expected = motion::rotation6DFromQuat(pose.orientations[j]);
        for (int k = 0; k < 6; ++k) {
            EXPECT_NEAR(a.row(5)[4 + 6 * j + k], expected.v[k], 1e-5f) << "joint " << j;
            EXPECT_NEAR(b.row(5)[4 + 6 * j + k], expected.v[k], 1e-5f) << "joint " << j;
        }
    }
    // A character standing still has both feet planted all the time.
    for (int f = 0; f < 4; ++f) EXPECT_EQ(contactRatio(a, f), 1.0) << "foot " << f;
}

TEST(FeatureCodec, ContactNeedsALowAndSlowFoot) {
    const test::SyntheticCharacter c = test::bandaiLikeCharacter();
    const FeatureCodec codec(c.skeleton);
    const int leftThigh = c.limbs.upperLeg[0];
    for (float fps : {30.0f, 60.0f}) {
        const int frames = static_cast<int>(fps);
        // Stands still, except that the left thigh is raised 50 degrees in the middle third.
        motion::Motion lifting = standingStill(c, frames, fps);
        const glm::quat thigh = motion::forwardKinematics(lifting, 0).orientations[leftThigh];
        for (int t = frames / 3; t < 2 * frames / 3; ++t)
            lifting.localRotation(t, leftThigh) =
                c.standingPose[leftThigh] * glm::inverse(thigh) * glm::angleAxis(0.87f, glm::vec3(1, 0, 0)) * thigh;
        const FeatureRows rows = codec.encode(lifting);
        const int held = frames / 2;
        EXPECT_EQ(rows.row(held)[256], 0.0f) << "raised left ankle, " << fps << " fps";
        EXPECT_EQ(rows.row(held)[257], 0.0f) << "raised left toe, " << fps << " fps";
        EXPECT_EQ(rows.row(held)[258], 1.0f) << "planted right ankle, " << fps << " fps";
        EXPECT_EQ(rows.row(held)[259], 1.0f) << "planted right toe, " << fps << " fps";
        EXPECT_EQ(rows.row(2)[256], 1.0f) << "left ankle before the lift, " << fps << " fps";

        // Gliding over the floor: the speed limit is in cm/s, whatever the frame rate.
        const float limit = kContactSpeed * 30.0f;   // cm/s
        for (float factor : {0.5f, 1.5f}) {
            motion::Motion gliding = standingStill(c, frames, fps);
            for (int t = 0; t < frames; ++t) gliding.rootPosition(t).z += factor * limit * t / fps;
            EXPECT_EQ(contactRatio(codec.encode(gliding), 1), factor < 1.0f ? 1.0 : 0.0) << factor << " x limit, " << fps << " fps";
        }
    }
}

TEST(FeatureCodec, BandaiWalksHaveRealisticContactRatios) {
    MOMASK_REQUIRE_MOCAP(mocap);
    const auto data = mocap / "bandai-namco";
    for (const char* clip : {"dataset-2/data/dataset-2_walk_normal_001.bvh", "dataset-2/data/dataset-2_walk_feminine_005.bvh",
                             "dataset-2/data/dataset-2_walk_elderly_010.bvh", "dataset-1/data/dataset-1_walk_normal_001.bvh"}) {
        const motion::Motion m = motion::readBvh(data / clip);
        const FeatureCodec codec(m.skeleton());
        const FeatureRows rows = codec.encode(m);
        for (int side = 0; side < 2; ++side) {
            double inContact = 0;
            for (int t = 0; t < rows.frames; ++t)
                inContact += std::max(rows.row(t)[256 + 2 * side], rows.row(t)[257 + 2 * side]);
            const double ratio = inContact / rows.frames;
            std::printf("%s %s foot in contact %.3f\n", clip, side == 0 ? "left" : "right", ratio);
            EXPECT_GT(ratio, 0.5) << clip;
            EXPECT_LT(ratio, 0.7) << clip;
        }
    }
}

TEST(FeatureCodec, RejectsMismatchedInput) {
    const test::SyntheticCharacter c = test::bandaiLikeCharacter();
    const FeatureCodec codec(c.skeleton);
    EXPECT_THROW(codec.encode(test::walkingMotion(c, 1, 30.0f)), Error);
    const test::SyntheticCharacter cmu = test::cmuLikeCharacter();
    EXPECT_THROW(codec.encode(test::walkingMotion(cmu, 10, 30.0f)), Error);
    FeatureRows rows = codec.encode(test::walkingMotion(c, 10, 30.0f));
    rows.values.pop_back();
    EXPECT_THROW(codec.decode(rows, 30.0f), Error);
    rows.layout.joints = 20;
    EXPECT_THROW(codec.decode(rows, 30.0f), Error);
}
