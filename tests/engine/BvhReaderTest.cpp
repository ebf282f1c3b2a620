// BVH reader: channel orders, whitespace variants, position channels, carrier-root folding, speed.
#include <algorithm>
#include <string>

#include <gtest/gtest.h>

#include "SyntheticMotion.h"
#include "engine/motion/Bvh.h"
#include "engine/motion/ForwardKinematics.h"
#include "engine/motion/Rotation.h"

using namespace momask;
using motion::Motion;

namespace {

// The rotation of BVH channels listed in `order` with these angles (degrees), built independently
// of the reader: v' = R_first * R_second * R_third * v.
glm::quat expectedRotation(const std::string& order, const glm::vec3& degrees) {
    glm::quat q(1, 0, 0, 0);
    for (int i = 0; i < 3; ++i) {
        const glm::vec3 axis(order[i] == 'X', order[i] == 'Y', order[i] == 'Z');
        q = q * glm::angleAxis(glm::radians(degrees[i]), axis);
    }
    return q;
}

float rotationError(const glm::quat& a, const glm::quat& b) { return 1.0f - std::abs(glm::dot(a, b)); }

// Root Hips with two children: Spine (given channels, End Site) and a 3-channel Leg at rest.
std::string twoJointBvh(const std::string& rootChannels, const std::string& rootValues, const std::string& childChannels,
                        const std::string& childValues) {
    return "HIERARCHY\nROOT Hips\n{\n  OFFSET 1 2 3\n  CHANNELS " + rootChannels + "\n  JOINT Spine\n  {\n"
           "    OFFSET 0 10 0\n    CHANNELS " + childChannels + "\n    End Site\n    {\n      OFFSET 0 5 0\n    }\n  }\n"
           "  JOINT Leg\n  {\n    OFFSET 0 -40 0\n    CHANNELS 3 Zrotation Xrotation Yrotation\n  }\n}\n"
           "MOTION\nFrames: 1\nFrame Time: 0.0333333\n" + rootValues + " " + childValues + " 0 0 0\n";
}

// A Bandai Namco style file for `m`: a carrier root joint_Root (placed at `carrierPosition`, turned by
// `carrierDegrees` ZXY), and every joint with 6 channels "Xposition Yposition Zposition Zrotation
// Xrotation Yrotation", non-root positions equal to the OFFSET; closing braces run together ("}}}").
std::string bandaiStyleBvh(const Motion& m, const glm::vec3& carrierPosition = glm::vec3(0.0f),
                           const glm::vec3& carrierDegrees = glm::vec3(0.0f)) {
    const motion::Skeleton& s = m.skeleton();
    const std::string six = "CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n";
    auto vec = [](const glm::vec3& v) { return std::to_string(v.x) + " " + std::to_string(v.y) + " " + std::to_string(v.z); };
    std::string text = "HIERARCHY\nROOT joint_Root\n{\nOFFSET 0 0 0\n" + six;
    std::vector<int> open;
    for (int j = 0; j < s.jointCount(); ++j) {
        while (!open.empty() && open.back() != s.parent(j)) {
            text += "}\n";
            open.pop_back();
        }
        text += "JOINT " + s.joint(j).name + "\n{\nOFFSET " + vec(s.joint(j).offset) + "\n" + six;
        if (s.joint(j).endSite) text += "End Site\n{\nOFFSET " + vec(*s.joint(j).endSite) + "\n}\n";
        open.push_back(j);
    }
    text += std::string(open.size() + 1, '}');
    text += "\nMOTION\nFrames: " + std::to_string(m.frameCount()) + "\nFrame Time: 0.0333333\n";
    // The carrier's inverse is folded into the Hips channels so that the composed root is m's root.
    const glm::quat carrier = expectedRotation("ZXY", carrierDegrees);
    for (int t = 0; t < m.frameCount(); ++t) {
        std::string row = vec(carrierPosition) + " " + vec(carrierDegrees);
        for (int j = 0; j < s.jointCount(); ++j) {
            glm::vec3 position = s.joint(j).offset;
            glm::quat rotation = m.localRotation(t, j);
            if (j == 0) {
                position = glm::inverse(carrier) * (m.rootPosition(t) - carrierPosition);
                rotation = glm::inverse(carrier) * rotation;
            }
            row += " " + vec(position) + " " + vec(motion::eulerDegreesFromQuat("ZXY", rotation));
        }
        text += row + "\n";
    }
    return text;
}

void expectSamePositions(const Motion& a, const Motion& b, float tolerance) {
    ASSERT_EQ(a.frameCount(), b.frameCount());
    ASSERT_EQ(a.jointCount(), b.jointCount());
    const auto pa = motion::jointPositions(a), pb = motion::jointPositions(b);
    float worst = 0.0f;
    for (int t = 0; t < a.frameCount(); ++t)
        for (int j = 0; j < a.jointCount(); ++j) worst = std::max(worst, glm::length(pa[t][j] - pb[t][j]));
    EXPECT_LT(worst, tolerance);
}

// The same skeleton and exactly the same values.
void expectSameMotion(const Motion& a, const Motion& b) {
    EXPECT_TRUE(a.skeleton().sameAs(b.skeleton(), 0.0f));
    ASSERT_EQ(a.frameCount(), b.frameCount());
    for (int t = 0; t < a.frameCount(); ++t) {
        EXPECT_EQ(a.rootPosition(t), b.rootPosition(t));
        for (int j = 0; j < a.jointCount(); ++j) EXPECT_EQ(a.localRotation(t, j), b.localRotation(t, j));
    }
}

}  // namespace

TEST(BvhReader, EveryRotationChannelOrderOnEveryJoint) {
    const glm::vec3 root(30.0f, -50.0f, 70.0f), child(-20.0f, 40.0f, 110.0f);
    for (const std::string order : {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"}) {
        std::string channels;
        for (char axis : order) channels += std::string(" ") + axis + "rotation";
        auto values = [](const glm::vec3& v) { return std::to_string(v.x) + " " + std::to_string(v.y) + " " + std::to_string(v.z); };
        const Motion m = motion::parseBvh(
            twoJointBvh("6 Xposition Yposition Zposition" + channels, "4 5 6 " + values(root), "3" + channels, values(child)));
        EXPECT_EQ(m.skeleton().joint(0).rotationOrder, order);
        EXPECT_EQ(m.skeleton().joint(1).rotationOrder, order);
        EXPECT_LT(rotationError(m.localRotation(0, 0), expectedRotation(order, root)), 1e-6f) << order;
        EXPECT_LT(rotationError(m.localRotation(0, 1), expectedRotation(order, child)), 1e-6f) << order;
    }
}

TEST(BvhReader, InterleavedPositionAndRotationChannels) {
    const Motion m = motion::parseBvh(twoJointBvh("6 Zrotation Xposition Yrotation Zposition Xrotation Yposition",
                                                  "90 4 0 6 0 5", "3 Xrotation Yrotation Zrotation", "0 0 0"));
    EXPECT_EQ(m.skeleton().joint(0).rotationOrder, "ZYX");
    EXPECT_NEAR(glm::length(m.rootPosition(0) - glm::vec3(4, 5, 6)), 0.0f, 1e-6f);
    EXPECT_LT(rotationError(m.localRotation(0, 0), expectedRotation("ZYX", {90, 0, 0})), 1e-6f);
}

TEST(BvhReader, RotationOnlyRootStaysAtItsOffset) {
    const Motion m = motion::parseBvh(twoJointBvh("3 Zrotation Xrotation Yrotation", "0 0 45", "3 Zrotation Xrotation Yrotation", "0 0 0"));
    EXPECT_NEAR(glm::length(m.rootPosition(0) - glm::vec3(1, 2, 3)), 0.0f, 1e-6f);
    EXPECT_LT(rotationError(m.localRotation(0, 0), expectedRotation("Y", {45, 0, 0})), 1e-6f);
}

TEST(BvhReader, HierarchyEndSitesAndFrameRate) {
    const Motion m = motion::parseBvh(twoJointBvh("6 Xposition Yposition Zposition Zrotation Xrotation Yrotation",
                                                  "7 8 9 0 0 0", "3 Zrotation Xrotation Yrotation", "0 0 0"));
    ASSERT_EQ(m.jointCount(), 3);
    EXPECT_EQ(m.skeleton().joint(0).name, "Hips");
    EXPECT_EQ(m.skeleton().joint(1).name, "Spine");
    EXPECT_EQ(m.skeleton().joint(2).name, "Leg");
    EXPECT_EQ(m.skeleton().parent(1), 0);
    EXPECT_EQ(m.skeleton().parent(2), 0);
    EXPECT_FALSE(m.skeleton().joint(2).endSite.has_value());
    EXPECT_EQ(m.skeleton().joint(1).offset, glm::vec3(0, 10, 0));
    ASSERT_TRUE(m.skeleton().joint(1).endSite.has_value());
    EXPECT_EQ(*m.skeleton().joint(1).endSite, glm::vec3(0, 5, 0));
    EXPECT_FALSE(m.skeleton().joint(0).endSite.has_value());
    EXPECT_EQ(m.rootPosition(0), glm::vec3(7, 8, 9));   // position channels replace the root OFFSET
    EXPECT_EQ(m.fps(), 30.0f);
}

TEST(BvhReader, FrameTimeGivesWholeFrameRatesWhenClose) {
    const std::string base = twoJointBvh("3 Zrotation Xrotation Yrotation", "0 0 0", "3 Zrotation Xrotation Yrotation", "0 0 0");
    auto fpsFor = [&](const std::string& frameTime) {
        std::string text = base;
        text.replace(text.find("0.0333333"), 9, frameTime);
        return motion::parseBvh(text).fps();
    };
    EXPECT_EQ(fpsFor(".0083333"), 120.0f);   // the CMU files
    EXPECT_EQ(fpsFor("0.04"), 25.0f);
    EXPECT_NEAR(fpsFor("0.015"), 66.6667f, 1e-3f);
}

TEST(BvhReader, NumberSpellings) {
    // Leading '+', leading '.', trailing '.', exponents, and values too small for a float (read as 0).
    const Motion m = motion::parseBvh(twoJointBvh("6 Xposition Yposition Zposition Zrotation Xrotation Yrotation",
                                                  "+1.5 .25 2. 1E1 -0 1e-50", "3 Zrotation Xrotation Yrotation", "1.5e-05 0 0"));
    EXPECT_EQ(m.rootPosition(0), glm::vec3(1.5f, 0.25f, 2.0f));
    EXPECT_LT(rotationError(m.localRotation(0, 0), expectedRotation("ZXY", {10, 0, 0})), 1e-7f);
}

TEST(BvhReader, CrlfTabsAndTrailingSpacesReadLikePlainText) {
    const test::SyntheticCharacter c = test::cmuLikeCharacter();
    const Motion source = test::sinusoidMotion(c.skeleton, 20, 30.0f, 3);
    const std::string plain = motion::formatBvh(source);
    std::string messy;
    for (char ch : plain) {
        if (ch == '\n') messy += " \t\r\n";
        else if (ch == ' ') messy += "\t  ";
        else messy += ch;
    }
    expectSameMotion(motion::parseBvh(plain), motion::parseBvh(messy));
}

// Issue 16: a UTF-8 byte order mark gave "expected 'HIERARCHY' ..., got '\xEF\xBB\xBFHIERARCHY'", and
// lines ended by a lone "\r" gave "expected the end of the 'Frame Time:' line, got '0'".
TEST(BvhReader, AByteOrderMarkAndCrOnlyLineEndingsReadLikePlainText) {
    const test::SyntheticCharacter c = test::cmuLikeCharacter();
    const std::string plain = motion::formatBvh(test::sinusoidMotion(c.skeleton, 20, 30.0f, 3));
    std::string crOnly = plain, crlf;
    std::replace(crOnly.begin(), crOnly.end(), '\n', '\r');
    for (char ch : plain) crlf += ch == '\n' ? std::string("\r\n") : std::string(1, ch);
    const Motion a = motion::parseBvh(plain);
    for (const std::string& text : {"\xEF\xBB\xBF" + plain, crOnly, "\xEF\xBB\xBF" + crOnly, crlf}) {
        SCOPED_TRACE(text.substr(0, 12));
        expectSameMotion(a, motion::parseBvh(text));
    }
}

TEST(BvhReader, ConstantNonRootPositionChannelsReplaceTheOffset) {
    // Spine's OFFSET says 10 up, its channels say 12 up: the channels win (Bandai files carry both).
    const Motion m = motion::parseBvh(twoJointBvh("6 Xposition Yposition Zposition Zrotation Xrotation Yrotation", "0 0 0 0 0 0",
                                                  "6 Xposition Yposition Zposition Zrotation Xrotation Yrotation", "0 12 0 0 0 0"));
    EXPECT_EQ(m.skeleton().joint(1).offset, glm::vec3(0, 12, 0));
}

TEST(BvhReader, BandaiStyleCarrierRootIsFoldedIntoHips) {
    const test::SyntheticCharacter c = test::bandaiLikeCharacter();
    const Motion walk = test::walkingMotion(c, 40, 30.0f);
    // A carrier that is both moved and turned: the folded motion must still put every joint in place.
    const Motion m = motion::parseBvh(bandaiStyleBvh(walk, {3.0f, 0.0f, -40.0f}, {0.0f, 0.0f, 30.0f}));
    ASSERT_EQ(m.jointCount(), 21);
    EXPECT_EQ(m.skeleton().joint(0).name, "Hips");
    EXPECT_EQ(m.skeleton().joint(0).rotationOrder, "ZXY");
    EXPECT_TRUE(m.skeleton().joint(4).endSite.has_value());
    for (int j = 1; j < m.jointCount(); ++j) EXPECT_LT(glm::length(m.skeleton().joint(j).offset - c.skeleton.joint(j).offset), 1e-5f);
    expectSamePositions(m, walk, 1e-3f);
}

TEST(BvhReader, FoldComposesCarrierAndChildChannels) {
    // joint_Root at (10, 0, 0) turned 90 degrees about Y; Hips 5 along the carrier's local X and turned 90 about X.
    const std::string text =
        "HIERARCHY\nROOT joint_Root\n{\nOFFSET 0 0 0\nCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
        "JOINT Hips\n{\nOFFSET 0 0 0\nCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
        "End Site\n{\nOFFSET 0 1 0\n}\n}\n}\nMOTION\nFrames: 1\nFrame Time: 0.0333333\n10 0 0 0 0 90 5 0 0 0 90 0\n";
    const Motion m = motion::parseBvh(text);
    ASSERT_EQ(m.jointCount(), 1);
    EXPECT_EQ(m.skeleton().joint(0).name, "Hips");
    // P = P_c + R_c * P_h = (10, 0, 0) + Ry(90) * (5, 0, 0) = (10, 0, -5).
    EXPECT_LT(glm::length(m.rootPosition(0) - glm::vec3(10, 0, -5)), 1e-5f);
    const glm::quat expected = glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 1, 0)) * glm::angleAxis(glm::radians(90.0f), glm::vec3(1, 0, 0));
    EXPECT_LT(rotationError(m.localRotation(0, 0), expected), 1e-6f);
}

TEST(BvhReader, ReadsBackFiveHundredBandaiFramesItsWriterMade) {
    // Speed is `momask bench bvh FILE` (docs/BENCHMARKS.md), not a timed test.
    const test::SyntheticCharacter c = test::bandaiLikeCharacter();
    const motion::Motion walk = test::walkingMotion(c, 500, 30.0f);
    const Motion m = motion::parseBvh(bandaiStyleBvh(walk));
    ASSERT_EQ(m.frameCount(), 500);
    expectSamePositions(m, walk, 1e-3f);
}
