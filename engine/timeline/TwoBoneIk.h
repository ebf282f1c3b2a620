#pragma once
// Analytic two-bone IK for a leg (hip -> knee -> ankle), in world space.
//
// Method: with the hip fixed, (1) the knee's interior angle is set by the law of cosines so that
// |ankle - hip| equals |target - hip| (clamped to the reachable range [|l1 - l2|, l1 + l2] shrunk by
// 0.1 %, so an out-of-reach target straightens the leg and the ankle stops short of it), turning the
// lower leg about the leg's current bend axis (hip-knee x knee-ankle; a straight leg bends about the
// hip's axis perpendicular to the leg and the character's forward, `forward`); (2) the whole leg then
// swings by the shortest arc about the hip so that the ankle lies on the hip -> target line. The
// knee keeps its bend plane as far as (2) allows (no pole-vector control: a limit), and the ankle's
// world orientation is left to the caller (FootPlanter keeps the unplanted one).
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace momask::timeline {

struct LegPose {
    glm::vec3 hip{0.0f}, knee{0.0f}, ankle{0.0f};   // world positions, cm
    glm::quat hipRotation{1, 0, 0, 0};               // world orientation of the upper-leg joint
    glm::quat kneeRotation{1, 0, 0, 0};              // world orientation of the lower-leg joint
};

// The leg with its ankle at (or towards) `target`; `forward`: the body's forward direction (unit, used
// only for a straight leg).
LegPose solveTwoBoneIk(const LegPose& leg, const glm::vec3& target, const glm::vec3& forward);

}  // namespace momask::timeline
