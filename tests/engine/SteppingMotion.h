#pragma once
// A gait with real foot contacts, for the stepping facts (MotionFacts: contact steps, cadence, foot
// skate, flight): the legs are solved by two-bone IK so that each stance foot stays planted on the
// floor while the body moves over it, and each swing foot lifts `liftCm` and lands ahead. Walks along
// +Z on a synthetic character (SyntheticMotion.h), facing +Z, arms hanging; optionally backwards, and
// turning (the heading, and with it the direction of travel, changes linearly over a time span).
//
//   speed          cm/s of the root
//   cycleSeconds   one gait cycle = two steps (cadence = 120 / cycleSeconds steps per minute)
//   stanceFraction share of a cycle each foot is planted: > 0.5 a walk (double support), < 0.5 a run
//                  (both feet off the floor for 1 - 2 * stance of each cycle)
//   slip           0: a stance foot stands still; s: it slides forward at s * speed (skate)
//   liftCm         peak ankle height of a swing foot above the floor
//   backward       walks backwards (still facing the heading)
//   turnDegrees    heading change (+ = left) from turnStart to turnEnd seconds
// The hips are lowered just enough that the legs reach the ends of the stride.
#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "SyntheticMotion.h"
#include "engine/motion/ForwardKinematics.h"

namespace momask::test {

struct Gait {
    float seconds = 5.0f;
    float fps = 30.0f;
    float speed = 110.0f;
    float cycleSeconds = 1.0f;
    float stanceFraction = 0.6f;
    float slip = 0.0f;
    float liftCm = 10.0f;
    bool backward = false;
    float turnStart = 0.0f, turnEnd = 0.0f, turnDegrees = 0.0f;
};

inline motion::Motion steppingMotion(const SyntheticCharacter& character, const Gait& gait) {
    const float pi = 3.14159265358979f;
    const motion::Skeleton& skeleton = character.skeleton;
    const CharacterLimbs& limbs = character.limbs;
    const int J = skeleton.jointCount(), frames = static_cast<int>(std::lround(gait.seconds * gait.fps));
    const float thigh = glm::length(skeleton.joint(limbs.lowerLeg[0]).offset);
    const float shin = glm::length(skeleton.joint(limbs.foot[0]).offset);
    const float leg = thigh + shin;
    // Relative travel of a stance foot (from ahead of the hip to behind it).
    const float stride = gait.speed * (1.0f - gait.slip) * gait.stanceFraction * gait.cycleSeconds;
    const float reach = 0.995f * leg;
    const float legHeight = std::sqrt(std::max(0.0f, reach * reach - 0.25f * stride * stride));
    const float drop = leg - legHeight;

    motion::Motion standing(skeleton, 1, gait.fps);
    for (int j = 0; j < J; ++j) standing.localRotation(0, j) = character.standingPose[j];
    const std::vector<glm::quat> standingGlobal = motion::forwardKinematics(standing, 0).orientations;
    const glm::vec3 leftAxis(1, 0, 0), up(0, 1, 0);
    const float travel = gait.backward ? -1.0f : 1.0f;
    float heading = 0.0f;   // radians
    glm::vec3 ground(0.0f);
    auto about = [&](float radians) { return glm::angleAxis(radians, leftAxis); };

    motion::Motion m(skeleton, frames, gait.fps);
    for (int t = 0; t < frames; ++t) {
        const float s = t / gait.fps;
        std::vector<glm::quat> swing(J, glm::quat(1, 0, 0, 0));
        for (int side = 0; side < 2; ++side) {
            const float phase = std::fmod(s / gait.cycleSeconds + 0.5f * side + 0.25f, 1.0f);
            float ahead, lift = 0.0f;   // foot target relative to the hip joint: forward, up from the floor
            if (phase < gait.stanceFraction) {
                ahead = travel * stride * (0.5f - phase / gait.stanceFraction);
            } else {
                const float u = (phase - gait.stanceFraction) / (1.0f - gait.stanceFraction);
                const float eased = u * u * (3.0f - 2.0f * u);
                ahead = travel * stride * (eased - 0.5f);
                lift = gait.liftCm * std::sin(pi * u);
            }
            // Two-bone IK in the sagittal plane; angles about +X, negative = the limb points forward.
            const float down = legHeight - lift;
            const float d = std::min(reach, std::sqrt(ahead * ahead + down * down));
            const float toFoot = std::atan2(-ahead, down);
            const float hipAngle = std::acos(std::clamp((thigh * thigh + d * d - shin * shin) / (2 * thigh * d), -1.0f, 1.0f));
            const float knee = pi - std::acos(std::clamp((thigh * thigh + shin * shin - d * d) / (2 * thigh * shin), -1.0f, 1.0f));
            swing[limbs.upperLeg[side]] = about(toFoot - hipAngle);
            swing[limbs.lowerLeg[side]] = about(knee);
        }
        swing[limbs.hips] = glm::angleAxis(heading, up);
        for (int j = 0; j < J; ++j) {
            const glm::quat& g = standingGlobal[j];
            m.localRotation(t, j) = glm::normalize(character.standingPose[j] * glm::inverse(g) * swing[j] * g);
        }
        m.rootPosition(t) = ground + glm::vec3(0.0f, character.hipsHeight - drop, 0.0f);
        ground += travel * gait.speed / gait.fps * glm::vec3(std::sin(heading), 0.0f, std::cos(heading));
        if (s >= gait.turnStart && s < gait.turnEnd)
            heading += gait.turnDegrees * pi / 180.0f / (gait.fps * (gait.turnEnd - gait.turnStart));
    }
    return m;
}

}  // namespace momask::test
