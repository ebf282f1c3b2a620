#include "engine/timeline/TwoBoneIk.h"

#include <algorithm>
#include <cmath>

#include "engine/motion/Rotation.h"

namespace momask::timeline {

LegPose solveTwoBoneIk(const LegPose& leg, const glm::vec3& target, const glm::vec3& forward) {
    const glm::vec3 upper = leg.knee - leg.hip, lower = leg.ankle - leg.knee;
    const float l1 = glm::length(upper), l2 = glm::length(lower);
    if (l1 < 1e-6f || l2 < 1e-6f) return leg;
    const glm::vec3 toTarget = target - leg.hip;
    const float reach = glm::length(toTarget);
    if (reach < 1e-6f) return leg;
    const float lo = std::fabs(l1 - l2) * 1.001f + 1e-4f, hi = (l1 + l2) * 0.999f;
    const float d = std::clamp(reach, lo, std::max(lo, hi));

    // (1) Knee angle: interior angle between (hip - knee) and (ankle - knee).
    const glm::vec3 u = -upper / l1, v = lower / l2;
    const float current = std::acos(std::clamp(glm::dot(u, v), -1.0f, 1.0f));
    const float wanted = std::acos(std::clamp((l1 * l1 + l2 * l2 - d * d) / (2.0f * l1 * l2), -1.0f, 1.0f));
    glm::vec3 axis = glm::cross(u, v);
    if (glm::length(axis) < 1e-4f) {
        // Straight leg: the bend closes the angle (wanted < current), turning the shin backwards (-forward)
        // about this axis across the body, so the knee ends up in front of the hip-ankle line.
        axis = glm::cross(-u, forward);
        if (glm::length(axis) < 1e-4f) axis = leg.hipRotation * glm::vec3(1, 0, 0);
    }
    axis = glm::normalize(axis);
    const glm::quat bend = glm::angleAxis(wanted - current, axis);
    LegPose out = leg;
    out.kneeRotation = glm::normalize(bend * leg.kneeRotation);
    glm::vec3 ankle = leg.knee + bend * lower;

    // (2) Swing the leg about the hip onto the target direction.
    const glm::vec3 have = ankle - leg.hip;
    if (glm::length(have) > 1e-6f) {
        const glm::quat swing = motion::quatBetween(have, toTarget);
        out.hipRotation = glm::normalize(swing * leg.hipRotation);
        out.kneeRotation = glm::normalize(swing * out.kneeRotation);
        out.knee = leg.hip + swing * upper;
        ankle = leg.hip + swing * have;
    }
    out.ankle = ankle;
    return out;
}

}  // namespace momask::timeline
