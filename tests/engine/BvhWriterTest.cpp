// BVH writer: layout, round trips through the reader, continuous Euler angles, atomic writes.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <sstream>

#include <gtest/gtest.h>

#include "SyntheticMotion.h"
#include "TestData.h"
#include "engine/motion/Bvh.h"
#include "engine/motion/ForwardKinematics.h"
#include "engine/util/Error.h"

using namespace momask;
using motion::Motion;

namespace {

void expectRoundTrip(const Motion& m) {
    const Motion back = motion::parseBvh(motion::formatBvh(m));
    ASSERT_EQ(back.jointCount(), m.jointCount());
    ASSERT_EQ(back.frameCount(), m.frameCount());
    EXPECT_FLOAT_EQ(back.fps(), m.fps());
    EXPECT_TRUE(back.skeleton().sameAs(m.skeleton(), 1e-5f));
    for (int j = 0; j < m.jointCount(); ++j) {
        const motion::Joint &a = m.skeleton().joint(j), &b = back.skeleton().joint(j);
        EXPECT_EQ(a.rotationOrder, b.rotationOrder) << a.name;
        ASSERT_EQ(a.endSite.has_value(), b.endSite.has_value()) << a.name;
        if (a.endSite) {
            EXPECT_LT(glm::length(*a.endSite - *b.endSite), 1e-5f) << a.name;
        }
    }
    const auto pa = motion::jointPositions(m), pb = motion::jointPositions(back);
    float worst = 0.0f, worstRotation = 0.0f;
    for (int t = 0; t < m.frameCount(); ++t)
        for (int j = 0; j < m.jointCount(); ++j) {
            worst = std::max(worst, glm::length(pa[t][j] - pb[t][j]));
            worstRotation = std::max(worstRotation, 1.0f - std::abs(glm::dot(m.localRotation(t, j), back.localRotation(t, j))));
        }
    EXPECT_LT(worst, 1e-3f);   // cm
    EXPECT_LT(worstRotation, 1e-6f);
}

// The rotation values of one joint's channels in every row of a written file: [frames][3].
std::vector<glm::vec3> writtenAngles(const std::string& text, int firstValue) {
    std::vector<glm::vec3> out;
    std::istringstream in(text.substr(text.find("Frame Time:")));
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
        std::istringstream row(line);
        std::vector<float> v{std::istream_iterator<float>(row), std::istream_iterator<float>()};
        out.emplace_back(v[firstValue], v[firstValue + 1], v[firstValue + 2]);
    }
    return out;
}

}  // namespace

TEST(BvhWriter, BlenderStyleLayout) {
    const test::SyntheticCharacter c = test::bandaiLikeCharacter();
    const std::string text = motion::formatBvh(test::walkingMotion(c, 3, 30.0f));
    EXPECT_EQ(text.rfind("HIERARCHY\nROOT Hips\n{\n\tOFFSET 0.000000 90.000000 0.000000\n"
                         "\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n\tJOINT Spine\n\t{\n",
                         0),
              0u)
        << text.substr(0, 300);
    EXPECT_NE(text.find("\t\t\t\t\tEnd Site\n\t\t\t\t\t{\n\t\t\t\t\t\tOFFSET 10.000000 0.000000 0.000000\n\t\t\t\t\t}\n"), std::string::npos);
    EXPECT_NE(text.find("\t\tCHANNELS 3 Zrotation Xrotation Yrotation\n"), std::string::npos);
    EXPECT_NE(text.find("}\nMOTION\nFrames: 3\nFrame Time: 0.0333333333\n"), std::string::npos);
    EXPECT_EQ(std::count(text.begin(), text.end(), '{'), std::count(text.begin(), text.end(), '}'));
    EXPECT_EQ(text.back(), '\n');
}

TEST(BvhWriter, RoundTripsBandaiLikeWalking) {
    expectRoundTrip(test::walkingMotion(test::bandaiLikeCharacter(), 60, 30.0f));
}

TEST(BvhWriter, RoundTripsMixedRotationOrdersAndLargeRotations) {
    const test::SyntheticCharacter c = test::cmuLikeCharacter();   // ZYX body, ZXY arms
    expectRoundTrip(test::sinusoidMotion(c.skeleton, 50, 120.0f, 11, 170.0f));
    expectRoundTrip(test::wavingMotion(c, 20, 24.0f));
}

TEST(BvhWriter, RoundTripsEveryRotationOrder) {
    test::SyntheticCharacter c = test::cmuLikeCharacter();
    const std::string orders[] = {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"};
    for (int j = 0; j < c.skeleton.jointCount(); ++j) c.skeleton.setRotationOrder(j, orders[j % 6]);
    expectRoundTrip(test::sinusoidMotion(c.skeleton, 30, 30.0f, 5, 120.0f));
}

TEST(BvhWriter, EulerAnglesStayContinuousThroughFullTurns) {
    test::SyntheticCharacter c = test::cmuLikeCharacter();
    Motion m(c.skeleton, 76, 30.0f);
    // Two full turns about Y (the middle axis of the root's ZYX order, where a plain decomposition
    // flips at +-90 degrees), 9.7 degrees a frame (never exactly at the gimbal lock).
    for (int t = 0; t < m.frameCount(); ++t) m.localRotation(t, 0) = glm::angleAxis(glm::radians(9.7f * t), glm::vec3(0, 1, 0));
    const std::string text = motion::formatBvh(m);
    const auto angles = writtenAngles(text, 3);   // root: 3 positions, then ZYX rotations
    ASSERT_EQ(angles.size(), 76u);
    for (size_t t = 1; t < angles.size(); ++t)
        for (int k = 0; k < 3; ++k) EXPECT_LT(std::abs(angles[t][k] - angles[t - 1][k]), 11.0f) << t;
    EXPECT_NEAR(angles.back()[1], 9.7f * 75, 1e-3f);
    expectRoundTrip(m);
}

TEST(BvhWriter, WritesAtomically) {
    const std::filesystem::path dir = test::scratchDir();
    const std::filesystem::path path = dir / "walk.bvh";
    std::ofstream(path) << "old contents";
    const Motion m = test::walkingMotion(test::bandaiLikeCharacter(), 10, 30.0f);
    motion::writeBvh(m, path);
    EXPECT_FALSE(std::filesystem::exists(path.string() + ".tmp"));
    EXPECT_EQ(motion::readBvh(path).frameCount(), 10);
    std::ifstream in(path);
    EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), motion::formatBvh(m));
}

TEST(BvhWriter, UnwritablePathThrowsNamingIt) {
    const std::filesystem::path path = test::scratchDir() / "no-such-folder" / "walk.bvh";
    try {
        motion::writeBvh(test::walkingMotion(test::bandaiLikeCharacter(), 2, 30.0f), path);
        FAIL() << "writing into a missing folder must fail";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
    }
}
