#include <gtest/gtest.h>

#include <glm/gtc/quaternion.hpp>

#include "engine/motion/Rotation.h"

using namespace momask::motion;

namespace {
float quatDistance(const glm::quat& a, const glm::quat& b) { return 1.0f - std::abs(glm::dot(a, b)); }
}  // namespace

TEST(Rotation, EulerRoundTripsInEveryOrder) {
    for (const std::string order : {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"}) {
        const glm::vec3 angles(37.0f, -21.0f, 113.0f);
        const glm::quat q = quatFromEulerDegrees(order, angles);
        const glm::vec3 back = eulerDegreesFromQuat(order, q);
        EXPECT_LT(quatDistance(q, quatFromEulerDegrees(order, back)), 1e-6f) << order;
        EXPECT_NEAR(back.x, angles.x, 1e-3f) << order;
        EXPECT_NEAR(back.y, angles.y, 1e-3f) << order;
        EXPECT_NEAR(back.z, angles.z, 1e-3f) << order;
    }
}

TEST(Rotation, EulerOrderIsIntrinsicFirstLetterOutermost) {
    // ZXY with (90, 0, 0) is a pure Z rotation: +X goes to +Y.
    const glm::vec3 v = quatFromEulerDegrees("ZXY", {90, 0, 0}) * glm::vec3(1, 0, 0);
    EXPECT_NEAR(v.y, 1.0f, 1e-6f);
    // q = qZ * qX: X applied first. X by 90 takes +Y to +Z; then Z by 90 leaves +Z.
    const glm::vec3 w = quatFromEulerDegrees("ZXY", {90, 90, 0}) * glm::vec3(0, 1, 0);
    EXPECT_NEAR(w.z, 1.0f, 1e-6f);
}

TEST(Rotation, GimbalLockStillReproducesTheRotation) {
    const glm::quat q = quatFromEulerDegrees("ZXY", {30, 90, 40});
    const glm::vec3 back = eulerDegreesFromQuat("ZXY", q);
    EXPECT_LT(quatDistance(q, quatFromEulerDegrees("ZXY", back)), 1e-5f);
}

TEST(Rotation, SixDRoundTrip) {
    const glm::quat q = glm::normalize(glm::quat(0.3f, -0.5f, 0.7f, 0.2f));
    const Rotation6D r = rotation6DFromQuat(q);
    EXPECT_LT(quatDistance(q, quatFromRotation6D(r.v)), 1e-6f);
}

TEST(Rotation, QuatBetweenAndHeading) {
    const glm::quat q = quatBetween({1, 0, 0}, {0, 0, 1});
    const glm::vec3 v = q * glm::vec3(1, 0, 0);
    EXPECT_NEAR(v.z, 1.0f, 1e-6f);
    EXPECT_NEAR(headingAngle(quatAboutY(0.75f)), 0.75f, 1e-6f);
    const glm::vec3 opposite = quatBetween({0, 0, 1}, {0, 0, -1}) * glm::vec3(0, 0, 1);
    EXPECT_NEAR(opposite.z, -1.0f, 1e-6f);
}

TEST(Rotation, EulerIsPreciseNearGimbalLock) {
    // The Bandai hips sit near X = -90 degrees in ZXY order: asin of a float matrix entry loses
    // about 1e-3 rad there; the double atan2 extraction keeps it near float precision.
    for (float x : {-89.99f, -89.9f, -89.5f, -88.0f, 89.7f, 89.95f}) {
        const glm::quat q = quatFromEulerDegrees("ZXY", {87.0f, x, 4.5f});
        const glm::quat back = quatFromEulerDegrees("ZXY", eulerDegreesFromQuat("ZXY", q));
        float worst = 0.0f;   // radians, small-angle: how far a unit vector lands from where it should
        for (const glm::vec3& v : {glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1)})
            worst = std::max(worst, glm::length(q * v - back * v));
        EXPECT_LT(worst, 1e-5f) << "x = " << x;
    }
}
