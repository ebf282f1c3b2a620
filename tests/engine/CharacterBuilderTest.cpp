// The default character: a closed, outward-facing, smoothly skinned mannequin of the right size.
#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "SyntheticMotion.h"
#include "Mannequin.h"
#include "TestData.h"
#include "engine/character/CharacterBuilder.h"
#include "engine/motion/ForwardKinematics.h"
#include "engine/util/Error.h"

using namespace momask;
using character::SkinnedMesh;

namespace {

int dominantJoint(const SkinnedMesh& m, size_t v) {
    int best = 0;
    for (int k = 1; k < 4; ++k)
        if (m.weights[v][k] > m.weights[v][best]) best = k;
    return m.joints[v][best];
}

std::pair<glm::vec3, glm::vec3> bounds(const std::vector<glm::vec3>& points) {
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (const glm::vec3& p : points) lo = glm::min(lo, p), hi = glm::max(hi, p);
    return {lo, hi};
}

// World transforms of a motion frame, as the renderer would build them.
std::vector<glm::mat4> poseMatrices(const motion::Motion& m, int frame) {
    const motion::GlobalPose pose = motion::forwardKinematics(m, frame);
    std::vector<glm::mat4> out(m.jointCount());
    for (int j = 0; j < m.jointCount(); ++j) out[j] = glm::translate(glm::mat4(1.0f), pose.positions[j]) * glm::mat4_cast(pose.orientations[j]);
    return out;
}

}  // namespace

TEST(CharacterBuilder, BandaiMannequinHasSaneSizeAndCounts) {
    const SkinnedMesh m = test::bandaiMannequin();
    EXPECT_NO_THROW(m.validate());
    EXPECT_EQ(m.jointCount(), 21);
    EXPECT_GE(m.vertexCount(), 3000);
    EXPECT_LE(m.vertexCount(), 15000);
    EXPECT_EQ(m.colors.size(), m.positions.size());
    std::cout << "bandai mannequin: " << m.vertexCount() << " vertices, " << m.triangleCount() << " triangles\n";
    // Standing, feet on the floor, head on top: joints span 3 cm (toes) to 147.6 cm (head end site).
    const auto [lo, hi] = bounds(m.positions);
    EXPECT_NEAR(lo.y, 0.0f, 3.0f);
    EXPECT_GT(hi.y, 150.0f);
    EXPECT_LT(hi.y, 170.0f);
    EXPECT_LT(hi.x - lo.x, 65.0f);   // arms down
    EXPECT_GT(hi.x - lo.x, 28.0f);   // the Bandai shoulders are narrow: upper arms 10 cm off the spine
    EXPECT_LT(hi.z - lo.z, 45.0f);
    // Left (+X) and right halves are shaded differently.
    glm::vec3 left(0.0f), right(0.0f);
    for (size_t v = 0; v < m.positions.size(); ++v) {
        if (m.positions[v].x > 10.0f) left += m.colors[v];
        if (m.positions[v].x < -10.0f) right += m.colors[v];
    }
    EXPECT_GT(glm::length(glm::normalize(left) - glm::normalize(right)), 0.05f);
}

TEST(CharacterBuilder, WeightsAreNormalisedWithAtMostFourInfluencesAndEveryJointLeads) {
    const SkinnedMesh m = test::bandaiMannequin();
    std::vector<int> dominant(m.jointCount(), 0);
    for (size_t v = 0; v < m.positions.size(); ++v) {
        float sum = 0.0f;
        for (int k = 0; k < 4; ++k) {
            EXPECT_GE(m.weights[v][k], 0.0f);
            EXPECT_LT(m.joints[v][k], m.jointCount());
            sum += m.weights[v][k];
        }
        ASSERT_NEAR(sum, 1.0f, 1e-5f) << "vertex " << v;
        ++dominant[dominantJoint(m, v)];
    }
    for (int j = 0; j < m.jointCount(); ++j) EXPECT_GE(dominant[j], 50) << m.jointNames[j];
    // Smooth: many vertices blend two or more joints.
    int blended = 0;
    for (const glm::vec4& w : m.weights) blended += std::max({w.x, w.y, w.z, w.w}) < 0.9f;
    EXPECT_GT(blended, m.vertexCount() / 10);
}

TEST(CharacterBuilder, PartsAreClosedWithOutwardNormals) {
    const SkinnedMesh m = test::bandaiMannequin();
    // Closed and consistently wound: every directed edge once, and its reverse once.
    std::map<std::pair<uint32_t, uint32_t>, int> edges;
    for (size_t i = 0; i < m.indices.size(); i += 3)
        for (int e = 0; e < 3; ++e) ++edges[{m.indices[i + e], m.indices[i + (e + 1) % 3]}];
    int open = 0, doubled = 0;
    for (const auto& [edge, n] : edges) {
        doubled += n > 1;
        open += edges.count({edge.second, edge.first}) == 0;
    }
    EXPECT_EQ(open, 0);
    EXPECT_EQ(doubled, 0);
    // Counter-clockwise = front agrees with the vertex normals, and the enclosed volume is positive.
    double volume = 0.0;
    int disagree = 0;
    for (size_t i = 0; i < m.indices.size(); i += 3) {
        const glm::vec3 a = m.positions[m.indices[i]], b = m.positions[m.indices[i + 1]], c = m.positions[m.indices[i + 2]];
        const glm::vec3 n = glm::cross(b - a, c - a);
        const glm::vec3 vn = m.normals[m.indices[i]] + m.normals[m.indices[i + 1]] + m.normals[m.indices[i + 2]];
        disagree += glm::dot(n, vn) < 0.0f;
        volume += glm::dot(a, glm::cross(b, c)) / 6.0;
    }
    EXPECT_EQ(disagree, 0);
    EXPECT_GT(volume, 30000.0);    // cm^3: a 60 kg body is about 60,000 cm^3 (overlapping parts count twice)
    EXPECT_LT(volume, 150000.0);
    // Normals point away from the dominant joint's bind position on average.
    double outward = 0.0;
    const std::vector<glm::mat4> world = character::restWorld(m);
    for (size_t v = 0; v < m.positions.size(); ++v)
        outward += glm::dot(m.normals[v], glm::normalize(m.positions[v] - glm::vec3(world[dominantJoint(m, v)][3]) + glm::vec3(1e-4f)));
    EXPECT_GT(outward / m.vertexCount(), 0.3);
}

TEST(CharacterBuilder, RestPoseSkinningGivesTheBindPositions) {
    const SkinnedMesh m = test::bandaiMannequin();
    const std::vector<glm::vec3> skinned = character::skinPositions(m, character::restWorld(m));
    float worst = 0.0f;
    for (size_t v = 0; v < skinned.size(); ++v) worst = std::max(worst, glm::length(skinned[v] - m.positions[v]));
    EXPECT_LT(worst, 1e-3f);
    // The standing pose of the motion types is the same bind pose.
    const test::SyntheticCharacter c = test::bandaiLikeCharacter();
    motion::Motion standing(c.skeleton, 1, 30.0f);
    for (int j = 0; j < standing.jointCount(); ++j) standing.localRotation(0, j) = c.standingPose[j];
    const std::vector<glm::vec3> fromMotion = character::skinPositions(m, poseMatrices(standing, 0));
    worst = 0.0f;
    for (size_t v = 0; v < skinned.size(); ++v) worst = std::max(worst, glm::length(fromMotion[v] - m.positions[v]));
    EXPECT_LT(worst, 1e-3f);
}

TEST(CharacterBuilder, WalkingKeepsTheBodyTogether) {
    const test::SyntheticCharacter c = test::bandaiLikeCharacter();
    const SkinnedMesh m = test::bandaiMannequin();
    const motion::Motion walk = test::walkingMotion(c, 31, 30.0f);
    const std::vector<glm::mat4> rest = character::restWorld(m);
    for (int t : {0, 10, 30}) {
        const std::vector<glm::mat4> pose = poseMatrices(walk, t);
        const std::vector<glm::vec3> skinned = character::skinPositions(m, pose);
        float worst = 0.0f;
        for (size_t v = 0; v < skinned.size(); ++v) {
            const int j = dominantJoint(m, v);
            const float before = glm::length(m.positions[v] - glm::vec3(rest[j][3]));
            const float after = glm::length(skinned[v] - glm::vec3(pose[j][3]));
            worst = std::max(worst, std::abs(after - before));
        }
        EXPECT_LT(worst, 8.0f) << "frame " << t;
        const auto [lo, hi] = bounds(skinned);
        EXPECT_NEAR(0.5f * (lo.z + hi.z), walk.rootPosition(t).z, 15.0f) << "frame " << t;
        EXPECT_GT(hi.y - lo.y, 140.0f);
    }
}

TEST(CharacterBuilder, CmuSkeletonStandsWithIdentityRotations) {
    const test::SyntheticCharacter c = test::cmuLikeCharacter();
    const SkinnedMesh m = character::buildCharacter(c.skeleton);
    EXPECT_NO_THROW(m.validate());
    EXPECT_GE(m.vertexCount(), 3000);
    EXPECT_LE(m.vertexCount(), 15000);
    const auto [lo, hi] = bounds(m.positions);
    EXPECT_NEAR(lo.y, 0.0f, 4.0f);
    EXPECT_GT(hi.y, 150.0f);
    EXPECT_LT(hi.y, 175.0f);
    std::vector<int> dominant(m.jointCount(), 0);
    for (size_t v = 0; v < m.positions.size(); ++v) ++dominant[dominantJoint(m, v)];
    for (int j = 0; j < m.jointCount(); ++j) EXPECT_GE(dominant[j], 10) << m.jointNames[j];
}

TEST(CharacterBuilder, RejectsABindPoseOfTheWrongSize) {
    const test::SyntheticCharacter c = test::bandaiLikeCharacter();
    EXPECT_NE(test::errorOf([&] { character::buildCharacter(c.skeleton, {glm::quat(1, 0, 0, 0)}); }).find("bind pose has 1 rotations for 21 joints"),
              std::string::npos);
    EXPECT_NE(test::errorOf([&] { character::buildCharacter(motion::Skeleton()); }).find("no joints"), std::string::npos);
}
